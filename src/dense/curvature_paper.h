// Paper §5.1's own A_in computation (sphere subdivision); see curvature_paper.cpp.
#pragma once
#include <cstdint>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/mesh.h"

namespace cadseg::dense {

struct PseudoNormals {
  std::vector<Vec3> vertex;  // angle-weighted, per vertex (not normalised; only signs are used)
  std::vector<Vec3> edge;    // per halfedge: sum of the two faces' normals (one face on a boundary)
};
PseudoNormals pseudoNormals(const Mesh& mesh, const Adjacency& adj, const std::vector<Vec3>& face_normal);

// Ω = 2π − A_in / r² for the sphere (P, r), local: triangles within reach.
double paperSphereOmega(const Mesh& mesh, const std::vector<Vec3>& face_normal, const PseudoNormals& pn,
                        const std::vector<uint32_t>& local, const Vec3& P, double r, int refine_depth);

}  // namespace cadseg::dense
