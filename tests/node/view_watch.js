// node view_watch.js ws://HOST:PORT SECONDS OUT.json: watches roadcast-view as an operator's
// Foxglove would, with Foxglove's own client (@foxglove/ws-protocol on the ws package): subscribes
// to every channel advertised, prints "subscribed" once it has, and after SECONDS writes what it
// got: the scene updates per source (from the frame entity's source_id), the largest message's
// bytes, the statuses. Exits 1 on a client error or a scene that is not JSON, 2 if the server
// closes the connection first.
"use strict";
const fs = require("fs");
const WebSocket = require("ws");
const { FoxgloveClient } = require("@foxglove/ws-protocol");

const [url, seconds, out] = [process.argv[2], Number(process.argv[3]), process.argv[4]];
const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const topicOf = new Map();
const got = { scenes_by_source: {}, largest_message_bytes: 0, statuses: 0 };
let done = false;

const fail = (code, why) => { console.error(`view_watch: ${why}`); process.exit(code); };
client.on("error", (e) => fail(1, `client error: ${e}`));
client.on("close", () => { if (!done) fail(2, "the server closed the connection"); });
client.on("advertise", (channels) => {
  for (const c of channels) topicOf.set(client.subscribe(c.id), c);
  console.log("subscribed");
});
client.on("message", ({ subscriptionId, data }) => {
  got.largest_message_bytes = Math.max(got.largest_message_bytes, data.byteLength);
  const channel = topicOf.get(subscriptionId);
  if (channel.topic === "/roadcast/status") {
    got.statuses += 1;
    return;
  }
  let message;
  try {
    message = JSON.parse(new TextDecoder().decode(data));
  } catch (e) {
    fail(1, `a scene that is not JSON: ${e}`);
  }
  const frame = message.entities.find((e) => e.id.endsWith("/frame"));
  const source = frame ? (frame.metadata.find((kv) => kv.key === "source_id") || {}).value : undefined;
  got.scenes_by_source[source] = (got.scenes_by_source[source] || 0) + 1;
});
setTimeout(() => {
  done = true;
  fs.writeFileSync(out, JSON.stringify(got) + "\n");
  client.close();
  process.exit(0);
}, seconds * 1000);
