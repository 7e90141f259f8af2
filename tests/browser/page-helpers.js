// Page-side steps of the browser tests, through the page's test hooks
// (window.cadsegTest in web/viewer.js): open and wait for the first
// segmentation, read the canvas pixels per colour mode, drag the log m line.
"use strict";

// Opens url; resolves once the mesh is drawn and (unless meshOnly) the first
// segmentation shown: { page, loadMs (navigation start to the mesh drawn), triangles }.
async function openViewer(browser, url, meshOnly) {
  const page = await browser.newPage({ viewport: { width: 1100, height: 700 }, acceptDownloads: true });
  const errors = [];
  page.on("pageerror", e => errors.push(e.message));
  page.on("console", m => { if (m.type() === "error") errors.push(m.text()); });
  await page.goto(url);
  await page.waitForFunction(() => window.cadsegTest && window.cadsegTest.meshDrawnMs > 0, null, { timeout: 30000 });
  const progressShown = await page.evaluate(() => window.cadsegTest.busyLog.includes(true));
  if (!progressShown) throw new Error("no progress shown before the first segmentation");
  if (!meshOnly)
    await page.waitForFunction(() => window.cadsegTest.segmentations > 0 && window.cadsegTest.idle(), null,
                               { timeout: 120000 });
  if (errors.length) throw new Error(`page errors: ${errors.join("; ")}`);
  const r = await page.evaluate(() => ({ loadMs: window.cadsegTest.meshDrawnMs, triangles: window.cadsegTest.triangles() }));
  return { page, ...r };
}

// Switches the colour mode with its radio button and reads the canvas:
// { drawn: share of pixels not the background, hash: of all pixels }.
async function readPixels(page, mode) {
  await page.check(`input[name=mode][value=${mode}]`);
  return page.evaluate(() => window.cadsegTest.pixels());
}

// Drags the white line on the log m plot from share `from` to `to` of the
// plot's height in `steps` moves, reads the canvas before releasing, then
// releases and reports whether the busy state was showing at once.
async function dragLine(page, from, to, steps) {
  const box = await page.locator("#plot").boundingBox();
  const x = box.x + box.width / 2;
  await page.mouse.move(x, box.y + box.height * from);
  await page.mouse.down();
  await page.waitForFunction(() => window.cadsegTest.previewLoaded(), null, { timeout: 30000 });
  await page.evaluate(() => { window.cadsegTest.recolourMs.length = 0; });
  // One move per frame, as a hand would: each recolour is timed.
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(x, box.y + box.height * (from + (to - from) * i / steps));
    await page.evaluate(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))));
  }
  const pixels = await page.evaluate(() => window.cadsegTest.pixels());
  const line = await page.evaluate(() => window.cadsegTest.line());
  // Release inside the page so the busy state is read in the same task.
  const busyOnRelease = await page.evaluate(() => {
    window.dispatchEvent(new MouseEvent("mouseup", { bubbles: true }));
    return document.getElementById("reseg").disabled && !document.getElementById("busy").hidden;
  });
  await page.mouse.up();
  return { pixels, line, busyOnRelease };
}

// Leaves the page (its pagehide beacon cancels its segmentation), closes it.
async function leave(page) {
  await page.goto("about:blank");
  await page.close();
}

module.exports = { leave, openViewer, readPixels, dragLine };
