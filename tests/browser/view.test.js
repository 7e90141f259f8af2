// `cadseg view` in a real browser (issue 17 item 7): Debian's chromium,
// software GL, driven by playwright-core, against real `cadseg view`
// servers on loopback. Plain node (18+), no test runner: prints one line per
// check, exits 1 on the first failure, 0 when all pass.
// usage: node view.test.js CADSEG_BINARY WORK_DIR [SHARED_DIR]
//   WORK_DIR: scratch folder (made); SHARED_DIR: the shared data (for the
//   ~100k-triangle timing check, made with `cadseg tessellate`; skipped with
//   a printed reason when it or OCCT is missing).
"use strict";
const assert = require("assert");
const fs = require("fs");
const path = require("path");
const { execFileSync } = require("child_process");
let chromium;
try { ({ chromium } = require("playwright-core")); } catch (e) {
  // ctest reads 77 as skipped; CI (scripts/test.sh) sets CADSEG_REQUIRE_BROWSER so that it fails instead.
  console.error(`playwright-core is not installed (run scripts/browser-deps.sh): ${e.message}`);
  process.exit(process.env.CADSEG_REQUIRE_BROWSER ? 1 : 77);
}
const { startViewer, run, rawGet } = require("./viewer-process");
const { leave, openViewer, dragLine, readPixels } = require("./page-helpers");

const [CADSEG, WORK, SHARED] = process.argv.slice(2);
if (!CADSEG || !WORK) { console.error("usage: node view.test.js CADSEG_BINARY WORK_DIR [SHARED_DIR]"); process.exit(2); }
const CHROMIUM = process.env.CADSEG_CHROMIUM || "/usr/bin/chromium";
const t0 = Date.now();
async function waitFor(cond, ms, what) {
  const end = Date.now() + ms;
  while (!(await cond())) {
    if (Date.now() > end) throw new Error(`${what}: not within ${ms} ms`);
    await new Promise(r => setTimeout(r, 100));
  }
}
function ok(what) { console.log(`ok - ${what} (${((Date.now() - t0) / 1000).toFixed(1)} s)`); }

async function demoChecks(browser, mesh) {
  const v = await startViewer(CADSEG, mesh);
  try {
    const { page } = await openViewer(browser, v.url);
    // Renders: a drawn canvas is mostly not the background colour.
    const region = await readPixels(page, "region");
    assert(region.drawn > 0.05, `canvas nearly blank: ${region.drawn} of its pixels drawn`);
    ok(`canvas drawn (${(100 * region.drawn).toFixed(0)}% of pixels)`);
    // Framing: the whole model right of the panel, not cut by the canvas's edges.
    const panel = await page.locator("#panel").boundingBox(), vp = page.viewportSize(), [bx0, by0, bx1, by1] = region.box;
    assert(bx0 > panel.x + panel.width && bx1 < vp.width && by0 > 0 && by1 < vp.height,
           `model drawn at x ${bx0}..${bx1}, y ${by0}..${by1}: under the panel (right edge ${panel.x + panel.width}) or cut off`);
    ok(`framing: model drawn at x ${bx0}..${bx1}, y ${by0}..${by1}, right of the panel (${panel.x + panel.width})`);
    // Hover: the region under the mouse is lightened and its table row marked.
    await page.mouse.move((bx0 + bx1) / 2, (by0 + by1) / 2);
    await page.waitForSelector("#regions tr.hov", { timeout: 5000 });
    const hovered = await page.evaluate(() => window.cadsegTest.pixels());
    assert.notStrictEqual(hovered.hash, region.hash, "hovering a region changed no pixel");
    assert(await page.isVisible("#hover"), "no hover box");
    await page.mouse.move(5, vp.height - 5);
    await page.waitForSelector("#regions tr.hov", { state: "detached", timeout: 5000 });
    ok(`hovered region highlighted: ${(await page.textContent("#hover")).split("\n")[1]}`);
    const type = await readPixels(page, "type"), split = await readPixels(page, "split");
    assert(/dense/.test(await page.textContent("#legend")), "no legend for the split mode");
    assert.notStrictEqual(region.hash, type.hash, "region and type colours give the same picture");
    assert.notStrictEqual(type.hash, split.hash, "type and split colours give the same picture");
    assert.notStrictEqual(region.hash, split.hash, "region and split colours give the same picture");
    ok("colour modes region, type, split differ");
    // Legend per mode, region table with fitted parameters and formatted areas.
    const table = await page.$$eval("#regions tr[data-region]", rows => rows.map(r => r.textContent));
    assert(table.length > 0, "no region table");
    assert(!table.some(t => /e\+\d/.test(t)), `raw exponent in the region table: ${table.find(t => /e\+\d/.test(t))}`);
    ok(`region table: ${table.length} rows`);
    // Click a row: highlight (the others dimmed); again: isolate (the others hidden); a third time: all.
    const base = await readPixels(page, "region");
    const row = page.locator("#regions tr[data-region]").first();
    await row.click();
    const lit = await page.evaluate(() => window.cadsegTest.pixels());
    await row.click();
    const alone = await page.evaluate(() => window.cadsegTest.pixels());
    await row.click();
    const all = await page.evaluate(() => window.cadsegTest.pixels());
    await page.mouse.move(5, 690);  // off the table: no hovered region
    assert.notStrictEqual(lit.hash, base.hash, "highlighting a region changed nothing");
    assert(alone.drawn < lit.drawn, `isolating a region did not hide the others (${alone.drawn} vs ${lit.drawn})`);
    assert(Math.abs(all.drawn - base.drawn) < 1e-9, "a third click did not show all regions again");
    ok(`region highlight and isolate (${(100 * alone.drawn).toFixed(0)}% drawn isolated)`);

    // Drag the dividing line: split colours follow before the release; the
    // release re-segments with a visible busy state that ends.
    const before = await readPixels(page, "split");
    const drag = await dragLine(page, 0.15, 0.85, 6);
    assert(drag.busyOnRelease, "no busy state after releasing the line (button enabled, no progress shown)");
    const during = drag.pixels;
    assert.notStrictEqual(during.hash, before.hash, "dragging the log m line did not change the split colours");
    ok(`dragging the line recolours (line ${drag.line.toFixed(3)}), busy state shown on release`);
    await page.waitForFunction(() => window.cadsegTest.idle(), null, { timeout: 60000 });
    const status = await page.textContent("#status");
    assert(!/error/i.test(status), `re-segment ended in an error: ${status}`);
    const query = await page.evaluate(() => window.cadsegTest.lastQuery);
    assert(/split_log_m=/.test(query), `re-segment query has no line: ${query}`);
    ok(`re-segment completed (${query})`);

    // Export = `cadseg segment` with the same parameters, byte for byte.
    const logm = new URLSearchParams(query).get("split_log_m");
    const prefix = path.join(WORK, "segment-ref");
    run(CADSEG, ["segment", mesh, "-o", prefix, "--quiet", `--split-log-m=${logm}`]);
    for (const [what, ext] of [["pred", "pred.txt"], ["ply", "ply"], ["json", "json"]]) {
      const [dl] = await Promise.all([page.waitForEvent("download"), page.click(`#export-${what}`)]);
      const got = fs.readFileSync(await dl.path()), want = fs.readFileSync(`${prefix}.${ext}`);
      if (what === "json") {
        const a = JSON.parse(got), b = JSON.parse(want);
        delete a.timings; delete b.timings;
        assert.deepStrictEqual(a, b, "exported JSON differs from `cadseg segment`'s beyond timings");
      } else {
        assert(got.equals(want), `exported ${ext} differs from \`cadseg segment\`'s (${got.length} vs ${want.length} bytes)`);
      }
      ok(`export ${dl.suggestedFilename()} matches cadseg segment${what === "json" ? " (without timings)" : " byte for byte"}`);
    }
    await paramChecks(page);
    await checkServer(v, mesh);
    // A stopped server is an error in the page, not only in the console.
    v.stop();
    await new Promise(r => setTimeout(r, 500));
    await page.click("#reseg");
    await page.waitForFunction(() => /not reachable/.test(document.getElementById("status").textContent), null, { timeout: 10000 });
    ok(`stopped server shown: ${await page.textContent("#status")}`);
    await page.close();
  } finally { v.stop(); }
}

// The parameter panel re-runs; a bad value is an error shown in the page.
async function paramChecks(page) {
  await page.click("#params-box summary");
  const input = page.locator("#params tr", { hasText: "α_p" }).first().locator("input");
  await input.fill("1abc");
  await page.click("#rerun");
  await page.waitForFunction(() => window.cadsegTest.idle() && /error/.test(document.getElementById("status").textContent),
                             null, { timeout: 30000 });
  const msg = await page.textContent("#status");
  assert(/alpha_p/.test(msg), `the error does not name the parameter: ${msg}`);
  ok(`a bad parameter is an error in the page: ${msg.slice(0, 100)}`);
  const snap0 = await page.evaluate(() => window.cadsegTest.regionSnapshot());
  await input.fill("0.99");
  await page.click("#rerun");
  await page.waitForFunction(() => window.cadsegTest.idle() && /alpha_p=0\.99(&|$)/.test(window.cadsegTest.lastQuery), null,
                             { timeout: 60000 });
  const status = await page.textContent("#status");
  assert(!/error/.test(status), `re-run with α_p 0.99 failed: ${status}`);
  ok(`parameter panel re-runs (${await page.evaluate(() => window.cadsegTest.lastQuery)})`);
  // Stable colours: with α_p 0.99 the part has more regions (ids move); a
  // region found again (the same faces) keeps its colour.
  const snap1 = await page.evaluate(() => window.cadsegTest.regionSnapshot());
  const was = new Map(snap0.map(r => [r.key, r.colour]));
  const again = snap1.filter(r => was.has(r.key)), changed = again.filter(r => was.get(r.key) !== r.colour);
  assert(snap1.length !== snap0.length && again.length > 0,
         `the re-run should change the regions but keep some (${snap0.length} -> ${snap1.length}, ${again.length} found again)`);
  assert.strictEqual(changed.length, 0, `${changed.length} of ${again.length} regions found again changed colour`);
  ok(`stable colours: ${snap0.length} -> ${snap1.length} regions, the ${again.length} found again kept their colour`);
}

async function checkServer(v, mesh) {
  // A second viewer on the taken port fails, saying so.
  const second = run(CADSEG, ["view", mesh, "--port", String(v.port), "--serve-seconds", "5"], { allowFail: true });
  assert.strictEqual(second.status, 2, `second viewer on port ${v.port} exited ${second.status}`);
  assert(/in use/i.test(second.stderr), `second viewer's message does not say the port is in use: ${second.stderr}`);
  ok(`second viewer on taken port ${v.port} refused: ${second.stderr.trim().split("\n")[0]}`);
  const token = new URL(v.url).searchParams.get("token");
  const evil = await rawGet(v.port, `/api/info?token=${token}`, `evil.example:${v.port}`);
  assert.strictEqual(evil.status, 421, `wrong Host header answered ${evil.status}`);
  const good = await rawGet(v.port, `/api/info?token=${token}`, `127.0.0.1:${v.port}`);
  assert.strictEqual(good.status, 200, `right Host header answered ${good.status}`);
  const noToken = await rawGet(v.port, "/api/info", `127.0.0.1:${v.port}`);
  assert.strictEqual(noToken.status, 403, `no token answered ${noToken.status}`);
  ok("wrong Host refused (421), missing token refused (403)");
}

// ~100k triangles: page load to the mesh drawn, recolour per drag update.
async function largeChecks(browser) {
  if (process.env.CADSEG_SANITIZED === "1") { console.log("skip - 100k timing: sanitizer build (times do not apply)"); return; }
  const step = SHARED && path.join(SHARED, "data", "real", "occt__r0901_ec.step");
  if (!step || !fs.existsSync(step)) { console.log(`skip - 100k timing: no shared STEP ${step || "(no SHARED_DIR)"}`); return; }
  const prefix = path.join(WORK, "r0901_ec.100k");
  if (!fs.existsSync(`${prefix}.stl`)) {
    const t = run(CADSEG, ["tessellate", step, "-o", prefix, "--relative", "--linear-deflection", "0.00032",
                           "--angular-deflection", "0.13", "--quiet"], { allowFail: true });
    if (t.status !== 0) { console.log(`skip - 100k timing: cadseg tessellate failed (built without OCCT?): ${t.stderr.trim()}`); return; }
  }
  const v = await startViewer(CADSEG, `${prefix}.stl`);
  try {
    // Three loads (the machine may be shared: the best of three is the
    // page's own time); a page left cancels its segmentation in the server.
    const loads = [];
    let triangles = 0;
    for (let i = 0; i < 3; i++) {
      const o = await openViewer(browser, v.url, i > 0);
      loads.push(o.loadMs); triangles = o.triangles;
      if (i === 0) await recolourCheck(o.page, triangles);
      await leave(o.page);
    }
    // The last page's segmentation was cancelled: the server is free at once.
    const t = Date.now(), busy = await rawGet(v.port, `/api/progress?token=${new URL(v.url).searchParams.get("token")}`, `127.0.0.1:${v.port}`);
    assert(busy.status === 200, `progress answered ${busy.status}`);
    await waitFor(async () => !JSON.parse((await rawGet(v.port, `/api/progress?token=${new URL(v.url).searchParams.get("token")}`, `127.0.0.1:${v.port}`)).body).running, 20000, "the server still segments for a page that was left");
    ok(`leaving the page cancelled its segmentation (server idle ${((Date.now() - t) / 1000).toFixed(1)} s later)`);
    const best = Math.min(...loads);
    assert(triangles > 80000, `the large mesh has only ${triangles} triangles`);
    assert(best < 2000, `page load to mesh drawn took ${loads.map(x => x.toFixed(0)).join(", ")} ms at ${triangles} triangles (bar 2000)`);
    ok(`page load to mesh drawn at ${triangles} triangles: best ${best.toFixed(0)} ms of ${loads.map(x => x.toFixed(0)).join(", ")}`);
  } finally { v.stop(); }
}

async function recolourCheck(page, triangles) {
  const drag = await dragLine(page, 0.2, 0.8, 12);
  const ms = await page.evaluate(() => window.cadsegTest.recolourMs.slice());
  assert(ms.length >= 10, `only ${ms.length} recolours timed during the drag`);
  const worst = Math.max(...ms), mean = ms.reduce((a, b) => a + b, 0) / ms.length;
  assert(worst < 50, `recolour took up to ${worst.toFixed(1)} ms per update (bar 50): ${ms.map(x => x.toFixed(1)).join(" ")}`);
  ok(`recolour per drag update at ${triangles} triangles: mean ${mean.toFixed(1)} ms, max ${worst.toFixed(1)} ms over ${ms.length} (line ${drag.line.toFixed(2)})`);
}

(async () => {
  fs.mkdirSync(WORK, { recursive: true });
  const demo = path.join(WORK, "demo");
  run(CADSEG, ["demo", "-o", demo]);  // the first built-in part
  const mesh = path.join(demo, fs.readdirSync(demo).find(f => f.endsWith(".stl")));
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ["--headless=new", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
  });
  try {
    await demoChecks(browser, mesh);
    await largeChecks(browser);
  } finally { await browser.close(); }
  console.log(`all browser checks passed in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
})().catch(e => { console.error(`FAIL - ${e.message}`); process.exit(1); });
