// roadcast-view's page: a client of the server's own Foxglove WebSocket stream
// (foxglove.websocket.v1). It keeps the scene's entities as Foxglove does (an update replaces
// entities by id and deletes the ones it names), draws the last updated source's frame from above,
// fitted to its agents, and lists every stage's last rc/status. Paused, updates wait (at most
// kMaxQueued, the oldest dropped) and Step applies them one at a time. What it drew is kept in
// window.roadcastView for tests.
"use strict";

const kMaxQueued = 200;
const kStaleStatusS = 3;

const state = {
  channels: new Map(),     // subscription id -> topic
  entities: new Map(),     // entity id -> SceneEntity
  status: new Map(),       // "service instance" -> {status, receivedMs}
  queue: [],
  paused: false,
  queueDropped: 0,
  frameEntityId: null,     // "<source>/frame" of the frame last applied
};
window.roadcastView = { framesDrawn: 0, drawn: null, statusCount: 0 };

const $ = (id) => document.getElementById(id);

function metadataOf(entity) {
  const m = {};
  for (const kv of entity.metadata || []) m[kv.key] = kv.value;
  return m;
}

function yawOf(q) { return 2 * Math.atan2(q.z, q.w); }

function applyUpdate(update) {
  for (const d of update.deletions || []) {
    if (d.type === 1) state.entities.clear(); else state.entities.delete(d.id);
  }
  for (const e of update.entities || []) {
    state.entities.set(e.id, e);
    if (e.id.endsWith("/frame")) state.frameEntityId = e.id;
  }
}

function draw() {
  const frame = state.entities.get(state.frameEntityId);
  if (!frame) return;
  const meta = metadataOf(frame);
  const prefix = state.frameEntityId.slice(0, -"frame".length) + "agent/";
  const agents = [];
  for (const [id, e] of state.entities) if (id.startsWith(prefix)) agents.push(e);

  const canvas = $("scene");
  const ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const a of agents) {
    const p = a.cubes[0].pose.position;
    minX = Math.min(minX, p.x); maxX = Math.max(maxX, p.x); minY = Math.min(minY, p.y); maxY = Math.max(maxY, p.y);
  }
  if (agents.length === 0) { minX = minY = -10; maxX = maxY = 10; }
  const margin = 15;  // m
  const scale = Math.min(canvas.width / (maxX - minX + 2 * margin), canvas.height / (maxY - minY + 2 * margin));
  const cx = (minX + maxX) / 2, cy = (minY + maxY) / 2;
  // Map x east to the right, y north up.
  const toPx = (x, y) => [canvas.width / 2 + (x - cx) * scale, canvas.height / 2 - (y - cy) * scale];
  const rgba = (c) => `rgba(${Math.round(c.r * 255)},${Math.round(c.g * 255)},${Math.round(c.b * 255)},${c.a})`;

  const strokeLine = (line) => {
    ctx.strokeStyle = rgba(line.color);
    ctx.lineWidth = Math.max(1, line.thickness * scale);
    ctx.beginPath();
    const pts = line.points;
    if (line.type === 2) {
      for (let i = 0; i + 1 < pts.length; i += 2) {
        ctx.moveTo(...toPx(pts[i].x, pts[i].y));
        ctx.lineTo(...toPx(pts[i + 1].x, pts[i + 1].y));
      }
    } else {
      pts.forEach((p, i) => (i === 0 ? ctx.moveTo(...toPx(p.x, p.y)) : ctx.lineTo(...toPx(p.x, p.y))));
      if (line.type === 1) ctx.closePath();
    }
    ctx.stroke();
  };
  for (const line of frame.lines) strokeLine(line);
  for (const a of agents) for (const line of a.lines) strokeLine(line);

  const drawn = [];
  const behaviors = {};
  for (const a of agents) {
    const cube = a.cubes[0];
    const p = cube.pose.position;
    const [px, py] = toPx(p.x, p.y);
    ctx.save();
    ctx.translate(px, py);
    ctx.rotate(-yawOf(cube.pose.orientation));
    const l = Math.max(3, cube.size.x * scale), w = Math.max(2, cube.size.y * scale);
    ctx.fillStyle = rgba({ ...cube.color, a: 1 });
    ctx.fillRect(-l / 2, -w / 2, l, w);
    ctx.restore();
    const behavior = metadataOf(a).behavior || "unknown";
    behaviors[behavior] = (behaviors[behavior] || 0) + 1;
    drawn.push({ id: a.id.slice(prefix.length), x: p.x, y: p.y, px, py, behavior });
  }

  $("frame-source").textContent = meta.source_id;
  $("frame-sequence").textContent = meta.sequence;
  $("frame-stamp").textContent = meta.stamp_ns;
  $("agent-count").textContent = String(agents.length);
  $("frame-graph").textContent = meta.graph;
  $("frame-shards").textContent = meta.forecast_shards;
  $("frame-labels").textContent = meta.labels;
  $("frame-behavior").textContent = Object.keys(behaviors).sort().map((k) => `${k} ${behaviors[k]}`).join(", ");
  window.roadcastView.framesDrawn += 1;
  window.roadcastView.drawn = { source_id: meta.source_id, sequence: meta.sequence, stamp_ns: meta.stamp_ns, agents: drawn };
}

function drawHealth() {
  const body = $("health").tBodies[0];
  const rows = [...state.status.values()].sort((a, b) =>
    (a.status.service + a.status.instance).localeCompare(b.status.service + b.status.instance));
  const now = Date.now();
  body.replaceChildren(...rows.map(({ status: s, receivedMs }) => {
    const tr = document.createElement("tr");
    const age = (now - receivedMs) / 1000;
    if (age > kStaleStatusS) tr.className = "stale";
    const refused = Object.values(s.rejected || {}).reduce((x, y) => x + y, 0);
    const cells = [s.service, s.instance, s.state, s.frames_in, s.frames_out, s.dropped, refused,
      (s.processing_p50_us / 1000).toFixed(2), (s.processing_p99_us / 1000).toFixed(2), age.toFixed(1)];
    for (const [i, c] of cells.entries()) {
      const td = document.createElement("td");
      td.textContent = String(c);
      if (i === 2) td.className = s.state;
      tr.appendChild(td);
    }
    return tr;
  }));
}

function showQueue() {
  $("queued").textContent = state.paused ? `${state.queue.length} frames waiting` + (state.queueDropped ? `, ${state.queueDropped} dropped` : "") : "";
}

function onScene(update) {
  if (state.paused) {
    state.queue.push(update);
    if (state.queue.length > kMaxQueued) { state.queue.shift(); state.queueDropped += 1; }
    showQueue();
    return;
  }
  applyUpdate(update);
  draw();
}

$("pause").addEventListener("click", () => {
  state.paused = !state.paused;
  $("pause").textContent = state.paused ? "Resume" : "Pause";
  $("step").disabled = !state.paused;
  if (!state.paused) {
    for (const u of state.queue) applyUpdate(u);
    state.queue = [];
    state.queueDropped = 0;
    draw();
  }
  showQueue();
});
$("step").addEventListener("click", () => {
  const u = state.queue.shift();
  if (u) { applyUpdate(u); draw(); }
  showQueue();
});

function connect() {
  const ws = new WebSocket(`ws://${location.host}/`, ["foxglove.websocket.v1"]);
  ws.binaryType = "arraybuffer";
  const decoder = new TextDecoder();
  let nextSubscription = 0;
  ws.onopen = () => { $("connection").textContent = "connected"; $("connection").className = "state open"; };
  ws.onclose = () => {
    $("connection").textContent = "disconnected, retrying";
    $("connection").className = "state";
    state.channels.clear();
    setTimeout(connect, 1000);
  };
  ws.onmessage = (event) => {
    if (typeof event.data === "string") {
      const m = JSON.parse(event.data);
      if (m.op === "advertise") {
        const subscriptions = [];
        for (const c of m.channels) {
          if (c.topic !== "/roadcast/scene" && c.topic !== "/roadcast/status") continue;
          const id = nextSubscription++;
          state.channels.set(id, c.topic);
          subscriptions.push({ id, channelId: c.id });
        }
        ws.send(JSON.stringify({ op: "subscribe", subscriptions }));
      } else if (m.op === "status") {
        console.warn(`roadcast-view: ${m.message}`);
      }
      return;
    }
    const view = new DataView(event.data);
    if (view.getUint8(0) !== 1) return;
    const topic = state.channels.get(view.getUint32(1, true));
    const payload = JSON.parse(decoder.decode(new Uint8Array(event.data, 13)));
    if (topic === "/roadcast/scene") {
      onScene(payload);
    } else if (topic === "/roadcast/status") {
      state.status.set(`${payload.service} ${payload.instance}`, { status: payload, receivedMs: Date.now() });
      window.roadcastView.statusCount += 1;
      drawHealth();
    }
  };
}

setInterval(drawHealth, 1000);
connect();
