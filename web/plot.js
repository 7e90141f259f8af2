// cadseg view, the log m plot (paper Figs. 3 and 9): the sorted curve with
// the paper's and the automatic lines marked; the dividing line dragged with
// the mouse, the split colours following (from /api/logm), a re-segment with
// the new line on release.
"use strict";
let line = 0, preview = null, plotDrag = false;
const plot = document.getElementById("plot"), pc = plot.getContext("2d");
function plotY(v) {
  const lo = seg.log_m_range[0], hi = seg.log_m_range[1], h = plot.height;
  return h - 6 - (h - 12) * (v - lo) / ((hi - lo) || 1);
}
function plotValue(y) {
  const lo = seg.log_m_range[0], hi = seg.log_m_range[1], h = plot.height;
  return Math.max(lo, Math.min(hi, lo + (h - 6 - y) * ((hi - lo) || 1) / (h - 12)));
}
function hline(v, colour, dash) {
  pc.strokeStyle = colour; pc.setLineDash(dash); pc.beginPath();
  pc.moveTo(0, plotY(v)); pc.lineTo(plot.width, plotY(v)); pc.stroke(); pc.setLineDash([]);
}
function drawPlot() {
  if (!seg || !seg.log_m_curve) return;
  const w = plot.width, c = seg.log_m_curve;
  pc.clearRect(0, 0, w, plot.height);
  pc.strokeStyle = "#aaa"; pc.lineWidth = 1.5; pc.beginPath();
  c.forEach((v, i) => { const x = w * i / Math.max(1, c.length - 1); i ? pc.lineTo(x, plotY(v)) : pc.moveTo(x, plotY(v)); });
  pc.stroke(); pc.lineWidth = 1;
  hline(seg.paper_log_m, "#fc6", [4, 3]); hline(seg.auto_log_m, "#6cf", [2, 2]); hline(line, "#fff", []);
  pc.fillStyle = "#fff"; pc.fillText(line.toFixed(2), 4, Math.max(10, plotY(line) - 3));
}
function showLine() {
  line = seg.threshold_log_m; drawPlot();
  document.getElementById("logmv").textContent = (+seg.threshold_log_m).toFixed(2);
  document.getElementById("autov").textContent = (+seg.auto_log_m).toFixed(2);
}
// The preview is per parameter set without the line (the line moves on it).
let previewQuery = null;
async function loadPreview() {
  const q = paramQuery();
  if (preview && previewQuery === q) return;
  const r = await api(`/api/logm?page=${PAGE}` + q);
  if (r) { preview = new Float32Array(await r.arrayBuffer()); previewQuery = q; }
}
let plotFrame = false, plotY0 = 0;
function plotMove(e) {
  plotY0 = (e.clientY - plot.getBoundingClientRect().top) * plot.height / plot.clientHeight;
  if (plotFrame) return;  // one recolour per frame however fast the mouse moves
  plotFrame = true;
  requestAnimationFrame(() => {
    plotFrame = false;
    if (!seg) return;
    line = plotValue(plotY0);
    document.getElementById("logmv").textContent = line.toFixed(2);
    drawPlot();
    if (preview && mode === "split" && plotDrag) { buildColors(); draw(false); }
  });
}
plot.addEventListener("mousedown", async e => {
  if (!seg) return;
  plotDrag = true;
  if (mode !== "split") { mode = "split"; document.querySelector("input[value=split]").checked = true; showLegend(); }
  plotMove(e);
  try { await loadPreview(); plotMove(e); } catch (err) { showStatus("error: " + err.message); }
});
window.addEventListener("mousemove", e => { if (plotDrag) plotMove(e); });
window.addEventListener("mouseup", () => {
  if (!plotDrag) return;
  plotDrag = false;
  if (seg) line = plotValue(plotY0);
  loadSegmentation(paramQuery() + "&split_log_m=" + line);
});
