// The outputs of `cadseg segment` (beyond the paper: the paper's Tables 1-2
// figures are reported per run in the JSON's "stats" and "timings").
#include "cadseg/report.h"

#include <map>
#include <nlohmann/json.hpp>

#include "cadseg/io.h"
#include "cadseg/params.h"
#include "cadseg/version.h"
#include "io/primitive_json.h"

namespace cadseg {
namespace {

using Json = nlohmann::ordered_json;

Json vec(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }

}  // namespace

Json primitiveJson(SurfaceType type, const Primitive& p) {
  switch (type) {
    case SurfaceType::Plane: return {{"normal", vec(p.axis)}, {"d", p.offset}};
    case SurfaceType::Cylinder: return {{"axis_point", vec(p.point)}, {"axis_dir", vec(p.axis)}, {"radius", p.radius}};
    case SurfaceType::Cone: return {{"apex", vec(p.point)}, {"axis_dir", vec(p.axis)}, {"half_angle", p.angle}};
    case SurfaceType::Sphere: return {{"center", vec(p.point)}, {"radius", p.radius}};
    case SurfaceType::Torus:
      return {{"center", vec(p.point)}, {"axis_dir", vec(p.axis)}, {"major", p.radius}, {"minor", p.radius2}};
    case SurfaceType::Freeform: break;
  }
  return Json::object();
}

std::string encodePredictions(const Segmentation& seg) {
  // Sized exactly first (a growth step held two copies: 13 MB each at 1M).
  std::vector<size_t> line_of_region(seg.regions.size());
  for (size_t r = 0; r < seg.regions.size(); ++r)
    line_of_region[r] = std::to_string(r).size() + 2 + std::string_view(toString(seg.regions[r].type)).size();
  size_t size = 0;
  for (const int32_t r : seg.region_of_face) size += r >= 0 ? line_of_region[size_t(r)] : 12;  // "-1 freeform\n"
  std::string pred;
  pred.reserve(size);
  for (const int32_t r : seg.region_of_face) {
    pred += std::to_string(r);
    pred += ' ';
    pred += r >= 0 ? toString(seg.regions[r].type) : "freeform";
    pred += '\n';
  }
  return pred;
}

std::vector<uint8_t> regionFaceColors(const Segmentation& seg) {
  std::vector<uint8_t> rgb(3 * seg.region_of_face.size());
  for (size_t f = 0; f < seg.region_of_face.size(); ++f) {
    const auto c = regionColor(seg.region_of_face[f]);
    std::copy(c.begin(), c.end(), rgb.begin() + 3 * f);
  }
  return rgb;
}

std::string encodeReport(const Segmentation& seg, const PipelineParams& params, const ReportInput& in) {
  const MeshInfo& info = in.info;
  Json j;
  j["cadseg_version"] = version();
  j["input"] = {{"file", in.file},
                {"format", in.format},
                {"triangles", info.triangles},
                {"vertices", info.vertices},
                {"boundary_edges", info.boundary_edges},
                {"non_manifold_edges", info.non_manifold_edges},
                {"degenerate_triangles", info.degenerate_triangles},
                {"components", info.components},
                {"total_area", info.total_area},
                {"bbox", {{"min", vec(info.box.min)}, {"max", vec(info.box.max)}}}};
  j["parameters"] = Json::parse(paramsToJson(params));
  const PipelineStats& st = seg.stats;
  std::map<std::string, size_t> per_type;
  for (const Region& r : seg.regions) per_type[toString(r.type)]++;
  j["stats"] = {{"f", st.f},
                {"f_d", st.f_d},
                {"r_s", st.r_s},
                {"r_d", st.r_d},
                {"n_f", st.n_f},
                {"facet_step_deg", st.facet_step_deg},
                {"alpha_angle_deg", st.alpha_angle_deg},
                {"regions", seg.regions.size()}, {"regions_by_type", per_type}};
  Json regions = Json::array();
  for (size_t i = 0; i < seg.regions.size(); ++i) {
    const Region& r = seg.regions[i];
    regions.push_back({{"id", i},
                       {"type", toString(r.type)},
                       {"faces", r.faces.size()},
                       {"area", r.area},
                       {"params", primitiveJson(r.type, r.fit)},
                       {"rms", r.rms},
                       {"neighbours", seg.neighbours[i]}});
  }
  j["regions"] = std::move(regions);
  j["timings"] = {{"read", in.read_seconds}, {"T_c", st.T_c}, {"T_s", st.T_s}, {"T_u", st.T_u},
                  {"T_m", st.T_m}, {"typing", st.T_typing}, {"total", in.total_seconds}, {"threads", in.threads}};
  for (const TypingPassTime& t : st.typing_passes) j["timings"]["typing_passes"][t.name] = t.seconds;
  return j.dump(2) + "\n";
}

}  // namespace cadseg
