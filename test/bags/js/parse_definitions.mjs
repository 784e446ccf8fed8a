#!/usr/bin/env node
// Each FILE holds one type's full `ros2msg` definition (as embedded in bags: the type's fields,
// then "MSG: pkg/Type" sections); the file's name, less ".msg", is the type, '/' spelled '.'.
// Foxglove's ROS 2 .msg parser must parse it, every nested type a field names must be defined in
// the text, and Foxglove's CDR deserializer must decode CDR_FILE (FILE with ".cdr" for ".msg", a
// message of the type with every field at its default) when it exists.
//
//   node parse_definitions.mjs FILE...   prints "ok<TAB>type" or "error<TAB>type<TAB>why" per
//                                        file; exit status 1 when any is an error
import { readFile } from "node:fs/promises";
import { basename } from "node:path";

import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";

async function check(file) {
  const definitions = parse(await readFile(file, "utf8"), { ros2: true });
  const names = new Set(definitions.slice(1).map((d) => d.name));
  if (definitions.length === 0 || definitions[0].name !== undefined) throw new Error("no root definition first");
  for (const d of definitions) {
    for (const f of d.definitions) {
      if (f.isComplex && !names.has(f.type)) throw new Error(`${d.name ?? "the root"}.${f.name}: type ${f.type} is not defined in the text`);
    }
  }
  let cdr;
  try {
    cdr = await readFile(file.replace(/\.msg$/, ".cdr"));
  } catch {
    return;
  }
  new MessageReader(definitions).readMessage(cdr);
}

let failed = false;
for (const file of process.argv.slice(2)) {
  const type = basename(file, ".msg").replaceAll(".", "/");
  try {
    await check(file);
    process.stdout.write(`ok\t${type}\n`);
  } catch (e) {
    failed = true;
    process.stdout.write(`error\t${type}\t${String(e.message).replaceAll("\n", " ")}\n`);
  }
}
process.exit(failed ? 1 : 0);
