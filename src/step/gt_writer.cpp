// Writers for `cadseg tessellate`: PREFIX.stl, PREFIX.gt.txt, PREFIX.gt.json
// in the layout of data/README.md ("Formats").
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cadseg/segmentation.h"
#include "cadseg/error.h"
#include "cadseg/io.h"
#include "cadseg/step.h"

namespace cadseg {
namespace {


// 12 significant digits, integers without a fraction, no negative zero.
std::string num(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", x + 0.0);
  std::string s(buf);
  if (s == "-0") s = "0";
  return s;
}
std::string vec(const Vec3& v) {
  std::string o = "[";
  o += num(v.x);
  o += ", ";
  o += num(v.y);
  o += ", ";
  o += num(v.z);
  o += "]";
  return o;
}
std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else {
      o += c;
    }
  }
  return o + "\"";
}

std::string paramsJson(const StepSegment& s) {
  const Primitive& p = s.params;
  switch (s.type) {
    case SurfaceType::Plane: return "{\"normal\": " + vec(p.axis) + ", \"d\": " + num(p.offset) + "}";
    case SurfaceType::Cylinder:
      return "{\"axis_point\": " + vec(p.point) + ", \"axis_dir\": " + vec(p.axis) + ", \"radius\": " + num(p.radius) +
             "}";
    case SurfaceType::Cone:
      return "{\"apex\": " + vec(p.point) + ", \"axis_dir\": " + vec(p.axis) + ", \"half_angle\": " + num(p.angle) +
             "}";
    case SurfaceType::Sphere: return "{\"center\": " + vec(p.point) + ", \"radius\": " + num(p.radius) + "}";
    case SurfaceType::Torus:
      return "{\"center\": " + vec(p.point) + ", \"axis_dir\": " + vec(p.axis) + ", \"major\": " + num(p.radius) +
             ", \"minor\": " + num(p.radius2) + "}";
    case SurfaceType::Freeform: return "{}";
  }
  return "{}";
}


template <class T>
std::string intList(const std::vector<T>& v) {
  std::string o = "[";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) o += ", ";
    o += std::to_string(v[i]);
  }
  return o + "]";
}

std::string bboxJson(const Vec3& lo, const Vec3& hi) { return "{\"min\": " + vec(lo) + ", \"max\": " + vec(hi) + "}"; }

// The genuine/ ground truth's transfer facts (transferStep).
std::string transferJson(const TransferInfo& t) {
  std::string o;
  o += "  \"centroid_dist_max\": " + num(t.centroid_dist_max) + ",\n";
  o += "  \"centroid_dist_mean\": " + num(t.centroid_dist_mean) + ",\n";
  o += "  \"far_triangles\": " + std::to_string(t.far_triangles) + ",\n";
  o += "  \"straddling_triangles\": " + std::to_string(t.straddling_triangles) + ",\n";
  o += "  \"transfer\": {\"scale\": " + num(t.scale) + ", \"rotation\": " + intList(std::vector<int>(t.rotation.begin(), t.rotation.end())) +
       ", \"translate\": " + vec(t.translate) +
       ", \"units\": " + quoted(t.units) + ", \"bbox_mismatch\": " + num(t.bbox_mismatch) + ",\n";
  o += "    \"stl_bbox\": " + bboxJson(t.mesh_bbox_min, t.mesh_bbox_max) +
       ", \"step_bbox\": " + bboxJson(t.step_bbox_min, t.step_bbox_max) + ",\n";
  o += "    \"centroid_dist_p99\": " + num(t.centroid_dist_p99) +
       ", \"ambiguous_triangles\": " + std::to_string(t.ambiguous_triangles) +
       ", \"degenerate_triangles\": " + std::to_string(t.degenerate_triangles) +
       ", \"exact_centroid_projections\": " + std::to_string(t.exact_projections) + ",\n";
  o += "    \"ref_mesh\": {\"linear_deflection\": " + num(t.ref_linear_deflection) +
       ", \"angular_deflection\": " + num(t.ref_angular_deflection) +
       ", \"triangles\": " + std::to_string(t.ref_triangles) + ", \"status_flags\": " +
       std::to_string(t.ref_status_flags) + ", \"faces_without_triangles\": " + intList(t.ref_faces_without_triangles) +
       "}},\n";
  return o;
}

}  // namespace

std::string encodeGtText(const TessellateResult& r) {
  std::string o;
  o.reserve(r.segment.size() * 16);
  for (size_t t = 0; t < r.segment.size(); ++t) {
    o += std::to_string(r.segment[t]);
    o += ' ';
    o += toString(r.type[t]);
    o += ' ';
    o += std::to_string(r.brep_face[t]);
    o += '\n';
  }
  return o;
}

std::string encodeGtJson(const TessellateResult& r) {
  std::string o = "{\n";
  o += "  \"source\": " + quoted(r.source) + ",\n";
  if (r.transfer) o += "  \"mesh_source\": " + quoted(r.transfer->mesh_source) + ",\n";
  o += "  \"triangles\": " + std::to_string(r.mesh.numFaces()) + ",\n";
  o += "  \"brep_faces\": " + std::to_string(r.brep_faces) + ",\n";
  o += "  \"solids\": " + std::to_string(r.solids) + ",\n";
  o += "  \"bbox\": {\"min\": " + vec(r.bbox_min) + ", \"max\": " + vec(r.bbox_max) + ", \"diag\": " + num(r.diagonal) +
       "},\n";
  if (r.transfer) o += transferJson(*r.transfer);
  if (!r.transfer)
    o += "  \"mesh\": {\"linear_deflection\": " + num(r.linear_deflection) +
       ", \"angular_deflection\": " + num(r.angular_deflection) +
       ", \"occt_relative\": " + (r.occt_relative ? "true" : "false") +
       ", \"status_flags\": " + std::to_string(r.status_flags) +
       ", \"degenerate_skipped\": " + std::to_string(r.degenerate_skipped) + "},\n";
  o += "  \"mesh_area_mismatch\": [";
  for (size_t i = 0; i < r.mesh_area_mismatch.size(); ++i) {
    const auto& m = r.mesh_area_mismatch[i];
    if (i) o += ", ";
    o += "{\"face\": " + std::to_string(m.face) + ", \"mesh_area\": " + num(m.mesh_area) +
         ", \"brep_area\": " + num(m.brep_area) + "}";
  }
  o += "],\n";
  o += "  \"faces_without_triangles\": " + intList(r.faces_without_triangles) + ",\n";
  o += "  \"segments\": [";
  for (size_t i = 0; i < r.segments.size(); ++i) {
    const StepSegment& s = r.segments[i];
    o += i ? ",\n    " : "\n    ";
    o += "{\"id\": " + std::to_string(s.id) + ", \"type\": " + quoted(toString(s.type)) +
         ", \"occt_type\": " + quoted(s.occt_type);
    if (s.recognized) o += ", \"recognized\": true";
    o += ", \"faces\": " + intList(s.faces) + ", \"triangles\": " + std::to_string(s.triangles) +
         ", \"area\": " + num(s.area) + ", \"brep_area\": " + num(s.brep_area) + ", \"params\": " + paramsJson(s) + "}";
  }
  o += r.segments.empty() ? "]\n" : "\n  ]\n";
  o += "}\n";
  return o;
}

void writeGroundTruth(const TessellateResult& r, const std::string& prefix) {
  if (prefix.empty()) throw Error("empty output prefix; give -o PREFIX (files PREFIX.gt.txt, PREFIX.gt.json)");
  const std::string json = encodeGtJson(r);
  writeFileAtomic(prefix + ".gt.txt", encodeGtText(r));
  try {
    writeFileAtomic(prefix + ".gt.json", json);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(prefix + ".gt.txt", ec);
    throw;
  }
}

void writeTessellation(const TessellateResult& r, const std::string& prefix) {
  if (prefix.empty()) throw Error("empty output prefix; give -o PREFIX (files PREFIX.stl, PREFIX.gt.txt, PREFIX.gt.json)");
  const std::string files[3] = {prefix + ".stl", prefix + ".gt.txt", prefix + ".gt.json"};
  int written = 0;
  try {
    writeFileAtomic(files[0], encodeStlBinary(r.mesh, "cadseg tessellate binary STL, faces in B-rep order"));
    ++written;
    writeFileAtomic(files[1], encodeGtText(r));
    ++written;
    writeFileAtomic(files[2], encodeGtJson(r));
    ++written;
  } catch (...) {
    std::error_code ec;
    for (int i = 0; i < written; ++i) std::filesystem::remove(files[i], ec);
    throw;
  }
}

}  // namespace cadseg
