// node view_guard.js PORT MAX_CLIENTS: what roadcast-view (on 127.0.0.1:PORT, --max-clients
// MAX_CLIENTS, a small --max-buffered-mb) lets a web page and a hostile client do, with the ws
// package's real WebSocket client and Node's HTTP client:
// 1. the Host and Origin a browser sends: another site's page, and a name rebound to 127.0.0.1,
//    are refused (403, on the WebSocket and on the page); the view's own page, Foxglove's web app
//    and programs that send no Origin are served;
// 2. a subscribe of 10,000 bad elements gets one reply, well under 1 KB;
// 3. a client that sends and never reads the replies is closed once they pass the cap;
// 4. connections accepted that never finish their handshake count against MAX_CLIENTS: one more
//    client is refused until they go, then served.
// Prints a line per check; exits 1 if any fails.
"use strict";
const http = require("http");
const net = require("net");
const WebSocket = require("ws");

const port = Number(process.argv[2]);
const maxClients = Number(process.argv[3]);
const url = `ws://127.0.0.1:${port}`;
const subprotocol = "foxglove.websocket.v1";
let failed = 0;
const check = (ok, what) => {
  console.log(`${ok ? "ok" : "FAIL"}: ${what}`);
  if (!ok) failed += 1;
};
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// Opens a WebSocket; resolves {opened, status, ws} once it opened (serverInfo received) or failed.
function connect(options = {}) {
  return new Promise((resolve) => {
    const ws = new WebSocket(url, [subprotocol], options);
    const timer = setTimeout(() => { ws.terminate(); resolve({ opened: false, status: "timeout" }); }, 5000);
    ws.on("unexpected-response", (req, res) => { clearTimeout(timer); resolve({ opened: false, status: res.statusCode }); ws.terminate(); });
    ws.on("error", (e) => { clearTimeout(timer); resolve({ opened: false, status: e.code || String(e) }); });
    ws.once("message", (data) => {
      clearTimeout(timer);
      resolve({ opened: JSON.parse(data.toString()).op === "serverInfo", status: 101, ws });
    });
  });
}

function get(host) {
  return new Promise((resolve) => {
    http.get({ host: "127.0.0.1", port, path: "/", headers: { Host: host } }, (res) => { res.resume(); resolve(res.statusCode); })
      .on("error", (e) => resolve(e.code));
  });
}

async function origins() {
  const cases = [
    [{ origin: "http://evil.example" }, false, "another site's page"],
    [{ headers: { Host: `rebound.example:${port}` } }, false, "a name rebound to 127.0.0.1 (Host)"],
    [{ origin: `http://127.0.0.1:${port}` }, true, "the view's own page"],
    [{ origin: "https://app.foxglove.dev" }, true, "Foxglove's web app"],
    [{}, true, "a program that sends no Origin"],
  ];
  for (const [options, served, who] of cases) {
    const c = await connect(options);
    check(c.opened === served && (served || c.status === 403), `${who}: ${c.opened ? "served" : `refused (${c.status})`}`);
    if (c.ws) c.ws.close();
    await sleep(200);  // gone before the next: MAX_CLIENTS is small
  }
  const rebound = await get(`rebound.example:${port}`);
  await sleep(200);
  const own = await get(`127.0.0.1:${port}`);
  check(rebound === 403 && own === 200, `the page: ${rebound} for a rebound name, ${own} for the address`);
}

async function oneReplyPerMessage() {
  const c = await connect();
  if (!c.opened) return check(false, `a client to flood with: ${c.status}`);
  const replies = [];
  c.ws.on("message", (data) => { const m = JSON.parse(data.toString()); if (m.op === "status") replies.push(data.length); });
  const flood = JSON.stringify({ op: "subscribe", subscriptions: new Array(10000).fill(0) });
  for (let i = 0; i < 3; i++) c.ws.send(flood);
  for (let i = 0; i < 50 && replies.length < 3; i++) await sleep(100);
  await sleep(300);
  check(replies.length === 3 && Math.max(...replies) < 1024,
    `3 subscribes of 10,000 bad elements (${flood.length} bytes each): ${replies.length} replies, largest ${Math.max(0, ...replies)} bytes`);
  c.ws.close();
}

async function notReadingIsClosed() {
  const c = await connect();
  if (!c.opened) return check(false, `a client that does not read: ${c.status}`);
  let closed = null;
  c.ws.on("close", (code) => { closed = code; });
  c.ws._socket.pause();  // reads nothing more: the replies pile up in the kernel, then in the view
  // Each one byte, each answered by a status of some 80: 15 MB of replies, more than the kernel's
  // socket buffers hold.
  for (let i = 0; i < 200000; i++) c.ws.send("x");
  await sleep(1000);
  c.ws._socket.resume();
  for (let i = 0; i < 200 && closed === null; i++) await sleep(100);
  // 1008 once the replies before the close frame are read; 1006 if the view's close timed out first.
  check(closed === 1008 || closed === 1006,
    `200,000 messages sent without reading a reply: ${closed === null ? "still connected after 20 s" : `closed, code ${closed}`}`);
  c.ws.terminate();
}

async function pendingHandshakesCount() {
  await sleep(500);  // the connections above are gone
  const silent = [];
  for (let i = 0; i < maxClients; i++) {
    const s = net.connect(port, "127.0.0.1");
    s.on("error", () => {});
    silent.push(s);
  }
  await sleep(500);
  const over = await connect();
  check(!over.opened, `a client beside ${maxClients} connections with no handshake: ${over.opened ? "served" : `refused (${over.status})`}`);
  if (over.ws) over.ws.close();
  for (const s of silent) s.destroy();
  await sleep(500);
  const after = await connect();
  check(after.opened, `once they are gone: ${after.opened ? "served" : `refused (${after.status})`}`);
  if (after.ws) after.ws.close();
}

(async () => {
  await origins();
  await oneReplyPerMessage();
  await notReadingIsClosed();
  await pendingHandshakesCount();
  process.exit(failed ? 1 : 0);
})();
