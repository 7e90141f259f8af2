// cadseg view, colours: per mode, per face RGBA (as one little-endian
// uint32); region colours stable across re-segments (a hash of the region's
// type and its rounded fitted surface, not its index); the selected region
// highlighted or isolated, the hovered one lightened; the legend per mode.
"use strict";
const TYPE_COLORS = { plane: [140,158,191], cylinder: [64,191,89], cone: [191,89,217],
                      sphere: [242,140,51], torus: [242,217,64], freeform: [230,77,77] };
const SPLIT_COLORS = { dense: [230,64,64], sparse: [64,191,77] };
const GREY = [128, 128, 128];
let selected = -1, isolated = false, hovered = -1;

function rgba(c, a) { return (c[0] | (c[1] << 8) | (c[2] << 16) | ((a === undefined ? 255 : a) << 24)) >>> 0; }
function mixRgb(c, d, t) { return [0, 1, 2].map(k => Math.round(c[k] + (d[k] - c[k]) * t)); }

// A region's key: its type and fitted surface, lengths rounded to 1/500 of
// the model's size, directions to 0.02 with a fixed sign, so that the same
// surface found again keeps its colour.
function regionKey(r) {
  const len = cam.size / 500, p = r.params || {};
  const q = (v, step) => Math.round(v / step);
  const dir = (d) => { if (!d) return [];
    const s = Math.abs(d[0]) > 1e-3 ? Math.sign(d[0]) : Math.abs(d[1]) > 1e-3 ? Math.sign(d[1]) : Math.sign(d[2]) || 1;
    return d.map(v => q(s * v, 0.02)); };
  const pt = (x) => (x || []).map(v => q(v, len));
  switch (r.type) {
    case "plane": { const s = Math.abs(p.normal[0]) > 1e-3 ? Math.sign(p.normal[0]) : Math.abs(p.normal[1]) > 1e-3 ? Math.sign(p.normal[1]) : Math.sign(p.normal[2]) || 1;
      return ["plane", ...dir(p.normal), q(s * p.d, len)].join(","); }
    case "cylinder": {  // the axis point moved to the axis's closest point to the origin
      const a = p.axis_dir, t = a[0]*p.axis_point[0] + a[1]*p.axis_point[1] + a[2]*p.axis_point[2];
      return ["cylinder", ...dir(a), ...pt(p.axis_point.map((v, k) => v - t * a[k])), q(p.radius, len)].join(","); }
    case "cone": return ["cone", ...pt(p.apex), ...dir(p.axis_dir), q(p.half_angle, 0.01)].join(",");
    case "sphere": return ["sphere", ...pt(p.center), q(p.radius, len)].join(",");
    case "torus": return ["torus", ...pt(p.center), ...dir(p.axis_dir), q(p.major, len), q(p.minor, len)].join(",");
    default: return ["freeform", q(Math.sqrt(r.area), len), r.faces].join(",");
  }
}
function hashColour(key) {
  let h = 2166136261;
  for (let i = 0; i < key.length; i++) h = Math.imul(h ^ key.charCodeAt(i), 16777619) >>> 0;
  const hue = (h % 360) / 60, sat = 0.45 + ((h >>> 9) % 40) / 100, val = 0.65 + ((h >>> 17) % 30) / 100;
  const c = val * sat, x = c * (1 - Math.abs(hue % 2 - 1)), m = val - c;
  const [r, g, b] = hue < 1 ? [c, x, 0] : hue < 2 ? [x, c, 0] : hue < 3 ? [0, c, x] : hue < 4 ? [0, x, c] : hue < 5 ? [x, 0, c] : [c, 0, x];
  return [r, g, b].map(v => Math.round(255 * (v + m)));
}
function regionColours() { for (const r of seg.regions) r.colour = hashColour(regionKey(r)); }

// The per-face colour function of the current mode, selection and hover.
function faceColourTable() {
  const R = seg ? seg.region : null;
  const base = seg ? seg.regions.map(r => mode === "type" ? (TYPE_COLORS[r.type] || GREY) : r.colour) : [];
  const table = base.map((c, i) => {
    if (selected >= 0 && i !== selected) return isolated ? 0 : rgba(mixRgb(c, [70, 72, 80], 0.75));
    return rgba(i === hovered ? mixRgb(c, [255, 255, 255], 0.45) : c);
  });
  const hide = selected >= 0 && isolated, grey = hide ? 0 : rgba(GREY);
  if (mode === "split") {
    // While the line is dragged, the side follows the preview (plot.js).
    const P = preview, L = line, D = seg ? seg.dense : null, byLine = plotDrag && P;
    const side = [rgba(SPLIT_COLORS.sparse), rgba(SPLIT_COLORS.dense)];
    const dim = hide ? [0, 0] : [rgba(mixRgb(SPLIT_COLORS.sparse, [70, 72, 80], 0.75)), rgba(mixRgb(SPLIT_COLORS.dense, [70, 72, 80], 0.75))];
    const isDense = byLine ? (f => (P[f] < L ? 1 : 0)) : (f => D[f]);
    if (selected < 0) return byLine ? (f => side[P[f] < L ? 1 : 0]) : (f => side[D[f]]);
    return f => (R[f] === selected ? side : dim)[isDense(f)];
  }
  if (!R) return () => rgba(GREY);
  return f => { const r = R[f]; return r >= 0 ? table[r] : grey; };
}

function swatch(c) { return `<span class="sw" style="background:rgb(${c.join(",")})"></span>`; }
function showLegend() {
  const el = document.getElementById("legend");
  if (!seg) { el.innerHTML = ""; return; }
  if (mode === "type") {
    const n = {}; for (const r of seg.regions) n[r.type] = (n[r.type] || 0) + 1;
    el.innerHTML = Object.keys(TYPE_COLORS).map(t => `<tr><td>${swatch(TYPE_COLORS[t])}${t}</td><td>${n[t] || 0} regions</td></tr>`).join("");
  } else if (mode === "split") {
    const d = seg.dense.reduce((a, v) => a + v, 0);
    el.innerHTML = `<tr><td>${swatch(SPLIT_COLORS.dense)}dense (log m below the line)</td><td>${d} faces</td></tr>` +
      `<tr><td>${swatch(SPLIT_COLORS.sparse)}sparse</td><td>${seg.dense.length - d} faces</td></tr>`;
  } else {
    el.innerHTML = `<tr><td class="muted">one colour per region, from its type and fitted surface (the same surface ` +
      `keeps its colour across re-segments); grey: in no region</td></tr>`;
  }
}
