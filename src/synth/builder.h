// Internal helpers of the fixture generator: a mesh builder that welds by
// exact position, orients every triangle by its surface's outward normal and
// records B-rep face / surface per triangle; an ear-clipping triangulator
// for planar faces with holes (boundary vertices only, as CAD exporters).
#pragma once
#include <string>
#include <unordered_map>
#include <vector>

#include "cadseg/synth.h"

namespace cadseg::synth {

constexpr double kPi = 3.14159265358979323846;

struct P2 {
  double x, y;
};

// Triangulates the polygon `outer` (any orientation) minus the `holes` (any
// orientation, strictly inside, disjoint) using only their vertices.
// Returns index triples into the concatenation outer ++ holes[0] ++ ...,
// counter-clockwise. Collinear boundary vertices are kept (no T-junctions).
// Throws cadseg::Error if the polygon is not simple.
std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<P2>& outer,
                                                   const std::vector<std::vector<P2>>& holes);

class Builder {
 public:
  // A new analytic surface (one ground-truth segment); area = exact area.
  int surface(const Primitive& prim, double area);
  void addArea(int surface, double area) { surf_area_[surface] += area; }
  // A new B-rep face on `surface`. sign = +1: the outward normal is the
  // primitive's natural one (plane normal; away from the axis / centre);
  // -1: towards it (holes, cavities).
  int face(int surface, int sign = +1);

  uint32_t vertex(const Vec3& p);
  // Adds a triangle on `face`, oriented by the face's outward normal.
  void tri(int face, const Vec3& a, const Vec3& b, const Vec3& c);
  // Strip between two polylines of equal length (closed: last joins first):
  // quads (a_i, a_i+1, b_i+1, b_i), each split into two triangles.
  void strip(int face, const std::vector<Vec3>& a, const std::vector<Vec3>& b, bool closed);
  // Planar face (normal = the face surface's plane normal) bounded by outer
  // with holes; only the given vertices are used.
  void planar(int face, const std::vector<Vec3>& outer, const std::vector<std::vector<Vec3>>& holes = {});

  Fixture finish(std::string name);

 private:
  Vec3 outwardAt(int face, const Vec3& p) const;
  struct Key {
    uint64_t a, b, c;
    bool operator==(const Key& o) const { return a == o.a && b == o.b && c == o.c; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      uint64_t h = k.a * 0x9E3779B97F4A7C15ull;
      h ^= k.b + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2);
      h ^= k.c + 0x85EBCA77C2B2AE63ull + (h << 6) + (h >> 2);
      return static_cast<size_t>(h);
    }
  };
  std::unordered_map<Key, uint32_t, KeyHash> index_;
  std::vector<Vec3> pos_;
  std::vector<Tri> tris_;
  std::vector<int> tri_face_;
  std::vector<int> face_surf_, face_sign_;
  std::vector<Primitive> surf_;
  std::vector<double> surf_area_;
};

// Points c + r (cos t u + sin t v), t = phase + 2 pi i / n, i = 0..n-1.
std::vector<Vec3> circle(const Vec3& c, const Vec3& u, const Vec3& v, double r, int n, double phase = 0);
// Two unit vectors completing n to a right-handed frame (u, v, n).
void frame(const Vec3& n, Vec3& u, Vec3& v);

// Point C + R normalize(sum_j s_j w_j e_j) of the sphere octant with signs
// s (+-1 per axis), integer weights w: fillets, corner patches and capsule
// ends built from it agree bit for bit on shared boundaries.
Vec3 octantPoint(const Vec3& C, double R, const int s[3], const int w[3]);
// The octant with signs s of the sphere (C, R), m subdivisions per edge:
// m^2 small near-regular triangles on `face`.
void octantPatch(Builder& b, int face, const Vec3& C, double R, const int s[3], int m);

Primitive planePrim(const Vec3& normal, const Vec3& point);
Primitive cylinderPrim(const Vec3& point, const Vec3& axis, double r);
Primitive conePrim(const Vec3& apex, const Vec3& axis, double half_angle);
Primitive spherePrim(const Vec3& c, double r);
Primitive torusPrim(const Vec3& c, const Vec3& axis, double R, double r);

}  // namespace cadseg::synth
