// Beyond the paper: PLY reader: ASCII, binary little and big endian; vertex x/y/z and the face
// index list; other elements and properties are skipped.
#include <algorithm>
#include <bit>
#include <cstring>

#include "readers.h"

namespace cadseg::io {

namespace {

enum class PType { I8, U8, I16, U16, I32, U32, F32, F64, Bad };

PType parseType(std::string_view t) {
  if (t == "char" || t == "int8") return PType::I8;
  if (t == "uchar" || t == "uint8") return PType::U8;
  if (t == "short" || t == "int16") return PType::I16;
  if (t == "ushort" || t == "uint16") return PType::U16;
  if (t == "int" || t == "int32") return PType::I32;
  if (t == "uint" || t == "uint32") return PType::U32;
  if (t == "float" || t == "float32") return PType::F32;
  if (t == "double" || t == "float64") return PType::F64;
  return PType::Bad;
}

size_t typeSize(PType t) {
  switch (t) {
    case PType::I8: case PType::U8: return 1;
    case PType::I16: case PType::U16: return 2;
    case PType::I32: case PType::U32: case PType::F32: return 4;
    case PType::F64: return 8;
    default: return 0;
  }
}

struct Property {
  std::string name;
  bool is_list = false;
  PType count_type = PType::Bad, type = PType::Bad;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> props;
};

enum class Format { Ascii, LE, BE };

class Source {
 public:
  Source(std::string_view d, size_t pos, Format f, const std::string& name)
      : d_(d), pos_(pos), fmt_(f), name_(name), text_(d.substr(pos)) {}

  double read(PType t) {
    if (fmt_ == Format::Ascii) {
      std::string_view tok = text_.next();
      double v;
      if (tok.empty()) fail("unexpected end of data (element counts larger than the data?)");
      if (!parseDouble(tok, v)) fail("bad number '" + std::string(tok.substr(0, 40)) + "'");
      return v;
    }
    const size_t n = typeSize(t);
    if (pos_ + n > d_.size()) fail("unexpected end of data (element counts larger than the data?)");
    unsigned char b[8];
    std::memcpy(b, d_.data() + pos_, n);
    pos_ += n;
    if ((fmt_ == Format::BE) == (std::endian::native == std::endian::little)) std::reverse(b, b + n);
    switch (t) {
      case PType::I8: { int8_t v; std::memcpy(&v, b, 1); return v; }
      case PType::U8: return b[0];
      case PType::I16: { int16_t v; std::memcpy(&v, b, 2); return v; }
      case PType::U16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
      case PType::I32: { int32_t v; std::memcpy(&v, b, 4); return v; }
      case PType::U32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
      case PType::F32: { float v; std::memcpy(&v, b, 4); return v; }
      case PType::F64: { double v; std::memcpy(&v, b, 8); return v; }
      default: fail("bad property type"); return 0;
    }
  }
  size_t remaining() const { return fmt_ == Format::Ascii ? d_.size() - pos_ - text_.offset() : d_.size() - pos_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(name_ + ": PLY " + what + "; repair or re-export the file");
  }

 private:
  std::string_view d_;
  size_t pos_;
  Format fmt_;
  const std::string& name_;
  TextCursor text_;
};

struct Header {
  Format fmt = Format::Ascii;
  std::vector<Element> elems;
  size_t data_pos = 0;  // first byte after the 'end_header' line
};

// The header's format, elements and properties; throws on anything else.
Header parseHeader(std::string_view d, const std::string& name) {
  if (d.empty()) throw Error(name + ": empty file; expected a PLY mesh");
  auto fail = [&](const std::string& what) { throw Error(name + ": PLY header: " + what + "; repair or re-export the file"); };
  const size_t he = d.find("end_header");
  if (d.substr(0, 3) != "ply" || he == std::string_view::npos) fail("missing 'ply' magic or 'end_header'");
  Header h;
  h.data_pos = d.find('\n', he);
  if (h.data_pos == std::string_view::npos) fail("no data after 'end_header'");
  ++h.data_pos;
  TextCursor hc(d.substr(0, he));
  hc.restOfLine();  // "ply"
  bool have_format = false;
  while (!hc.atEnd()) {
    std::string_view line = hc.restOfLine();
    TextCursor lc(line);
    std::string_view kw = lc.next();
    if (kw.empty() || kw == "comment" || kw == "obj_info") continue;
    if (kw == "format") {
      std::string_view f = lc.next();
      if (f == "ascii") h.fmt = Format::Ascii;
      else if (f == "binary_little_endian") h.fmt = Format::LE;
      else if (f == "binary_big_endian") h.fmt = Format::BE;
      else fail("unknown format '" + std::string(f) + "'");
      have_format = true;
    } else if (kw == "element") {
      Element e;
      e.name = std::string(lc.next());
      if (!parseInt(lc.next(), e.count)) fail("bad element count for '" + e.name + "'");
      h.elems.push_back(std::move(e));
    } else if (kw == "property") {
      if (h.elems.empty()) fail("property before any element");
      Property p;
      std::string_view t = lc.next();
      if (t == "list") {
        p.is_list = true;
        p.count_type = parseType(lc.next());
        p.type = parseType(lc.next());
        if (p.count_type == PType::Bad || p.count_type == PType::F32 || p.count_type == PType::F64 ||
            p.type == PType::Bad)
          fail("bad list property types");
      } else {
        p.type = parseType(t);
        if (p.type == PType::Bad) fail("unknown property type '" + std::string(t) + "'");
      }
      p.name = std::string(lc.next());
      h.elems.back().props.push_back(std::move(p));
    } else {
      fail("unknown keyword '" + std::string(kw.substr(0, 40)) + "'");
    }
  }
  if (!have_format) fail("missing 'format' line");
  return h;
}

}  // namespace

ReadResult readPly(std::string_view d, const std::string& name, const ReadOptions& opt) {
  const Header h = parseHeader(d, name);
  const Format fmt = h.fmt;
  const std::vector<Element>& elems = h.elems;
  Source src(d, h.data_pos, fmt, name);
  ReadResult r;
  r.format = MeshFormat::Ply;
  bool have_vertices = false;
  std::vector<uint32_t> ids;
  for (const Element& e : elems) {
    // Lower bound on the bytes an element needs: refuse lying counts before
    // allocating anything sized from them.
    size_t min_bytes = 0;
    for (const Property& p : e.props)
      min_bytes += fmt == Format::Ascii ? 2 : typeSize(p.is_list ? p.count_type : p.type);
    // An element without properties holds no data: nothing to read however
    // large its count (iterating a lying count would hang).
    if (e.props.empty()) continue;
    if (e.count > src.remaining() / min_bytes + 1)
      src.fail("element '" + e.name + "' claims " + std::to_string(e.count) + " entries but the file is too short");
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, ilist = -1;
    for (size_t k = 0; k < e.props.size(); ++k) {
      const Property& p = e.props[k];
      if (p.name == "x") ix = int(k);
      if (p.name == "y") iy = int(k);
      if (p.name == "z") iz = int(k);
      if (p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index" || ilist < 0)) ilist = int(k);
    }
    if (is_vertex) {
      if (ix < 0 || iy < 0 || iz < 0) src.fail("vertex element lacks x, y or z");
      if (e.props[ix].is_list || e.props[iy].is_list || e.props[iz].is_list) src.fail("vertex x/y/z must not be lists");
      r.mesh.positions.resize(e.count);
      have_vertices = true;
    }
    if (is_face) {
      if (ilist < 0) src.fail("face element has no index list");
      checkTriangleLimit(e.count, name, opt);
    }
    for (uint64_t i = 0; i < e.count; ++i) {
      for (size_t k = 0; k < e.props.size(); ++k) {
        const Property& p = e.props[k];
        if (p.is_list) {
          const double cnt = src.read(p.count_type);
          if (cnt < 0 || cnt > 1e6) src.fail("bad list length " + std::to_string(cnt));
          const size_t n = static_cast<size_t>(cnt);
          const bool keep = is_face && int(k) == ilist;
          if (keep) ids.clear();
          for (size_t j = 0; j < n; ++j) {
            const double v = src.read(p.type);
            if (keep) {
              if (!have_vertices || v < 0 || v >= double(r.mesh.positions.size()) || v != std::floor(v))
                src.fail("face " + std::to_string(i) + " uses vertex index " + std::to_string(v) + " out of range");
              ids.push_back(static_cast<uint32_t>(v));
            }
          }
          if (keep) {
            if (n >= 3) appendFan(ids.data(), n, static_cast<uint32_t>(i), r);
            else r.warnings.push_back(name + ": face " + std::to_string(i) + " has fewer than 3 vertices; skipped");
          }
        } else {
          const double v = src.read(p.type);
          if (is_vertex) {
            if (int(k) == ix) r.mesh.positions[i].x = v;
            if (int(k) == iy) r.mesh.positions[i].y = v;
            if (int(k) == iz) r.mesh.positions[i].z = v;
          }
        }
      }
      if (is_vertex) checkFinite(r.mesh.positions[i], name + ": vertex " + std::to_string(i));
    }
    if (is_face) checkTriangleLimit(r.mesh.triangles.size(), name, opt);
  }
  return r;
}

}  // namespace cadseg::io
