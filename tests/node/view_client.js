// node view_client.js ws://HOST:PORT SCENES OUT.jsonl: connects to roadcast-view with Foxglove's
// own client (@foxglove/ws-protocol on the ws package), subscribes to every channel advertised,
// checks every SceneUpdate against Foxglove's published JSON schema of foxglove.SceneUpdate
// (@foxglove/schemas) and writes, for each, what it shows: the frame's metadata and every agent's
// id and position; the map's one SceneUpdate (/roadcast/map, when advertised, latched: it must
// come once, after the subscription) is checked the same way and its entity written to
// OUT.jsonl.map.json. Stops after SCENES scene updates, at least one status and the map; exits 1
// on a message that is not valid, 2 on a timeout.
"use strict";
const fs = require("fs");
const WebSocket = require("ws");
const Ajv = require("ajv");
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const { SceneUpdate } = require("@foxglove/schemas/jsonschema");

const [url, wanted, out] = [process.argv[2], Number(process.argv[3]), process.argv[4]];
const validScene = new Ajv({ strict: false, allErrors: true }).compile(SceneUpdate);
const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const topicOf = new Map();
const lines = [];
let scenes = 0, statuses = 0, maps = 0, mapEntity = null, serverName = null;
let mapAdvertised = false;

const fail = (code, why) => { console.error(`view_client: ${why}`); process.exit(code); };
setTimeout(() => fail(2, `timed out with ${scenes} scene updates and ${statuses} statuses`), 30000);

client.on("serverInfo", (info) => { serverName = info.name; });
client.on("error", (e) => fail(1, `client error: ${e}`));
client.on("status", (s) => console.error(`view_client: server status ${s.level}: ${s.message}`));
client.on("advertise", (channels) => {
  for (const c of channels) {
    if (c.encoding !== "json" || c.schemaEncoding !== "jsonschema") fail(1, `channel ${c.topic}: ${c.encoding}/${c.schemaEncoding}`);
    JSON.parse(c.schema);  // the advertised schema must be JSON
    mapAdvertised ||= c.topic === "/roadcast/map";
    topicOf.set(client.subscribe(c.id), c);
  }
});
client.on("message", ({ subscriptionId, data }) => {
  const channel = topicOf.get(subscriptionId);
  const message = JSON.parse(new TextDecoder().decode(data));
  if (channel.topic === "/roadcast/status") {
    statuses += 1;
    if (typeof message.service !== "string") fail(1, "a status without a service");
  } else if (channel.topic === "/roadcast/map") {
    if (!validScene(message)) fail(1, `a map SceneUpdate Foxglove's schema refuses: ${JSON.stringify(validScene.errors.slice(0, 3))}`);
    maps += 1;
    mapEntity = message.entities[0];
  } else if (channel.topic === "/roadcast/scene") {
    if (channel.schemaName !== "foxglove.SceneUpdate") fail(1, `scene channel's schema ${channel.schemaName}`);
    if (!validScene(message)) fail(1, `a SceneUpdate Foxglove's schema refuses: ${JSON.stringify(validScene.errors.slice(0, 3))}`);
    const frame = message.entities.find((e) => e.id.endsWith("/frame"));
    const meta = Object.fromEntries(frame.metadata.map((kv) => [kv.key, kv.value]));
    const agents = message.entities.filter((e) => e.id.includes("/agent/")).map((e) => ({
      id: Number(e.id.slice(e.id.lastIndexOf("/") + 1)),
      x: e.cubes[0].pose.position.x,
      y: e.cubes[0].pose.position.y,
      modes: e.lines.filter((l) => l.type === 0).length,
      ellipses: e.lines.filter((l) => l.type === 1).length,
    }));
    lines.push(JSON.stringify({ server: serverName, meta, agents, edges: frame.lines[0].points.length / 2, deletions: message.deletions.length }));
    scenes += 1;
  }
  if (scenes >= wanted && statuses >= 1 && (maps >= 1 || !mapAdvertised)) {
    if (maps > 1) fail(1, `the map came ${maps} times`);
    if (mapEntity) fs.writeFileSync(`${out}.map.json`, JSON.stringify(mapEntity));
    fs.writeFileSync(out, lines.join("\n") + "\n");
    client.close();
    process.exit(0);
  }
});
