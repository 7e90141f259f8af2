// cadseg view, the panel: the region table (type, faces, area in model
// units, fitted parameters; click to highlight, again to isolate), the
// hover box, the parameter panel (from /api/params, strict values checked by
// the server), the export of the current segmentation (/api/export: the
// bytes `cadseg segment` writes).
"use strict";
const fmtNum = new Intl.NumberFormat("en", { maximumSignificantDigits: 4 });
// Model units as given, 4 significant digits, no exponent; tiny values keep
// their digits (0.0001234), huge ones get thousands separators.
function num(v) { return Number.isFinite(v) ? fmtNum.format(v) : String(v); }
function deg(rad) { return `${num(rad * 180 / Math.PI)}°`; }
function vecText(v) { return `(${v.map(x => num(Math.abs(x) < 5e-7 ? 0 : x)).join(", ")})`; }
function surfaceText(r) {
  const p = r.params || {};
  switch (r.type) {
    case "plane": return `n ${vecText(p.normal)}, d ${num(p.d)}`;
    case "cylinder": return `r ${num(p.radius)}, axis ${vecText(p.axis_dir)}`;
    case "cone": return `half angle ${deg(p.half_angle)}, apex ${vecText(p.apex)}`;
    case "sphere": return `r ${num(p.radius)}, centre ${vecText(p.center)}`;
    case "torus": return `R ${num(p.major)}, r ${num(p.minor)}`;
    default: return "";
  }
}
function segmentationArrived() {
  regionColours();
  if (selected >= seg.regions.length) { selected = -1; isolated = false; }
  hovered = -1;
  buildColors(); showStats(); showLegend(); showRegions(); showLine(); draw(false);
}
function showStats() {
  const s = seg.stats;
  document.getElementById("stats").textContent =
    `${s.f} triangles, ${s.f_d} dense, ${seg.regions.length} regions (${seg.seconds.toFixed(3)} s)`;
}
function showRegions() {
  const total = seg.regions.reduce((a, r) => a + r.area, 0) || 1;
  const rows = seg.regions.map((r, i) => ({ r, i })).sort((a, b) => b.r.area - a.r.area);
  document.getElementById("regions").innerHTML =
    `<tr class="muted"><td></td><td>type</td><td class="num">faces</td><td class="num">area</td><td>surface</td></tr>` +
    rows.map(({ r, i }) => `<tr data-region="${i}" title="region ${i}, rms ${num(r.rms)}, ${(100 * r.area / total).toFixed(1)}% of the area">` +
      `<td>${swatch(r.colour)}</td><td>${r.type}</td><td class="num">${r.faces}</td><td class="num">${num(r.area)}</td>` +
      `<td>${surfaceText(r)}</td></tr>`).join("");
  markRows();
}
function markRows() {
  for (const tr of document.querySelectorAll("#regions tr[data-region]")) {
    const i = +tr.dataset.region;
    tr.classList.toggle("sel", i === selected); tr.classList.toggle("hov", i === hovered);
  }
}
// Click: highlight; the same row again: isolate; a third time: all.
document.getElementById("regions").addEventListener("click", e => {
  const tr = e.target.closest("tr[data-region]");
  if (!tr) return;
  const i = +tr.dataset.region;
  if (i !== selected) { selected = i; isolated = false; }
  else if (!isolated) isolated = true;
  else { selected = -1; isolated = false; }
  markRows(); buildColors(); draw(false);
});
document.getElementById("regions").addEventListener("mouseover", e => {
  const tr = e.target.closest("tr[data-region]");
  if (tr && +tr.dataset.region !== hovered) { hovered = +tr.dataset.region; markRows(); buildColors(); redraw(); }
});
function hoverFace(f) {
  const hv = document.getElementById("hover");
  const r = f >= 0 && f < nTri ? seg.region[f] : -1;
  if (r !== hovered) { hovered = r; markRows(); buildColors(); draw(false); }
  if (f < 0 || f >= nTri) { hv.style.display = "none"; return; }
  const reg = r >= 0 ? seg.regions[r] : null;
  hv.style.display = "block";
  hv.textContent = `triangle ${f}\n` + (reg ? `region ${r}: ${reg.type}\n${reg.faces} faces, area ${num(reg.area)}` +
    (surfaceText(reg) ? `\n${surfaceText(reg)}` : "") : "in no region") + (seg.dense[f] ? "\n(dense)" : "\n(sparse)");
}

// The parameter panel: the registry's parameters with a paper symbol (the
// main ones), the §3 line left to the plot. The server checks each value.
let paramInfo = [];
async function initParams() {
  paramInfo = (await (await api("/api/params")).json()).filter(p => p.symbol && p.key !== "split.log_m_threshold");
  document.getElementById("params").innerHTML = paramInfo.map((p, i) =>
    `<tr title="${p.help.replace(/"/g, "&quot;")}; ${p.range}"><td>${p.symbol}</td>` +
    `<td><input data-i="${i}" value="${p.default}"></td><td class="muted">${p.unit || ""}</td></tr>`).join("");
}
// The query of the values changed from the defaults ("&key=value...").
function paramQuery() {
  let q = "";
  for (const el of document.querySelectorAll("#params input")) {
    const p = paramInfo[+el.dataset.i], v = el.value.trim();
    if (v !== p.default) q += `&${encodeURIComponent(p.key)}=${encodeURIComponent(v)}`;
  }
  return q;
}
document.getElementById("rerun").addEventListener("click", () => { preview = null; loadSegmentation(paramQuery()); });
document.getElementById("defaults").addEventListener("click", () => {
  for (const el of document.querySelectorAll("#params input")) el.value = paramInfo[+el.dataset.i].default;
  preview = null; loadSegmentation("");
});

// Export: the server's bytes for what this page last received.
for (const what of ["pred", "json", "ply"])
  document.getElementById(`export-${what}`).addEventListener("click", () => {
    if (!seg) return showStatus("error: nothing to export before the first segmentation");
    const a = document.createElement("a");
    a.href = `/api/export?page=${PAGE}&what=${what}&token=${encodeURIComponent(TOKEN)}`;
    a.download = "";
    document.body.appendChild(a); a.click(); a.remove();
  });
