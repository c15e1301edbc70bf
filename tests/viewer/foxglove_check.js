// Connects Foxglove's reference client (@foxglove/ws-protocol) to walknet_view, subscribes
// to every advertised channel, validates every message against the JSON Schema its
// channel advertised (ajv), sends hostile client messages, unsubscribes one channel, and
// writes what it saw as JSON for tests/viewer/viewer_clients_test.cpp.
// Usage: node foxglove_check.js WS_URL RESULT.json
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const WebSocket = require("ws");
const Ajv2020 = require("ajv/dist/2020").default;
const fs = require("fs");

const [url, resultFile] = process.argv.slice(2);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function main() {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const result = { server_info: null, channels: [], counts: {}, invalid: {}, decode_errors: 0, statuses: 0,
                   after_unsubscribe: 0, schema_errors: {} };
  const channels = new Map();  // id -> channel
  const validators = new Map();  // channel id -> validate
  const subscriptions = new Map();  // subscription id -> channel
  const ajv = new Ajv2020({ strict: false, allErrors: false });
  let unsubscribed = null, unsubscribedAt = 0;
  client.on("serverInfo", (info) => { result.server_info = info; });
  client.on("status", () => { result.statuses += 1; });
  client.on("advertise", (list) => {
    for (const c of list) {
      channels.set(c.id, c);
      try { validators.set(c.id, ajv.compile(JSON.parse(c.schema))); }
      catch (e) { result.schema_errors[c.topic] = String(e); }
    }
  });
  client.on("message", ({ subscriptionId, data }) => {
    const c = subscriptions.get(subscriptionId);
    if (!c) return;
    if (unsubscribed === subscriptionId && Date.now() > unsubscribedAt + 200) result.after_unsubscribe += 1;
    result.counts[c.topic] = (result.counts[c.topic] || 0) + 1;
    let msg;
    try { msg = JSON.parse(new TextDecoder().decode(new Uint8Array(data.buffer, data.byteOffset, data.byteLength))); }
    catch (e) { result.decode_errors += 1; return; }
    const validate = validators.get(c.id);
    if (validate && !validate(msg) && !result.invalid[c.topic])
      result.invalid[c.topic] = JSON.stringify(validate.errors).slice(0, 400);
  });
  await new Promise((resolve, reject) => { ws.once("open", resolve); ws.once("error", reject); });
  await sleep(1000);
  // Hostile client messages: each must be answered with a status, none may stop the server.
  ws.send("not json");
  ws.send(JSON.stringify({ op: "nope" }));
  ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 1, channelId: 999999 }] }));
  ws.send(Buffer.from([1, 2, 3]));
  for (const c of channels.values()) subscriptions.set(client.subscribe(c.id), c);
  result.channels = [...channels.values()].map(({ id, topic, encoding, schemaName, schemaEncoding }) =>
    ({ id, topic, encoding, schemaName, schemaEncoding }));
  await sleep(3000);
  for (const [sub, c] of subscriptions)
    if (c.topic.endsWith("BODY_STATE") && !c.topic.includes("walknet_view")) {
      client.unsubscribe(sub);
      unsubscribed = sub;
      unsubscribedAt = Date.now();
      result.unsubscribed_topic = c.topic;
      result.count_before_unsubscribe = result.counts[c.topic] || 0;
      break;
    }
  await sleep(1500);
  fs.writeFileSync(resultFile, JSON.stringify(result, null, 1));
  client.close();
}
main().then(() => process.exit(0)).catch((e) => { console.error(e); process.exit(1); });
