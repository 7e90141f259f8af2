// The per-face metrics table (include/cadseg/face_metrics.h): built once by
// the pipeline and shared by §3, §4, §5 and typing.
#include "cadseg/face_metrics.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace cadseg {

FaceMetrics faceMetrics(const Mesh& mesh) {
  const size_t nf = mesh.numFaces();
  FaceMetrics fm;
  fm.normal.resize(nf);
  fm.area.resize(nf);
  fm.positions = mesh.positions.data();
  fm.triangles = mesh.triangles.data();
  // Each face writes only its own entries: any thread count gives the same table.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nf, 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t f = r.begin(); f < r.end(); ++f) {
      fm.normal[f] = faceNormal(mesh, f);
      fm.area[f] = faceArea(mesh, f);
    }
  });
  return fm;
}

}  // namespace cadseg
