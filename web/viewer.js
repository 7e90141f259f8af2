// cadseg view, the page's core: WebGL drawing and picking, the camera and
// framing, the API calls, loading the mesh and segmentations, the busy
// state, and the hooks the browser tests read (window.cadsegTest).
"use strict";
const stages = { script: performance.now() };  // ms since navigation start, for the tests
const canvas = document.getElementById("gl");
const gl = canvas.getContext("webgl", { antialias: true }) || canvas.getContext("experimental-webgl");
stages.context = performance.now();
if (!gl) {
  document.getElementById("stats").textContent = "error: this browser gives no WebGL context (enable hardware " +
    "acceleration or WebGL); the segmentation is still at /api/segment";
  throw new Error("no WebGL");
}
let mesh = null, seg = null, mode = "region", nTri = 0;
// The per-run token from the printed URL guards every /api/ request; the
// page id lets the server cancel this page's superseded segmentations.
const TOKEN = new URLSearchParams(location.search).get("token") || "";
const PAGE = Math.random().toString(36).slice(2, 12);
const test = { stages, meshDrawnMs: 0, segmentations: 0, busyLog: [], recolourMs: [], lastQuery: "" };
function showStatus(msg, info) {
  const el = document.getElementById("status"); el.textContent = msg || ""; el.className = info ? "row info" : "row";
}
async function api(path) {
  let r;
  try { r = await fetch(path, { headers: { "X-Cadseg-Token": TOKEN } }); }
  catch (e) { throw new Error("the cadseg view server is not reachable (stopped?): " + e.message); }
  if (r.status === 409) return null;  // superseded by this page's newer request
  if (!r.ok) throw new Error(`${path.split("?")[0]}: HTTP ${r.status}: ${await r.text()}`);
  return r;
}
let buffers = {}, pickFb = null;
const PANEL_W = 330;  // the panel's width and margins: the model is framed right of it
const cam = { yaw: 0.6, pitch: 1.05, dist: 2.5, pan: [0, 0, 0], size: 1, centre: [0, 0, 0] };

function shader(src, type) {
  const s = gl.createShader(type); gl.shaderSource(s, src); gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
  return s;
}
function program(vs, fs) {
  const p = gl.createProgram();
  gl.attachShader(p, shader(vs, gl.VERTEX_SHADER)); gl.attachShader(p, shader(fs, gl.FRAGMENT_SHADER));
  gl.linkProgram(p); return p;
}
// Colours are RGBA bytes per vertex; alpha 0 hides the face (isolate).
const VS = `attribute vec3 pos; attribute vec3 nrm; attribute vec4 col; uniform mat4 mvp; uniform mat3 nm;
varying vec4 vcol; varying vec3 vn; void main(){ gl_Position = mvp*vec4(pos,1.0); vn = nm*nrm; vcol = col; }`;
const FS = `precision mediump float; varying vec4 vcol; varying vec3 vn; uniform float lit;
void main(){ if (vcol.a < 0.5) discard; float d = abs(normalize(vn).z);
  gl_FragColor = vec4(mix(vcol.rgb, vcol.rgb*(0.35+0.65*d), lit), 1.0); }`;
const prog = program(VS, FS);

function mat4mul(a, b) { const r = new Float32Array(16);
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) { let s = 0; for (let k = 0; k < 4; k++) s += a[k*4+j]*b[i*4+k]; r[i*4+j] = s; }
  return r; }
// The share of the canvas's width left of the free area (the panel).
function panelShare() { return canvas.clientWidth > 2 * PANEL_W ? PANEL_W / canvas.clientWidth : 0; }
function matrices() {
  const w = canvas.width, h = canvas.height, f = 1 / Math.tan(0.4);
  const near = cam.dist * 0.01, far = cam.dist + 4 * cam.size;
  const P = new Float32Array([f*h/w,0,0,0, 0,f,0,0, 0,0,(far+near)/(near-far),-1, 0,0,2*far*near/(near-far),0]);
  P[8] = -panelShare();  // the view's centre in the middle of the area right of the panel
  const cy = Math.cos(cam.yaw), sy = Math.sin(cam.yaw), cp = Math.cos(cam.pitch), sp = Math.sin(cam.pitch);
  const Rz = [cy,sy,0,0, -sy,cy,0,0, 0,0,1,0, 0,0,0,1];  // yaw about z (CAD parts are often z-up), then pitch
  const Rx = [1,0,0,0, 0,cp,-sp,0, 0,sp,cp,0, 0,0,0,1];
  let V = mat4mul(Rx, Rz);
  const T = new Float32Array([1,0,0,0, 0,1,0,0, 0,0,1,0, -cam.pan[0],-cam.pan[1],-cam.pan[2],1]);
  V = mat4mul(V, T);
  V[14] -= cam.dist;
  const N = new Float32Array([V[0],V[1],V[2], V[4],V[5],V[6], V[8],V[9],V[10]]);
  return { mvp: mat4mul(P, V), nm: N };
}
// Framing: the bounding sphere fits the area right of the panel, both ways.
function resetView() {
  const aspect = Math.max(0.2, canvas.clientWidth * (1 - panelShare()) / Math.max(1, canvas.clientHeight));
  const half = Math.min(0.4, Math.atan(Math.tan(0.4) * aspect)), radius = 0.5 * Math.sqrt(3) * cam.size;
  Object.assign(cam, { yaw: 0.6, pitch: 1.05, pan: cam.centre.slice(), dist: 1.05 * radius / Math.sin(half) });
  draw(false);
}
function upload(name, data) {
  if (!buffers[name]) buffers[name] = gl.createBuffer();
  gl.bindBuffer(gl.ARRAY_BUFFER, buffers[name]); gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
}
function buildGeometry() {
  const P = mesh.pos, T = mesh.tri; nTri = T.length / 3;
  const pos = new Float32Array(nTri * 9), nrm = new Float32Array(nTri * 9);
  for (let f = 0; f < nTri; f++) {
    const a = T[3*f]*3, b = T[3*f+1]*3, c = T[3*f+2]*3;
    const ux = P[b]-P[a], uy = P[b+1]-P[a+1], uz = P[b+2]-P[a+2], vx = P[c]-P[a], vy = P[c+1]-P[a+1], vz = P[c+2]-P[a+2];
    let nx = uy*vz-uz*vy, ny = uz*vx-ux*vz, nz = ux*vy-uy*vx; const l = Math.hypot(nx,ny,nz) || 1; nx/=l; ny/=l; nz/=l;
    for (let k = 0; k < 3; k++) {
      const v = T[3*f+k]*3, o = 9*f+3*k;
      pos[o] = P[v]; pos[o+1] = P[v+1]; pos[o+2] = P[v+2];
      nrm[o] = nx; nrm[o+1] = ny; nrm[o+2] = nz;
    }
  }
  upload("pos", pos); upload("nrm", nrm);
  colourBytes = new Uint8Array(nTri * 12);
}
// The picking colours (face id + 1 as RGB), made on the first hover.
function buildPickColours() {
  const u32 = new Uint32Array(nTri * 3);
  for (let f = 0; f < nTri; f++) { const c = ((f + 1) | 0xff000000) >>> 0; u32[3*f] = c; u32[3*f+1] = c; u32[3*f+2] = c; }
  upload("pick", new Uint8Array(u32.buffer));
}
// Recolour (timed for the tests): per face the colour of the current mode
// (colours.js faceColourTable) into RGBA bytes, uploaded once.
let colourBytes = null;
function buildColors() {
  const t = performance.now();
  const out = colourBytes, u32 = new Uint32Array(out.buffer), table = faceColourTable();
  for (let f = 0; f < nTri; f++) { const c = table(f); u32[3*f] = c; u32[3*f+1] = c; u32[3*f+2] = c; }
  upload("col", out);
  const ms = performance.now() - t;
  if (plotDrag) test.recolourMs.push(ms);
  return ms;
}
function attrib(name, buf, size, type, normalise) {
  const loc = gl.getAttribLocation(prog, name);
  gl.bindBuffer(gl.ARRAY_BUFFER, buffers[buf]); gl.enableVertexAttribArray(loc);
  gl.vertexAttribPointer(loc, size, type, normalise, 0, 0);
}
function draw(picking) {
  if (!mesh || !buffers.col) return;
  const m = matrices();
  gl.enable(gl.DEPTH_TEST);
  gl.clearColor(picking ? 0 : 0.13, picking ? 0 : 0.14, picking ? 0 : 0.17, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.useProgram(prog);
  gl.uniformMatrix4fv(gl.getUniformLocation(prog, "mvp"), false, m.mvp);
  gl.uniformMatrix3fv(gl.getUniformLocation(prog, "nm"), false, m.nm);
  gl.uniform1f(gl.getUniformLocation(prog, "lit"), picking ? 0 : 1);
  attrib("pos", "pos", 3, gl.FLOAT, false); attrib("nrm", "nrm", 3, gl.FLOAT, false);
  attrib("col", picking ? "pick" : "col", 4, gl.UNSIGNED_BYTE, true);
  gl.drawArrays(gl.TRIANGLES, 0, nTri * 3);
  if (!picking && !test.meshDrawnMs) test.meshDrawnMs = performance.now();
}
let frameQueued = false;
function redraw() {
  if (frameQueued) return;
  frameQueued = true;
  requestAnimationFrame(() => { frameQueued = false; draw(false); });
}
function resize(noDraw) {
  const d = window.devicePixelRatio || 1;
  canvas.width = canvas.clientWidth * d; canvas.height = canvas.clientHeight * d;
  gl.viewport(0, 0, canvas.width, canvas.height);
  pickFb = null;
  if (noDraw !== true) draw(false);
}
function pickAt(x, y) {
  if (!buffers.pick) buildPickColours();
  if (!pickFb) {
    pickFb = gl.createFramebuffer(); const tex = gl.createTexture(), depth = gl.createRenderbuffer();
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, canvas.width, canvas.height, 0, gl.RGBA, gl.UNSIGNED_BYTE, null);
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT16, canvas.width, canvas.height);
    gl.bindFramebuffer(gl.FRAMEBUFFER, pickFb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  }
  gl.bindFramebuffer(gl.FRAMEBUFFER, pickFb);
  draw(true);
  const px = new Uint8Array(4), d = window.devicePixelRatio || 1;
  gl.readPixels(Math.floor(x*d), Math.floor(canvas.height - y*d), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  return (px[0] | (px[1] << 8) | (px[2] << 16)) - 1;
}
let requests = 0, poller = null;
function setBusy(on) {
  test.busyLog.push(on);
  for (const id of ["reseg", "auto", "rerun"]) document.getElementById(id).disabled = on;
  document.getElementById("busy").hidden = !on;
  if (on && !poller) poller = setInterval(pollProgress, 250);
  if (!on && poller) { clearInterval(poller); poller = null; }
}
async function pollProgress() {
  try {
    const r = await api(`/api/progress?page=${PAGE}`);
    const p = r && await r.json();
    if (!p || !p.mine) return;
    document.getElementById("prog").value = p.share;
    document.getElementById("stage").textContent = ` ${p.stage} ${(100 * p.share).toFixed(0)}%`;
  } catch (e) { showStatus("error: " + e.message); }
}
// Segments with the query's parameters (strict: a bad value is an error shown
// here); a newer call supersedes an older one, here and in the server.
async function loadSegmentation(query) {
  const mine = ++requests;
  setBusy(true); showStatus("segmenting...", true);
  try {
    const r = await api(`/api/segment?page=${PAGE}` + (query || ""));
    if (!r || mine !== requests) return;  // a newer request replaced this one
    const s = await r.json();
    if (mine !== requests) return;
    seg = s; test.lastQuery = query || ""; test.segmentations++;
    segmentationArrived();
    showStatus("");
  } catch (e) { if (mine === requests) showStatus("error: " + e.message); }
  finally { if (mine === requests) setBusy(false); }
}
async function init() {
  if (!TOKEN) showStatus("error: this URL has no ?token=...; open the URL that cadseg view printed");
  setBusy(true); showStatus("loading the mesh...", true);
  const [info, buf] = await Promise.all([api("/api/info").then(r => r.json()), api("/api/mesh").then(r => r.arrayBuffer())]);
  document.getElementById("file").textContent = `${info.file}, ${info.triangles} triangles`;
  stages.fetched = performance.now();
  const hdr = new Uint32Array(buf, 0, 2);
  mesh = { pos: new Float32Array(buf, 8, hdr[0] * 3), tri: new Uint32Array(buf, 8 + hdr[0] * 12, hdr[1] * 3) };
  let lo = [1e30,1e30,1e30], hi = [-1e30,-1e30,-1e30];
  for (let i = 0; i < mesh.pos.length; i += 3) for (let k = 0; k < 3; k++) {
    lo[k] = Math.min(lo[k], mesh.pos[i+k]); hi[k] = Math.max(hi[k], mesh.pos[i+k]); }
  cam.size = Math.max(hi[0]-lo[0], hi[1]-lo[1], hi[2]-lo[2]) || 1;
  cam.centre = [(lo[0]+hi[0])/2, (lo[1]+hi[1])/2, (lo[2]+hi[2])/2];
  buildGeometry();
  stages.geometry = performance.now();
  // Drawn in grey at once; the colours follow with the first segmentation.
  new Uint32Array(colourBytes.buffer).fill(0xffa09890); upload("col", colourBytes);
  resize(true); resetView();
  initParams().catch(e => showStatus("error: " + e.message));
  await loadSegmentation("");
}
let drag = null, hoverAt = null;
canvas.addEventListener("mousedown", e => { drag = { x: e.clientX, y: e.clientY, shift: e.shiftKey }; });
window.addEventListener("mouseup", () => { drag = null; });
window.addEventListener("mousemove", e => {
  if (drag) {
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y; drag.x = e.clientX; drag.y = e.clientY;
    if (drag.shift) { const k = cam.dist / canvas.clientHeight; cam.pan[0] -= dx * k * Math.cos(cam.yaw); cam.pan[1] += dx * k * Math.sin(cam.yaw); cam.pan[2] += dy * k; }
    else { cam.yaw += dx * 0.01; cam.pitch = Math.max(-1.57, Math.min(1.57, cam.pitch + dy * 0.01)); }
    redraw(); return;
  }
  if (!seg || e.target !== canvas) { if (hoverAt === null) return; hoverAt = null; hoverFace(-1); return; }
  // One pick per frame, however fast the mouse moves.
  const queued = hoverAt !== null && hoverAt.queued;
  hoverAt = { x: e.clientX, y: e.clientY, queued: true };
  if (!queued) requestAnimationFrame(() => { const h = hoverAt; if (!h) return; h.queued = false; hoverFace(pickAt(h.x, h.y)); });
});
canvas.addEventListener("wheel", e => { e.preventDefault(); cam.dist *= Math.exp(e.deltaY * 0.001); redraw(); }, { passive: false });
for (const el of document.querySelectorAll("input[name=mode]"))
  el.addEventListener("change", e => { mode = e.target.value; buildColors(); showLegend(); draw(false); });
document.getElementById("reseg").addEventListener("click", () => loadSegmentation(paramQuery() + "&split_log_m=" + line));
document.getElementById("auto").addEventListener("click", () => loadSegmentation(paramQuery() + "&split_log_m=none"));
document.getElementById("reset").addEventListener("click", resetView);
window.addEventListener("resize", () => resize());
// Leaving the page cancels its segmentation in the server.
window.addEventListener("pagehide", () => navigator.sendBeacon(`/api/cancel?page=${PAGE}&token=${encodeURIComponent(TOKEN)}`));

// For the browser tests (tests/browser): state and a pixel read of the canvas.
window.cadsegTest = Object.assign(test, {
  idle: () => requests > 0 && document.getElementById("busy").hidden,
  triangles: () => nTri,
  line: () => line,
  previewLoaded: () => preview !== null,
  // Per region: a hash of its face set and type, and its colour.
  regionSnapshot: () => {
    const h = seg.regions.map(r => [2166136261, r]);
    for (let f = 0; f < seg.region.length; f++) { const r = seg.region[f]; if (r >= 0) h[r][0] = Math.imul(h[r][0] ^ f, 16777619) >>> 0; }
    return h.map(([x, r]) => ({ key: `${r.type}:${r.faces}:${x}`, colour: r.colour.join(",") }));
  },
  pixels: () => {
    draw(false);
    const w = canvas.width, h = canvas.height, px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    let drawn = 0, hash = 2166136261, x0 = w, x1 = -1, y0 = h, y1 = -1;
    for (let i = 0; i < px.length; i += 4) {
      if (Math.abs(px[i] - 33) + Math.abs(px[i+1] - 36) + Math.abs(px[i+2] - 43) > 6) {
        drawn++; const x = (i >> 2) % w, y = h - 1 - Math.floor((i >> 2) / w);
        x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
      }
      hash = Math.imul(hash ^ (px[i] | (px[i+1] << 8) | (px[i+2] << 16)), 16777619) >>> 0;
    }
    // box: the drawn pixels' extent in CSS pixels from the top left
    const d = window.devicePixelRatio || 1;
    return { drawn: drawn / (w * h), hash, box: [x0 / d, y0 / d, (x1 + 1) / d, (y1 + 1) / d] };
  },
});
