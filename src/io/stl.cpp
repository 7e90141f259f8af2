// Beyond the paper: STL reader (binary and ASCII). The hot path: a 1M-triangle binary STL
// is decoded straight from the file image.
#include <cstring>

#include "readers.h"

namespace cadseg::io {

namespace {

constexpr size_t kHeader = 84, kFacet = 50;

bool looksAscii(std::string_view d) {
  size_t i = 0;
  while (i < d.size() && std::isspace(static_cast<unsigned char>(d[i]))) ++i;
  if (d.size() - i < 5) return false;
  std::string w(d.substr(i, 5));
  for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (w != "solid") return false;
  // Binary files often start with "solid" too: real ASCII is all text.
  const size_t n = std::min<size_t>(d.size(), 4096);
  for (size_t k = 0; k < n; ++k) {
    const unsigned char c = static_cast<unsigned char>(d[k]);
    if (c < 0x09 || (c > 0x0d && c < 0x20) || c == 0x7f) return false;
  }
  return true;
}

float readFloat(const char* p) {
  float f;
  std::memcpy(&f, p, 4);  // STL is little endian, as is every host we build for
  return f;
}

ReadResult readBinary(std::string_view d, const std::string& name, const ReadOptions& opt, uint64_t n) {
  ReadResult r;
  r.format = MeshFormat::StlBinary;
  const uint64_t need = kHeader + kFacet * n;
  if (d.size() > need)
    r.warnings.push_back(name + ": " + std::to_string(d.size() - need) +
                         " bytes after the last facet ignored");
  checkTriangleLimit(n, name, opt);
  r.mesh.positions.resize(3 * n);
  r.mesh.triangles.resize(n);
  r.source_face.resize(n);
  const char* p = d.data() + kHeader;
  for (uint64_t f = 0; f < n; ++f, p += kFacet) {
    for (int c = 0; c < 3; ++c) {
      const char* q = p + 12 + 12 * c;
      const Vec3 v{readFloat(q), readFloat(q + 4), readFloat(q + 8)};
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        checkFinite(v, name + ": facet " + std::to_string(f));
      r.mesh.positions[3 * f + c] = v;
    }
    const uint32_t b = static_cast<uint32_t>(3 * f);
    r.mesh.triangles[f] = {b, b + 1, b + 2};
    r.source_face[f] = static_cast<uint32_t>(f);
  }
  return r;
}

ReadResult readAscii(std::string_view d, const std::string& name, const ReadOptions& opt) {
  ReadResult r;
  r.format = MeshFormat::StlAscii;
  TextCursor cur(d);
  auto fail = [&](const std::string& what) {
    throw Error(name + ":" + std::to_string(cur.line()) + ": " + what +
                " (ASCII STL: facet normal / outer loop / 3 x vertex / endloop / endfacet); re-export the file");
  };
  auto expect = [&](std::string_view word) {
    std::string_view t = cur.next();
    if (t != word) fail("expected '" + std::string(word) + "', found '" + std::string(t.substr(0, 40)) + "'");
  };
  bool any_solid = false;
  while (!cur.atEnd()) {
    std::string_view t = cur.next();
    if (t == "solid") {
      cur.restOfLine();  // solid name
      any_solid = true;
      continue;
    }
    if (t == "endsolid") {
      cur.restOfLine();
      continue;
    }
    if (t != "facet") fail("expected 'facet' or 'endsolid', found '" + std::string(t.substr(0, 40)) + "'");
    if (!any_solid) fail("facet before 'solid'");
    // "facet normal nx ny nz": the normal is recomputed from the vertices.
    expect("normal");
    for (int i = 0; i < 3; ++i) cur.next();
    expect("outer");
    expect("loop");
    const uint32_t b = static_cast<uint32_t>(r.mesh.positions.size());
    for (int c = 0; c < 3; ++c) {
      expect("vertex");
      Vec3 v;
      for (int i = 0; i < 3; ++i) {
        std::string_view num = cur.next();
        if (!parseDouble(num, v[i])) fail("bad coordinate '" + std::string(num.substr(0, 40)) + "'");
        v[i] = static_cast<float>(v[i]);  // STL stores float32; keep what a binary export would
      }
      checkFinite(v, name + ":" + std::to_string(cur.line()));
      r.mesh.positions.push_back(v);
    }
    expect("endloop");
    expect("endfacet");
    r.source_face.push_back(static_cast<uint32_t>(r.mesh.triangles.size()));
    r.mesh.triangles.push_back({b, b + 1, b + 2});
    checkTriangleLimit(r.mesh.triangles.size(), name, opt);
  }
  if (!any_solid) fail("no 'solid'");
  return r;
}

}  // namespace

ReadResult readStl(std::string_view d, const std::string& name, const ReadOptions& opt) {
  if (d.empty()) throw Error(name + ": empty file; expected an STL mesh");
  if (looksAscii(d)) return readAscii(d, name, opt);
  if (d.size() < kHeader)
    throw Error(name + ": " + std::to_string(d.size()) +
                " bytes is too short for a binary STL (84-byte header) and it is not ASCII STL");
  uint32_t n;
  std::memcpy(&n, d.data() + 80, 4);
  const uint64_t need = kHeader + kFacet * uint64_t(n);
  if (need > d.size())
    throw Error(name + ": binary STL header claims " + std::to_string(n) + " facets (" + std::to_string(need) +
                " bytes) but the file has " + std::to_string(d.size()) + " bytes: truncated or corrupt; re-export it");
  return readBinary(d, name, opt, n);
}

}  // namespace cadseg::io
