#!/usr/bin/env node
// An independent reader of an MCAP bag: MCAP's TypeScript reference reader (@mcap/core, its
// indexed reader: summary, chunk indexes, CRCs checked), Foxglove's ROS 2 .msg parser
// (@foxglove/rosmsg) on each channel's embedded `ros2msg` schema, and Foxglove's ROS 2 CDR
// deserializer (@foxglove/rosmsg2-serialization) on each message. Nothing of afford is used.
//
//   node read_bag.mjs BAG.mcap          one JSON line per message, in log-time order:
//                                       {"topic", "type", "log_time", "publish_time", "message"}
//   node read_bag.mjs --flat BAG.mcap   the same as lines "topic<TAB>path<TAB>value", one per leaf
//                                       field, after a line "#<TAB>topic<TAB>log_time" per message
//                                       (what the C++ test compares with what it published)
//
// Integers of 64 bits print in full (decimal), strings as JSON strings, arrays element by element.
// A schema that does not parse, a message that does not decode or a chunk
// that does not decompress is an error naming the topic: exit status 1.
import { open } from "node:fs/promises";

import { McapIndexedReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import decompressLZ4 from "@foxglove/wasm-lz4";
import * as zstd from "@foxglove/wasm-zstd";

function fail(message) {
  process.stderr.write(`read_bag: ${message}\n`);
  process.exit(1);
}

const args = process.argv.slice(2);
const flat = args[0] === "--flat";
if (flat) args.shift();
if (args.length !== 1) fail("usage: node read_bag.mjs [--flat] BAG.mcap");
const path = args[0];

class FileReadable {
  constructor(handle) { this.handle = handle; }
  async size() { return BigInt((await this.handle.stat()).size); }
  async read(offset, size) {
    const buffer = new Uint8Array(Number(size));
    const { bytesRead } = await this.handle.read(buffer, 0, buffer.length, Number(offset));
    if (bytesRead !== buffer.length) throw new Error(`short read at ${offset}`);
    return buffer;
  }
}

// JSON with 64-bit integers in full and typed arrays as arrays.
function toJson(value) {
  return JSON.stringify(value, (_key, v) => {
    if (typeof v === "bigint") return v.toString();
    if (ArrayBuffer.isView(v)) return Array.from(v, (x) => (typeof x === "bigint" ? x.toString() : x));
    return v;
  });
}

function printLeaves(topic, prefix, value, out) {
  if (typeof value === "bigint" || typeof value === "number" || typeof value === "boolean") {
    out.push(`${topic}\t${prefix}\t${value}`);
  } else if (typeof value === "string") {
    out.push(`${topic}\t${prefix}\t${JSON.stringify(value)}`);
  } else if (Array.isArray(value) || ArrayBuffer.isView(value)) {
    out.push(`${topic}\t${prefix}.size\t${value.length}`);
    for (let i = 0; i < value.length; ++i) printLeaves(topic, `${prefix}[${i}]`, value[i], out);
  } else if (value !== null && typeof value === "object") {
    for (const [k, v] of Object.entries(value)) printLeaves(topic, prefix ? `${prefix}.${k}` : k, v, out);
  } else {
    out.push(`${topic}\t${prefix}\t${String(value)}`);
  }
}

process.stdout.on("error", () => process.exit(1));  // a closed pipe (e.g. head) ends the reader

await zstd.isLoaded;
await decompressLZ4.isLoaded;
const decompressHandlers = {
  lz4: (buffer, size) => decompressLZ4(buffer, Number(size)),
  zstd: (buffer, size) => zstd.decompress(buffer, Number(size)),
};

let handle;
try {
  handle = await open(path, "r");
} catch (e) {
  fail(`${path}: ${e.message}`);
}
let reader;
try {
  reader = await McapIndexedReader.Initialize({ readable: new FileReadable(handle), decompressHandlers });
} catch (e) {
  fail(`${path}: not a readable indexed MCAP file: ${e.message}`);
}
if (reader.header.profile !== "ros2") fail(`${path}: profile "${reader.header.profile}", not "ros2"`);

// One MessageReader per channel, from the channel's schema alone.
const decoders = new Map();
for (const [id, channel] of reader.channelsById) {
  const schema = reader.schemasById.get(channel.schemaId);
  if (!schema) fail(`${path}: channel ${channel.topic} names schema ${channel.schemaId}, which is not in the file`);
  if (schema.encoding !== "ros2msg") fail(`${channel.topic}: schema encoding "${schema.encoding}", not "ros2msg"`);
  if (channel.messageEncoding !== "cdr") fail(`${channel.topic}: message encoding "${channel.messageEncoding}", not "cdr"`);
  let definitions;
  try {
    definitions = parse(new TextDecoder().decode(schema.data), { ros2: true });
  } catch (e) {
    fail(`${channel.topic}: schema ${schema.name} does not parse as a ROS 2 .msg definition: ${e.message}`);
  }
  decoders.set(id, { topic: channel.topic, type: schema.name, reader: new MessageReader(definitions) });
}

let count = 0;
try {
  for await (const record of reader.readMessages({ validateCrcs: true })) {
    const decoder = decoders.get(record.channelId);
    if (!decoder) fail(`${path}: message on channel ${record.channelId}, which is not declared`);
    let message;
    try {
      message = decoder.reader.readMessage(record.data);
    } catch (e) {
      fail(`${decoder.topic}: message at log time ${record.logTime} does not decode as ${decoder.type}: ${e.message}`);
    }
    ++count;
    if (flat) {
      const out = [`#\t${decoder.topic}\t${record.logTime}`];
      printLeaves(decoder.topic, "", message, out);
      process.stdout.write(out.join("\n") + "\n");
    } else {
      process.stdout.write(toJson({
        topic: decoder.topic, type: decoder.type, log_time: record.logTime,
        publish_time: record.publishTime, message,
      }) + "\n");
    }
  }
} catch (e) {
  fail(`${path}: ${e.message}`);
}
const expected = reader.statistics?.messageCount;
if (expected !== undefined && BigInt(count) !== expected) {
  fail(`${path}: read ${count} messages, the summary's statistics count ${expected}`);
}
await handle.close();
