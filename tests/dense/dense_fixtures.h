// Analytic test meshes for the §5 tests (built here, in the test).
#pragma once
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>
#include <algorithm>

#include "cadseg/mesh.h"
#include "mesh_builder.h"

namespace cadseg::testing_dense {

using test::MeshBuilder;

// Icosahedron with every face split n × n, projected on the sphere: edge ≈ 1.1 R / n.
inline Mesh icosphere(double R, int n, Vec3 centre = {}) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  const Vec3 v[12] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                      {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                        {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                        {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  MeshBuilder b;
  auto P = [&](const Vec3& a, const Vec3& bb, const Vec3& c, int i, int j) {
    const Vec3 q = a + (bb - a) * (double(i) / n) + (c - a) * (double(j) / n);
    return centre + normalized(q) * R;
  };
  for (const auto& fc : f) {
    const Vec3 &a = v[fc[0]], &bb = v[fc[1]], &c = v[fc[2]];
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        b.tri(P(a, bb, c, i, j), P(a, bb, c, i + 1, j), P(a, bb, c, i, j + 1));
        if (i + j + 2 <= n) b.tri(P(a, bb, c, i + 1, j), P(a, bb, c, i + 1, j + 1), P(a, bb, c, i, j + 1));
      }
  }
  return b.mesh;
}

// Cylinder of radius R along z from 0 to h, closed by fan caps; nu around, nz along.
inline Mesh closedCylinder(double R, double h, int nu, int nz) {
  MeshBuilder b;
  auto P = [&](int i, double z) {
    const double a = 2 * std::numbers::pi * (i % nu) / nu;
    return Vec3{R * std::cos(a), R * std::sin(a), z};
  };
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nu; ++i) {
      const double z0 = h * k / nz, z1 = h * (k + 1) / nz;
      b.quad(P(i, z0), P(i + 1, z0), P(i + 1, z1), P(i, z1));
    }
  for (int i = 0; i < nu; ++i) {
    b.tri({0, 0, h}, P(i, h), P(i + 1, h));
    b.tri({0, 0, 0}, P(i + 1, 0), P(i, 0));
  }
  return b.mesh;
}

// Torus around z: major R, minor a; nu around the axis, nv around the tube.
inline Mesh torus(double R, double a, int nu, int nv, Vec3 centre = {}) {
  MeshBuilder b;
  auto P = [&](int i, int j) {
    const double u = 2 * std::numbers::pi * (i % nu) / nu, v = 2 * std::numbers::pi * (j % nv) / nv;
    return centre + Vec3{(R + a * std::cos(v)) * std::cos(u), (R + a * std::cos(v)) * std::sin(u), a * std::sin(v)};
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) b.quad(P(i, j), P(i + 1, j), P(i + 1, j + 1), P(i, j + 1));
  return b.mesh;
}

// Axis-aligned box [0,s]^3, each face an n × n grid.
inline Mesh gridBox(double s, int n) {
  MeshBuilder b;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto P = [&](int u, int v) {
            Vec3 p;
            p[axis] = side * s;
            p[(axis + 1) % 3] = s * u / n;
            p[(axis + 2) % 3] = s * v / n;
            return p;
          };
          if (side == 1) b.quad(P(i, j), P(i + 1, j), P(i + 1, j + 1), P(i, j + 1));
          else b.quad(P(i, j), P(i, j + 1), P(i + 1, j + 1), P(i + 1, j));
        }
  return b.mesh;
}

// Surface of revolution about z of the profile (rho, z) (rho = 0 at the ends
// closes the surface with a fan); nu segments around. Outward when the
// profile runs from the bottom pole up with rho >= 0.
inline Mesh revolve(const std::vector<std::pair<double, double>>& prof, int nu) {
  MeshBuilder b;
  auto P = [&](size_t k, int i) {
    const double a = 2 * std::numbers::pi * (i % nu) / nu;
    return Vec3{prof[k].first * std::cos(a), prof[k].first * std::sin(a), prof[k].second};
  };
  for (size_t k = 0; k + 1 < prof.size(); ++k)
    for (int i = 0; i < nu; ++i) {
      if (prof[k].first == 0) b.tri(P(k, i), P(k + 1, i + 1), P(k + 1, i));
      else if (prof[k + 1].first == 0) b.tri(P(k, i), P(k, i + 1), P(k + 1, i));
      else b.quad(P(k, i), P(k, i + 1), P(k + 1, i + 1), P(k + 1, i));
    }
  return b.mesh;
}

// Capsule: cylinder of radius R, length L (z in [0, L]) with hemispherical
// ends; edge about step.
inline Mesh capsule(double R, double L, double step) {
  std::vector<std::pair<double, double>> prof;
  const int na = std::max(2, static_cast<int>(std::ceil(0.5 * std::numbers::pi * R / step)));
  for (int k = 0; k <= na; ++k) {
    const double t = -0.5 * std::numbers::pi + 0.5 * std::numbers::pi * k / na;
    prof.push_back({k == 0 ? 0.0 : R * std::cos(t), R * std::sin(t)});
  }
  const int nl = std::max(1, static_cast<int>(std::ceil(L / step)));
  for (int k = 1; k <= nl; ++k) prof.push_back({R, L * k / nl});
  for (int k = 1; k <= na; ++k) {
    const double t = 0.5 * std::numbers::pi * k / na;
    prof.push_back({k == na ? 0.0 : R * std::cos(t), L + R * std::sin(t)});
  }
  return revolve(prof, std::max(8, static_cast<int>(std::ceil(2 * std::numbers::pi * R / step))));
}

inline Mesh flipped(Mesh m) {
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

}  // namespace cadseg::testing_dense
