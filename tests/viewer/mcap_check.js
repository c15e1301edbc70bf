// Reads an MCAP file with the reference reader (@mcap/core's McapStreamReader, record by
// record) and writes what it holds as JSON for tests/viewer/viewer_clients_test.cpp:
// schemas, channels, messages per topic, whether the log times are in order, every message
// that does not parse as JSON or validate against its channel's JSON Schema (ajv); then
// reads it again through its index (McapIndexedReader: summary, chunk indexes, seeking).
// Usage: node mcap_check.js FILE.mcap RESULT.json
const { McapStreamReader, McapIndexedReader } = require("@mcap/core");
const Ajv2020 = require("ajv/dist/2020").default;
const fs = require("fs");

const [file, resultFile] = process.argv.slice(2);
const reader = new McapStreamReader({ validateCrcs: true });
reader.append(fs.readFileSync(file));
const ajv = new Ajv2020({ strict: false });
const schemas = new Map(), channels = new Map(), validators = new Map();
const result = { records: {}, schemas: [], channels: [], counts: {}, in_order: true, invalid: {}, unknown_channel: 0,
                 first_log_time_ns: null, last_log_time_ns: null, done: false };
let last = -1n;
const decoder = new TextDecoder();
for (let record; (record = reader.nextRecord()); ) {
  result.records[record.type] = (result.records[record.type] || 0) + 1;
  if (record.type === "Schema") {
    schemas.set(record.id, record);
    result.schemas.push({ id: record.id, name: record.name, encoding: record.encoding });
  } else if (record.type === "Channel") {
    channels.set(record.id, record);
    const schema = schemas.get(record.schemaId);
    result.channels.push({ id: record.id, topic: record.topic, message_encoding: record.messageEncoding,
                           schema: schema ? schema.name : null });
    if (schema) validators.set(record.id, ajv.compile(JSON.parse(decoder.decode(schema.data))));
  } else if (record.type === "Message") {
    const channel = channels.get(record.channelId);
    if (!channel) { result.unknown_channel += 1; continue; }
    if (record.logTime < last) result.in_order = false;
    last = record.logTime;
    if (result.first_log_time_ns === null) result.first_log_time_ns = String(record.logTime);
    result.last_log_time_ns = String(record.logTime);
    result.counts[channel.topic] = (result.counts[channel.topic] || 0) + 1;
    let msg = null;
    try { msg = JSON.parse(decoder.decode(record.data)); } catch (e) { result.invalid[channel.topic] = String(e); continue; }
    const validate = validators.get(record.channelId);
    if (!validate(msg) && !result.invalid[channel.topic]) result.invalid[channel.topic] = JSON.stringify(validate.errors).slice(0, 400);
  }
}
result.done = reader.done();

async function indexed() {
  const fd = fs.openSync(file, "r");
  const readable = {
    size: async () => BigInt(fs.fstatSync(fd).size),
    read: async (offset, length) => {
      const buf = Buffer.alloc(Number(length));
      fs.readSync(fd, buf, 0, Number(length), Number(offset));
      return new Uint8Array(buf.buffer, buf.byteOffset, buf.byteLength);
    },
  };
  const r = await McapIndexedReader.Initialize({ readable });
  let count = 0, ordered = true, last = -1n;
  for await (const m of r.readMessages()) {
    count += 1;
    if (m.logTime < last) ordered = false;
    last = m.logTime;
  }
  fs.closeSync(fd);
  return { messages: count, in_order: ordered, chunks: r.chunkIndexes.length, channels: r.channelsById.size,
           statistics_messages: r.statistics ? Number(r.statistics.messageCount) : null };
}
indexed().then((i) => {
  result.indexed = i;
  fs.writeFileSync(resultFile, JSON.stringify(result, null, 1));
}).catch((e) => { console.error(e); process.exit(1); });
