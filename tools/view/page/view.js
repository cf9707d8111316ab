// roadcast-view's page: a client of the server's own Foxglove WebSocket stream
// (foxglove.websocket.v1). It keeps the scene's entities as Foxglove does (an update replaces
// entities by id and deletes the ones it names), draws the last updated source's frame from above
// over the map (the /roadcast/map channel, when the view has one), and lists every stage's last
// rc/status. The view is fitted to the agents until the user drags (pan), turns the wheel (zoom
// about the pointer) or clicks an agent (follow it: it stays at the centre, frame after frame); Fit
// goes back. Paused, updates wait (at most kMaxQueued, the oldest dropped) and Step applies them
// one at a time. What it drew is kept in window.roadcastView for tests.
"use strict";

const kMaxQueued = 200;
const kStaleStatusS = 3;
const kFitMarginM = 15;
const kZoomPerWheelPx = 0.002;  // the scale grows by e^(0.002 px) per pixel of wheel turned up
const kMinScalePxPerM = 1e-3, kMaxScalePxPerM = 1e3;
const kClickSlopPx = 4;         // a press that moves less is a click, not a drag
const kPickRadiusPx = 12;       // a click picks the nearest agent this close

const state = {
  channels: new Map(),     // subscription id -> topic
  entities: new Map(),     // entity id -> SceneEntity
  status: new Map(),       // "service instance" -> {status, receivedMs}
  queue: [],
  paused: false,
  queueDropped: 0,
  frameEntityId: null,     // "<source>/frame" of the frame last applied
  map: null,               // {entity, paths: [{path: Path2D, line}]}, drawn in map coordinates
  // How map metres become canvas pixels: (cx, cy) at the canvas's centre, scale px per m; mode
  // "fit" (to the agents, every frame), "free" (where the user put it) or "follow" (agent `follow`
  // at the centre).
  view: { mode: "fit", cx: 0, cy: 0, scale: 1, follow: null },
};
window.roadcastView = {
  framesDrawn: 0, drawn: null, statusCount: 0, map: null,
  viewport: () => ({ ...state.view, width: $("scene").width, height: $("scene").height }),
  toPx: (x, y) => toPx(x, y),
  toMap: (px, py) => toMap(px, py),
};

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

// Map x east to the right, y north up.
function toPx(x, y) {
  const c = $("scene"), v = state.view;
  return [c.width / 2 + (x - v.cx) * v.scale, c.height / 2 - (y - v.cy) * v.scale];
}
function toMap(px, py) {
  const c = $("scene"), v = state.view;
  return [v.cx + (px - c.width / 2) / v.scale, v.cy - (py - c.height / 2) / v.scale];
}

const rgba = (c) => `rgba(${Math.round(c.r * 255)},${Math.round(c.g * 255)},${Math.round(c.b * 255)},${c.a})`;

// "<source>/agent/", the prefix of the ids of the shown frame's agents.
const agentPrefix = () => state.frameEntityId.slice(0, -"frame".length) + "agent/";

function agentsOfFrame() {
  if (!state.frameEntityId) return [];
  const prefix = agentPrefix();
  const agents = [];
  for (const [id, e] of state.entities) if (id.startsWith(prefix)) agents.push(e);
  return agents;
}

// The extent of the points, or null.
function extentOf(points) {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const p of points) {
    minX = Math.min(minX, p.x); maxX = Math.max(maxX, p.x); minY = Math.min(minY, p.y); maxY = Math.max(maxY, p.y);
  }
  return minX <= maxX ? { minX, minY, maxX, maxY } : null;
}

// Where the view is for this frame: fitted to its agents (to the map when there are none), or
// centred on the agent followed (free again when it is gone).
function placeView(agents) {
  const v = state.view, c = $("scene");
  if (v.mode === "follow") {
    const a = agents.find((e) => e.id === v.follow);
    if (a) {
      v.cx = a.cubes[0].pose.position.x;
      v.cy = a.cubes[0].pose.position.y;
      return;
    }
    v.mode = "free";
    v.follow = null;
  }
  if (v.mode !== "fit") return;
  let e = extentOf(agents.map((a) => a.cubes[0].pose.position));
  if (!e && state.map) e = extentOf(state.map.entity.lines.flatMap((l) => l.points));
  if (!e) e = { minX: -10, minY: -10, maxX: 10, maxY: 10 };
  v.scale = Math.min(c.width / (e.maxX - e.minX + 2 * kFitMarginM), c.height / (e.maxY - e.minY + 2 * kFitMarginM));
  v.cx = (e.minX + e.maxX) / 2;
  v.cy = (e.minY + e.maxY) / 2;
}

function showViewport() {
  const v = state.view;
  $("viewport").textContent = v.mode === "fit" ? "fitted to the agents"
    : v.mode === "follow" ? `following agent ${v.follow.slice(v.follow.lastIndexOf("/") + 1)}` : "moved by hand";
}

function strokeLine(ctx, line) {
  ctx.strokeStyle = rgba(line.color);
  ctx.lineWidth = Math.max(1, line.thickness * state.view.scale);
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
}

// The map's lines, made paths in map metres once and drawn through the view's transform.
function setMap(update) {
  const entity = (update.entities || []).find((e) => e.id.startsWith("map/"));
  if (!entity) return;
  const paths = entity.lines.map((line) => {
    const path = new Path2D();
    for (let i = 0; i + 1 < line.points.length; i += 2) {
      path.moveTo(line.points[i].x, line.points[i].y);
      path.lineTo(line.points[i + 1].x, line.points[i + 1].y);
    }
    return { path, line };
  });
  state.map = { entity, paths };
  const meta = metadataOf(entity);
  $("frame-map").textContent = `${meta.file}: ${meta.lanelets} lanelets`;
  window.roadcastView.map = { file: meta.file, lanelets: meta.lanelets, lines: entity.lines.map((l) => l.points.length) };
  draw();
}

function drawMap(ctx) {
  if (!state.map) return;
  const c = $("scene"), v = state.view;
  ctx.save();
  ctx.setTransform(v.scale, 0, 0, -v.scale, c.width / 2 - v.cx * v.scale, c.height / 2 + v.cy * v.scale);
  for (const { path, line } of state.map.paths) {
    ctx.strokeStyle = rgba(line.color);
    ctx.lineWidth = Math.max(line.thickness, 1.5 / v.scale);  // in metres: at least 1.5 px
    ctx.stroke(path);
  }
  ctx.restore();
}

function draw() {
  const canvas = $("scene");
  const ctx = canvas.getContext("2d");
  const frame = state.entities.get(state.frameEntityId);
  const agents = agentsOfFrame();
  placeView(agents);
  showViewport();
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  drawMap(ctx);
  if (!frame) return;
  const meta = metadataOf(frame);
  const prefix = agentPrefix();
  const scale = state.view.scale;

  for (const line of frame.lines) strokeLine(ctx, line);
  for (const a of agents) for (const line of a.lines) strokeLine(ctx, line);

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

// The canvas fills its column, and the window's height below its top.
function sizeCanvas() {
  const canvas = $("scene");
  const box = $("scene-box");
  const width = Math.max(320, Math.floor(box.clientWidth) - 2);
  const height = Math.max(320, Math.floor(window.innerHeight - canvas.getBoundingClientRect().top - 40));
  if (canvas.width !== width || canvas.height !== height) {
    canvas.width = width;
    canvas.height = height;
    draw();
  }
}

// Pan, zoom and follow.
function setupViewControls() {
  const canvas = $("scene");
  let press = null;  // {x, y, moved} of the button held down on the canvas
  canvas.addEventListener("wheel", (e) => {
    e.preventDefault();
    const v = state.view;
    const k = Math.exp(-e.deltaY * kZoomPerWheelPx);
    const scale = Math.min(kMaxScalePxPerM, Math.max(kMinScalePxPerM, v.scale * k));
    if (v.mode === "follow") {
      v.scale = scale;  // about the agent followed
    } else {
      const [mx, my] = toMap(e.offsetX, e.offsetY);  // stays under the pointer
      v.scale = scale;
      v.cx = mx - (e.offsetX - canvas.width / 2) / scale;
      v.cy = my + (e.offsetY - canvas.height / 2) / scale;
      v.mode = "free";
    }
    draw();
  }, { passive: false });
  canvas.addEventListener("pointerdown", (e) => {
    press = { x: e.offsetX, y: e.offsetY, moved: false };
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener("pointermove", (e) => {
    if (!press) return;
    const dx = e.offsetX - press.x, dy = e.offsetY - press.y;
    if (!press.moved && Math.hypot(dx, dy) < kClickSlopPx) return;
    press.moved = true;
    canvas.classList.add("dragging");
    const v = state.view;
    v.cx -= dx / v.scale;
    v.cy += dy / v.scale;
    v.mode = "free";
    v.follow = null;
    press.x = e.offsetX;
    press.y = e.offsetY;
    draw();
  });
  canvas.addEventListener("pointerup", (e) => {
    canvas.classList.remove("dragging");
    if (press && !press.moved) follow(e.offsetX, e.offsetY);
    press = null;
  });
  $("fit").addEventListener("click", () => {
    state.view.mode = "fit";
    state.view.follow = null;
    draw();
  });
}

// A click on an agent follows it (the nearest within kPickRadiusPx).
function follow(px, py) {
  let best = null, bestD = kPickRadiusPx;
  for (const a of agentsOfFrame()) {
    const [ax, ay] = toPx(a.cubes[0].pose.position.x, a.cubes[0].pose.position.y);
    const d = Math.hypot(ax - px, ay - py);
    if (d <= bestD) { best = a; bestD = d; }
  }
  if (!best) return;
  state.view.mode = "follow";
  state.view.follow = best.id;
  draw();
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
    tr.dataset.service = s.service;
    const cells = [s.service.replace(/^roadcast-/, ""), s.instance, s.state, s.frames_in, s.frames_out, s.dropped, refused,
      (s.processing_p50_us / 1000).toFixed(2), (s.processing_p99_us / 1000).toFixed(2), age.toFixed(1)];
    for (const [i, c] of cells.entries()) {
      const td = document.createElement("td");
      td.textContent = String(c);
      if (i === 0) td.title = s.service;
      if (i === 1) td.title = s.instance;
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
          if (!["/roadcast/scene", "/roadcast/status", "/roadcast/map"].includes(c.topic)) continue;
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
    } else if (topic === "/roadcast/map") {
      setMap(payload);
    } else if (topic === "/roadcast/status") {
      state.status.set(`${payload.service} ${payload.instance}`, { status: payload, receivedMs: Date.now() });
      window.roadcastView.statusCount += 1;
      drawHealth();
    }
  };
}

setInterval(drawHealth, 1000);
setupViewControls();
window.addEventListener("resize", sizeCanvas);
sizeCanvas();
connect();
