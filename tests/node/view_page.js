// node view_page.js http://HOST:PORT/ OUT_DIR: loads roadcast-view's page in headless Chromium
// (Debian's /usr/bin/chromium, driven by playwright-core), waits until it has drawn frames and
// every stage's health, pauses it and writes OUT_DIR/page.json: the frame it shows (as the page
// keeps it), the numbers it prints, the health table, and for each agent the canvas's colour at
// the 3x3 pixels it was drawn at; then steps one frame and records that too, and keeps a screenshot
// (OUT_DIR/view.png). Exits 2 when the page draws nothing in time.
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
    const health = [...document.querySelectorAll("#health tbody tr")].map((tr) => [...tr.cells].map((c) => c.textContent));
    return {
      drawn, pixels, health,
      printed: { source: text("frame-source"), sequence: text("frame-sequence"), stamp: text("frame-stamp"),
        agents: text("agent-count"), behavior: text("frame-behavior"), queued: text("queued") },
      framesDrawn: window.roadcastView.framesDrawn,
    };
  });
}

(async () => {
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || "/usr/bin/chromium", args: ["--no-sandbox"] });
  try {
    const page = await browser.newPage({ viewport: { width: 1440, height: 680 } });
    const errors = [];
    page.on("pageerror", (e) => errors.push(String(e)));
    await page.goto(url);
    await page.waitForFunction((n) => window.roadcastView.framesDrawn >= 5 &&
      document.querySelectorAll("#health tbody tr").length >= n, stages, { timeout: 20000 });
    await page.click("#pause");
    // Paused, the frames that come wait; Step needs one.
    await page.waitForFunction(() => /^[1-9]/.test(document.getElementById("queued").textContent), null, { timeout: 5000 });
    const paused = await shown(page);
    await page.screenshot({ path: path.join(outDir, "view.png") });
    await page.click("#step");
    const stepped = await shown(page);
    fs.writeFileSync(path.join(outDir, "page.json"), JSON.stringify({ paused, stepped, errors }, null, 1));
  } catch (e) {
    console.error(`view_page: ${e}`);
    process.exitCode = 2;
  } finally {
    await browser.close();
  }
})();
