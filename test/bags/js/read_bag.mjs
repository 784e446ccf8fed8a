#!/usr/bin/env node
// An independent reader of a bag file: MCAP's TypeScript reference reader (@mcap/core, its
// indexed reader: summary, chunk indexes, CRCs checked) or SQLite (sql.js) for rosbag2's sqlite3
// storage, Foxglove's ROS 2 .msg parser (@foxglove/rosmsg) on each type's embedded `ros2msg`
// definition, and Foxglove's ROS 2 CDR deserializer (@foxglove/rosmsg2-serialization) on each
// message. Nothing of afford is used. The storage is known by the file's first bytes.
//
//   node read_bag.mjs FILE         one JSON line per message, in log-time order:
//                                  {"topic", "type", "log_time", "publish_time", "message"}
//   node read_bag.mjs --flat FILE  the same as lines "topic<TAB>path<TAB>value", one per leaf
//                                  field, after a line "#<TAB>topic<TAB>log_time" per message
//                                  (what the C++ test compares with what it published)
// FILE: an MCAP file (ros2 profile) or a rosbag2 sqlite3 file of schema 4 (definitions embedded).
//
// Integers of 64 bits print in full (decimal), strings as JSON strings, arrays element by element.
// A definition that does not parse, a message that does not decode, a chunk that does not
// decompress or fails its CRC, a message count that disagrees with the MCAP summary: an error
// naming the file or topic, exit status 1.
import { open, readFile } from "node:fs/promises";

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
if (args.length !== 1) fail("usage: node read_bag.mjs [--flat] BAG.mcap|BAG.db3");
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

// A MessageReader from a `ros2msg` definition text alone.
function decoderFor(topic, type, encoding, text) {
  if (encoding !== "ros2msg") fail(`${topic}: definition encoding "${encoding}", not "ros2msg"`);
  let definitions;
  try {
    definitions = parse(text, { ros2: true });
  } catch (e) {
    fail(`${topic}: the definition of ${type} does not parse as a ROS 2 .msg definition: ${e.message}`);
  }
  return { topic, type, reader: new MessageReader(definitions) };
}

// MCAP: messages in log-time order, as {decoder, logTime, publishTime, data}.
async function* mcapMessages(handle) {
  await zstd.isLoaded;
  await decompressLZ4.isLoaded;
  const decompressHandlers = {
    lz4: (buffer, size) => decompressLZ4(buffer, Number(size)),
    zstd: (buffer, size) => zstd.decompress(buffer, Number(size)),
  };
  let reader;
  try {
    reader = await McapIndexedReader.Initialize({ readable: new FileReadable(handle), decompressHandlers });
  } catch (e) {
    fail(`${path}: not a readable indexed MCAP file: ${e.message}`);
  }
  if (reader.header.profile !== "ros2") fail(`${path}: profile "${reader.header.profile}", not "ros2"`);
  const decoders = new Map();
  for (const [id, channel] of reader.channelsById) {
    const schema = reader.schemasById.get(channel.schemaId);
    if (!schema) fail(`${path}: channel ${channel.topic} names schema ${channel.schemaId}, which is not in the file`);
    if (channel.messageEncoding !== "cdr") fail(`${channel.topic}: message encoding "${channel.messageEncoding}", not "cdr"`);
    decoders.set(id, decoderFor(channel.topic, schema.name, schema.encoding, new TextDecoder().decode(schema.data)));
  }
  let count = 0;
  try {
    for await (const record of reader.readMessages({ validateCrcs: true })) {
      const decoder = decoders.get(record.channelId);
      if (!decoder) fail(`${path}: message on channel ${record.channelId}, which is not declared`);
      ++count;
      yield { decoder, logTime: record.logTime, publishTime: record.publishTime, data: record.data };
    }
  } catch (e) {
    fail(`${path}: ${e.message}`);
  }
  const expected = reader.statistics?.messageCount;
  if (expected !== undefined && BigInt(count) !== expected) {
    fail(`${path}: read ${count} messages, the summary's statistics count ${expected}`);
  }
}

// sqlite3 (rosbag2 schema 4, which embeds each type's definition in `message_definitions`): with
// SQLite itself (sql.js, SQLite compiled to WebAssembly), in receive-time order.
async function* sqliteMessages(bytes) {
  const { default: initSqlJs } = await import("sql.js");  // only for sqlite3 files: it loads SQLite's WASM
  const SQL = await initSqlJs();
  const db = new SQL.Database(bytes);
  const rows = (sql) => {
    const result = db.exec(sql);
    return result.length ? result[0].values : [];
  };
  let definitions;
  try {
    definitions = new Map(rows("SELECT topic_type, encoding, encoded_message_definition FROM message_definitions")
      .map(([type, encoding, text]) => [type, { encoding, text }]));
  } catch (e) {
    fail(`${path}: no message_definitions table (rosbag2 sqlite3 schema 4 embeds the definitions): ${e.message}`);
  }
  const decoders = new Map();
  for (const [id, name, type, format] of rows("SELECT id, name, type, serialization_format FROM topics")) {
    if (format !== "cdr") fail(`${name}: serialization format "${format}", not "cdr"`);
    const definition = definitions.get(type);
    if (!definition) fail(`${name}: no definition of ${type} in message_definitions`);
    decoders.set(id, decoderFor(name, type, definition.encoding, definition.text));
  }
  const statement = db.prepare("SELECT topic_id, timestamp, data FROM messages ORDER BY timestamp, id");
  while (statement.step()) {
    const [topicId, timestamp, data] = statement.get(null, { useBigInt: true });
    const decoder = decoders.get(Number(topicId));
    if (!decoder) fail(`${path}: message of topic id ${topicId}, which is not in topics`);
    yield { decoder, logTime: timestamp, publishTime: timestamp, data };
  }
  statement.free();
  db.close();
}

let bytes;
try {
  bytes = await readFile(path);
} catch (e) {
  fail(`${path}: ${e.message}`);
}
const isSqlite = bytes.subarray(0, 16).toString("latin1") === "SQLite format 3\0";
let handle;
if (!isSqlite) handle = await open(path, "r");
const messages = isSqlite ? sqliteMessages(bytes) : mcapMessages(handle);

for await (const { decoder, logTime, publishTime, data } of messages) {
  let message;
  try {
    message = decoder.reader.readMessage(data);
  } catch (e) {
    fail(`${decoder.topic}: message at log time ${logTime} does not decode as ${decoder.type}: ${e.message}`);
  }
  if (flat) {
    const out = [`#\t${decoder.topic}\t${logTime}`];
    printLeaves(decoder.topic, "", message, out);
    process.stdout.write(out.join("\n") + "\n");
  } else {
    process.stdout.write(toJson({
      topic: decoder.topic, type: decoder.type, log_time: logTime, publish_time: publishTime, message,
    }) + "\n");
  }
}
if (handle) await handle.close();
