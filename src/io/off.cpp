// Beyond the paper: OFF reader (OFF, COFF, NOFF headers; colours and extra fields ignored).
#include "readers.h"

namespace cadseg::io {

ReadResult readOff(std::string_view d, const std::string& name, const ReadOptions& opt) {
  if (d.empty()) throw Error(name + ": empty file; expected an OFF mesh");
  TextCursor cur(d);
  auto fail = [&](const std::string& what) {
    throw Error(name + ":" + std::to_string(cur.line()) + ": " + what + "; repair or re-export the OFF file");
  };
  // Lines may carry '#' comments: read line by line.
  auto nextLine = [&]() -> std::string_view {
    while (!cur.atEnd()) {
      std::string_view l = cur.restOfLine();
      const size_t h = l.find('#');
      if (h != std::string_view::npos) l = l.substr(0, h);
      if (l.find_first_not_of(" \t\r") != std::string_view::npos) return l;
    }
    return {};
  };
  auto tokens = [](std::string_view l, std::vector<std::string_view>& out) {
    out.clear();
    TextCursor c(l);
    for (std::string_view t = c.next(); !t.empty(); t = c.next()) out.push_back(t);
  };
  std::vector<std::string_view> tk;
  std::string_view l = nextLine();
  tokens(l, tk);
  if (tk.empty() || tk[0].size() < 3 || tk[0].substr(tk[0].size() - 3) != "OFF") fail("missing 'OFF' header");
  tk.erase(tk.begin());
  if (tk.empty()) {
    tokens(nextLine(), tk);
  }
  uint64_t nv = 0, nf = 0;
  if (tk.size() < 2 || !parseInt(tk[0], nv) || !parseInt(tk[1], nf)) fail("expected 'vertices faces edges' counts");
  // Each vertex needs at least 6 bytes of text, each face 8: refuse lying
  // counts before allocating anything sized from them.
  if (nv > d.size() / 6 + 1 || nf > d.size() / 8 + 1)
    fail("counts (" + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces) exceed what the file can hold");
  checkTriangleLimit(nf, name, opt);
  ReadResult r;
  r.format = MeshFormat::Off;
  r.mesh.positions.resize(nv);
  for (uint64_t i = 0; i < nv; ++i) {
    l = nextLine();
    tokens(l, tk);
    Vec3 p;
    if (tk.size() < 3 || !parseDouble(tk[0], p.x) || !parseDouble(tk[1], p.y) || !parseDouble(tk[2], p.z))
      fail("vertex " + std::to_string(i) + ": expected three coordinates");
    checkFinite(p, name + ":" + std::to_string(cur.line()));
    r.mesh.positions[i] = p;
  }
  std::vector<uint32_t> ids;
  for (uint64_t f = 0; f < nf; ++f) {
    l = nextLine();
    tokens(l, tk);
    uint32_t n = 0;
    if (tk.empty() || !parseInt(tk[0], n) || tk.size() < size_t(n) + 1) fail("face " + std::to_string(f) + ": bad vertex list");
    ids.clear();
    for (uint32_t j = 0; j < n; ++j) {
      uint64_t v = 0;
      if (!parseInt(tk[1 + j], v) || v >= nv)
        fail("face " + std::to_string(f) + ": vertex index '" + std::string(tk[1 + j]) + "' out of range (0.." +
             std::to_string(nv ? nv - 1 : 0) + ")");
      ids.push_back(static_cast<uint32_t>(v));
    }
    if (n >= 3) appendFan(ids.data(), n, static_cast<uint32_t>(f), r);
    else r.warnings.push_back(name + ": face " + std::to_string(f) + " has fewer than 3 vertices; skipped");
    checkTriangleLimit(r.mesh.triangles.size(), name, opt);
  }
  return r;
}

}  // namespace cadseg::io
