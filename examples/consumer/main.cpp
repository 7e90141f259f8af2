// Uses the installed library: a cube built by hand (core only) and a
// fixture cylinder with exact ground truth (component synth), segmented
// with a parameter set by name and a progress callback. Exit 0 when every
// check holds.
#include <cstdio>
#include <cstring>
#include <string_view>

#include <cadseg/error.h>
#include <cadseg/params.h>
#include <cadseg/pipeline.h>
#include <cadseg/synth.h>
#include <cadseg/version.h>

namespace {

int failures = 0;
void check(bool ok, const char* what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what);
  failures += !ok;
}

cadseg::Mesh cube() {
  cadseg::Mesh m;
  for (int i = 0; i < 8; ++i) m.positions.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

}  // namespace

int main() {
  check(std::strcmp(cadseg::version(), CADSEG_VERSION_STRING) == 0, "library and headers have one version");
  std::printf("cadseg %s\n", cadseg::version());

  cadseg::PipelineParams params;
  cadseg::setParam(params, "sparse.seed", "7");
  check(params.sparse.seed == 7, "a parameter set by name");
  try {
    cadseg::setParam(params, "sparse.seed", "7x");
    check(false, "a malformed value is refused");
  } catch (const cadseg::Error&) {
    check(true, "a malformed value is refused");
  }

  const cadseg::Segmentation box = cadseg::segment(cube(), params);
  bool planes = box.regions.size() == 6;
  for (const auto& r : box.regions) planes = planes && r.type == cadseg::SurfaceType::Plane && r.faces.size() == 2;
  check(planes, "a hand-made cube is six planes of two triangles");

  const cadseg::Fixture fx = cadseg::cylinder();
  double last = -1;
  bool ordered = true;
  const cadseg::Segmentation seg = cadseg::segment(fx.mesh, params, [&](std::string_view, double share) {
    ordered = ordered && share >= last;
    last = share;
    return true;
  });
  check(ordered && last == 1.0, "progress shares rise to 1");
  check(seg.regions.size() == fx.numSegments(), "the fixture cylinder has as many regions as ground-truth segments");
  bool typed = true;
  for (size_t f = 0; f < fx.mesh.numFaces(); ++f)
    typed = typed && seg.region_of_face[f] >= 0 && seg.regions[seg.region_of_face[f]].type == fx.type[f];
  check(typed, "every triangle has its ground-truth type");
  return failures == 0 ? 0 : 1;
}
