// Helpers shared by the fixture files (issue 2 item 6): walls, plane faces,
// exact fractions. Internal to src/synth.
#pragma once
#include <string>
#include <vector>

#include "builder.h"

namespace cadseg::synth {

inline const Vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

// Throws cadseg::Error("fixture: " + msg) unless ok.
void require(bool ok, const std::string& msg);
// Points i0, i0+1, ..., i1 of a closed ring (indices modulo its size).
std::vector<Vec3> arc(const std::vector<Vec3>& ring, size_t i0, size_t i1);
// A wall between consecutive rings (bottom to top) as two half B-rep faces
// of one surface (CAD systems split full cylinders in two), or one face.
void wall(Builder& b, int surf, int sign, const std::vector<std::vector<Vec3>>& rings, bool split = true);
// A new plane surface of exact `area` and one face on it bounded by outer with holes; returns the face.
int planeFace(Builder& b, const Vec3& normal, const Vec3& point, double area, const std::vector<Vec3>& outer,
              const std::vector<std::vector<Vec3>>& holes = {});
// Area of the regular n-gon of circumradius r.
double polygonArea(double r, int n);
// a + (b - a) i / n, exactly a at i = 0 and b at i = n (no drift at the ends).
double lerpAt(double a, double b, int i, int n);

}  // namespace cadseg::synth
