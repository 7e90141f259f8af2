// A `cadseg view` child process for the browser tests: started on a free
// loopback port (--port 0), its printed URL read from stdout; plus running
// other cadseg verbs and raw HTTP requests with a chosen Host header.
"use strict";
const http = require("http");
const { spawn, spawnSync } = require("child_process");

// Runs cadseg; throws with its stderr unless opts.allowFail.
function run(bin, args, opts = {}) {
  const r = spawnSync(bin, args, { encoding: "utf8", timeout: 300000 });
  if (r.error) throw r.error;
  if (r.status !== 0 && !opts.allowFail) throw new Error(`cadseg ${args.join(" ")} exited ${r.status}: ${r.stderr}`);
  return r;
}

// Resolves to { url, port, stop() } once the server has printed its URL.
function startViewer(bin, mesh, extra = []) {
  const child = spawn(bin, ["view", mesh, "--port", "0", "--serve-seconds", "600", ...extra],
                      { stdio: ["ignore", "pipe", "pipe"] });
  let out = "", err = "";
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => { child.kill(); reject(new Error(`cadseg view printed no URL in 60 s: ${err}`)); }, 60000);
    child.stderr.on("data", d => { err += d; });
    child.stdout.on("data", d => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\/\?token=[0-9a-f]+/);
      if (!m) return;
      clearTimeout(timer);
      resolve({ url: m[0], port: Number(m[1]), stop: () => child.kill("SIGTERM") });
    });
    child.on("exit", code => { clearTimeout(timer); reject(new Error(`cadseg view exited ${code}: ${err}`)); });
  });
}

// GET on 127.0.0.1:port with the given Host header: { status, body }.
function rawGet(port, path, host) {
  return new Promise((resolve, reject) => {
    const req = http.get({ host: "127.0.0.1", port, path, headers: { Host: host } }, res => {
      let body = "";
      res.on("data", d => { body += d; });
      res.on("end", () => resolve({ status: res.statusCode, body }));
    });
    req.on("error", reject);
  });
}

module.exports = { run, startViewer, rawGet };
