// node view_page.js http://HOST:PORT/ OUT_DIR [STAGES]: loads roadcast-view's page in headless
// Chromium (Debian's /usr/bin/chromium, driven by playwright-core) in a 1,280 x 720 window, waits
// until it has drawn frames, the map and every stage's health, pauses it and writes
// OUT_DIR/page.json: the frame it shows (as the page keeps it), the numbers it prints, the health
// table and whether it fits the window, and for each agent the canvas's colour at the 3x3 pixels
// it was drawn at; then steps one frame and records that too, and keeps a screenshot
// (OUT_DIR/view.png, and view-following.png of an agent followed). Then it works the view as a user does and records what moved: the wheel
// zooms about the pointer onto the map's lane bound y = 0 (the canvas's colour there and 20 m
// off it), a drag pans, a click on an agent follows it through the next frame and through a zoom,
// and Fit fits again. Exits 2 when the page draws nothing in time.
"use strict";
const fs = require("fs");
const path = require("path");
const { chromium } = require("playwright-core");

const [url, outDir, stages] = [process.argv[2], process.argv[3], Number(process.argv[4] || 4)];

async function shown(page) {
  return page.evaluate(() => {
    const canvas = document.getElementById("scene");
    const ctx = canvas.getContext("2d");
    const drawn = window.roadcastView.drawn;
    // The 3x3 pixels around each agent's centre: boxes a few pixels wide are anti-aliased at their edges.
    const pixels = drawn.agents.map((a) => Array.from(ctx.getImageData(Math.round(a.px) - 1, Math.round(a.py) - 1, 3, 3).data));
    const text = (id) => document.getElementById(id).textContent;
    const health = [...document.querySelectorAll("#health tbody tr")].map((tr) =>
      [tr.dataset.service, ...[...tr.cells].slice(1).map((c) => c.textContent)]);
    // Every cell of the table inside the window and none cut short (but a long instance name,
    // whole in its title: the host's name is the machine's).
    const cells = [...document.querySelectorAll("#health th, #health td")];
    const table = {
      windowWidth: window.innerWidth,
      pageWidth: document.documentElement.scrollWidth,
      right: Math.max(...cells.map((c) => c.getBoundingClientRect().right)),
      cut: cells.filter((c) => c.scrollWidth > c.clientWidth && c.title !== c.textContent).map((c) => c.textContent),
    };
    return {
      drawn, pixels, health, table,
      printed: { source: text("frame-source"), sequence: text("frame-sequence"), stamp: text("frame-stamp"),
        agents: text("agent-count"), behavior: text("frame-behavior"), queued: text("queued") },
      framesDrawn: window.roadcastView.framesDrawn,
    };
  });
}

// What the view shows: its transform, where a map point is drawn, the colour of the 3x3 pixels there.
async function look(page, x, y) {
  return page.evaluate(([x, y]) => {
    const v = window.roadcastView;
    const [px, py] = v.toPx(x, y);
    const ctx = document.getElementById("scene").getContext("2d");
    const rgb = Array.from(ctx.getImageData(Math.round(px) - 1, Math.round(py) - 1, 3, 3).data);
    return { viewport: v.viewport(), px, py, rgb, followed: document.getElementById("viewport").textContent };
  }, [x, y]);
}

async function workTheView(page) {
  const box = await page.locator("#scene").boundingBox();
  const at = (p) => [box.x + 1 + p.px, box.y + 1 + p.py];  // inside the canvas's 1 px border
  const c = {};
  // Zoom in by e^3 (1,500 px of wheel) with the pointer on the pixel of the lane bound y = 0 at
  // x = 25 m: the map point under it must stay there.
  c.fitted = await look(page, 25, 0);
  const pointer = { px: Math.round(c.fitted.px), py: Math.round(c.fitted.py) };
  const [mx, my] = await page.evaluate(([px, py]) => window.roadcastView.toMap(px, py), [pointer.px, pointer.py]);
  await page.mouse.move(...at(pointer));
  await page.mouse.wheel(0, -1500);
  await page.waitForFunction((s) => window.roadcastView.viewport().scale !== s, c.fitted.viewport.scale);
  c.pointer = { ...pointer, after: (await look(page, mx, my)) };
  c.zoomed = await look(page, 25, 0);
  c.offMap = await look(page, 25, -20);
  // Drag by (120, 60) px.
  await page.mouse.move(...at(c.zoomed));
  await page.mouse.down();
  for (let i = 1; i <= 6; ++i) await page.mouse.move(at(c.zoomed)[0] + 20 * i, at(c.zoomed)[1] + 10 * i);
  await page.mouse.up();
  c.panned = await look(page, 25, 0);
  // Fit, then click an agent: the next frame is drawn about it, and a zoom keeps it there.
  await page.click("#fit");
  c.refitted = await look(page, 25, 0);
  const drawn = await page.evaluate(() => window.roadcastView.drawn);
  const target = drawn.agents[Math.floor(drawn.agents.length / 2)];
  c.clicked = { id: target.id, px: target.px, py: target.py, sequence: drawn.sequence, agents: drawn.agents };
  await page.mouse.click(...at(target));
  c.following = await look(page, 0, 0);
  await page.click("#step");
  c.followedFrame = await page.evaluate(() => window.roadcastView.drawn);
  c.followedView = await look(page, 0, 0);
  await page.mouse.move(box.x + 30, box.y + 30);
  await page.mouse.wheel(0, 200);
  await page.click("#step");
  c.followedZoomedFrame = await page.evaluate(() => window.roadcastView.drawn);
  c.followedZoomedView = await look(page, 0, 0);
  await page.screenshot({ path: path.join(outDir, "view-following.png") });
  await page.click("#fit");
  c.fittedAgain = { view: await look(page, 0, 0), drawn: await page.evaluate(() => window.roadcastView.drawn) };
  c.map = await page.evaluate(() => window.roadcastView.map);
  return c;
}

(async () => {
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || "/usr/bin/chromium", args: ["--no-sandbox"] });
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
    const errors = [];
    page.on("pageerror", (e) => errors.push(String(e)));
    await page.goto(url);
    await page.waitForFunction((n) => window.roadcastView.framesDrawn >= 5 && window.roadcastView.map !== null &&
      document.querySelectorAll("#health tbody tr").length >= n, stages, { timeout: 20000 });
    await page.click("#pause");
    // Paused, the frames that come wait; Step needs one.
    await page.waitForFunction(() => /^[1-9]/.test(document.getElementById("queued").textContent), null, { timeout: 5000 });
    const paused = await shown(page);
    await page.screenshot({ path: path.join(outDir, "view.png") });
    await page.click("#step");
    const stepped = await shown(page);
    const controls = await workTheView(page);
    fs.writeFileSync(path.join(outDir, "page.json"), JSON.stringify({ paused, stepped, controls, errors }, null, 1));
  } catch (e) {
    console.error(`view_page: ${e}`);
    process.exitCode = 2;
  } finally {
    await browser.close();
  }
})();
