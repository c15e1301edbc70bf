// Reads an MCAP file with the reference reader (@mcap/core's McapStreamReader) and writes
// what it holds as JSON for tests/viewer/viewer_clients_test.cpp: schemas, channels,
// messages per topic, whether the log times are in order, and every message that does not
// parse as JSON or validate against its channel's JSON Schema (ajv).
// Usage: node mcap_check.js FILE.mcap RESULT.json
const { McapStreamReader } = require("@mcap/core");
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
fs.writeFileSync(resultFile, JSON.stringify(result, null, 1));
