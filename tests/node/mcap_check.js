// Reads an MCAP file with Foxglove's own reader (@mcap/core) and prints one JSON object: the
// header, each channel (topic, schema, metadata) with its message count, and the decoded messages
// of the channels asked for. Exits 1 when the file is not a valid indexed MCAP file: any CRC
// wrong (chunks, data section, summary), the index or the statistics disagreeing with the
// messages read, or (ros2msg schemas) a message that does not decode by its channel's schema to
// its last byte.
// Usage: node mcap_check.js FILE [--stream] [--decode TOPIC]...
//   --stream: read it as a stream from its start, as a file cut short is read: no index needed; the
//             output says whether the file ended where it should.
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { crc32 } = require("@foxglove/crc");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader, MessageWriter } = require("@foxglove/rosmsg2-serialization");
const fzstd = require("fzstd");

const args = process.argv.slice(2);
const file = args[0];
const stream = args.includes("--stream");
const decodeTopics = new Set(args.flatMap((a, i) => (a === "--decode" ? [args[i + 1]] : [])));
if (!file) {
  console.error("usage: node mcap_check.js FILE [--stream] [--decode TOPIC]...");
  process.exit(2);
}
const decompressHandlers = { zstd: (data, size) => fzstd.decompress(data, new Uint8Array(Number(size))) };
const plain = (_key, value) => (typeof value === "bigint" ? value.toString() : ArrayBuffer.isView(value) ? Array.from(value) : value);
const bytes = new Uint8Array(fs.readFileSync(file));
const problems = [];
const channels = new Map(); // id -> { topic, schema, encoding, metadata, count, decoded: [] }
const schemas = new Map();
const readers = new Map(); // schema id -> MessageReader

function addChannel(channel) {
  if (channels.has(channel.id)) return;
  channels.set(channel.id, { topic: channel.topic, schemaId: channel.schemaId, encoding: channel.messageEncoding, metadata: Object.fromEntries(channel.metadata), count: 0, decoded: [] });
}

function onMessage(message) {
  const channel = channels.get(message.channelId);
  if (!channel) {
    problems.push(`a message on channel ${message.channelId}, which no Channel record preceded`);
    return;
  }
  channel.count += 1;
  if (!decodeTopics.has(channel.topic)) return;
  const schema = schemas.get(channel.schemaId);
  if (!schema || schema.encoding !== "ros2msg") {
    problems.push(`${channel.topic}: asked to decode, but its schema is ${schema ? schema.encoding : "missing"}`);
    return;
  }
  try {
    if (!readers.has(schema.id)) {
      const definitions = parse(new TextDecoder().decode(schema.data), { ros2: true });
      readers.set(schema.id, { reader: new MessageReader(definitions), writer: new MessageWriter(definitions) });
    }
    const { reader, writer } = readers.get(schema.id);
    const decoded = reader.readMessage(message.data);
    // Decoded to its last byte: written back, it is the very same bytes.
    const again = writer.writeMessage(decoded);
    if (again.length !== message.data.length || !again.every((b, i) => b === message.data[i])) {
      problems.push(`${channel.topic}: message ${message.sequence} does not write back to its own ${message.data.length} bytes`);
    }
    channel.decoded.push({ sequence: message.sequence, log_time: message.logTime, publish_time: message.publishTime, message: decoded });
  } catch (e) {
    problems.push(`${channel.topic}: message ${message.sequence} does not decode: ${e}`);
  }
}

function summary(extra) {
  const out = { file, ...extra, channels: {} };
  for (const c of channels.values()) {
    const schema = schemas.get(c.schemaId);
    out.channels[c.topic] = { count: c.count, message_encoding: c.encoding, schema_name: schema?.name, schema_encoding: schema?.encoding, metadata: c.metadata, decoded: c.decoded.length > 0 ? c.decoded : undefined };
  }
  out.problems = problems;
  console.log(JSON.stringify(out, plain));
  // Not process.exit: it would cut a long output still in the pipe.
  process.exitCode = problems.length === 0 ? 0 : 1;
}

async function indexed() {
  const readable = { size: async () => BigInt(bytes.length), read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)) };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  for (const s of reader.schemasById.values()) schemas.set(s.id, s);
  for (const c of reader.channelsById.values()) addChannel(c);
  // The data section's CRC (Data End): every byte before the Data End record.
  if (reader.dataSectionCrc === undefined) problems.push("no data section CRC");
  else if (crc32(bytes.subarray(0, Number(reader.dataEndOffset))) !== reader.dataSectionCrc) problems.push("data section CRC wrong");
  if (reader.footer.summaryCrc === 0) problems.push("no summary CRC");
  for await (const message of reader.readMessages({ validateCrcs: true })) onMessage(message);
  const stats = reader.statistics;
  if (!stats) problems.push("no Statistics record");
  else {
    let total = 0;
    for (const [id, c] of channels) {
      total += c.count;
      if (BigInt(c.count) !== (stats.channelMessageCounts.get(id) ?? 0n)) problems.push(`${c.topic}: ${c.count} messages read, statistics say ${stats.channelMessageCounts.get(id)}`);
    }
    if (BigInt(total) !== stats.messageCount) problems.push(`${total} messages read, statistics say ${stats.messageCount}`);
    if (stats.chunkCount !== reader.chunkIndexes.length) problems.push(`${reader.chunkIndexes.length} chunk indexes, statistics say ${stats.chunkCount} chunks`);
  }
  summary({ mode: "indexed", profile: reader.header.profile, library: reader.header.library, chunks: reader.chunkIndexes.length,
            compression: [...new Set(reader.chunkIndexes.map((c) => c.compression))] });
}

function streamed() {
  const reader = new McapStreamReader({ validateCrcs: true, decompressHandlers });
  reader.append(bytes);
  let header, chunks = 0, ended = false;
  for (let record; (record = reader.nextRecord()); ) {
    if (record.type === "Header") header = record;
    else if (record.type === "Schema") schemas.set(record.id, record);
    else if (record.type === "Channel") addChannel(record);
    else if (record.type === "Message") onMessage(record);
    else if (record.type === "Footer") ended = true;
  }
  summary({ mode: "stream", profile: header?.profile, complete: reader.done() && ended });
}

(stream ? Promise.resolve().then(streamed) : indexed()).catch((e) => {
  problems.push(String(e));
  summary({ mode: stream ? "stream" : "indexed" });
});
