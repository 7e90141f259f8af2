// Internal: the dividing rules of paper §3 on a sorted log-m list, exposed
// for the tests and the measurement program (bench/split_quality.cpp).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cadseg/adjacency.h"
#include "cadseg/face_metrics.h"
#include "cadseg/mesh.h"
#include "cadseg/split.h"

namespace cadseg::detail {

// Distance of the paper's clustering between two clusters given by the log
// of the sum of their members' m and their sizes: |log mean1 - log mean2|.
double clusterDistance(double log_sum1, size_t n1, double log_sum2, size_t n2);
// logMetric from the face table (faceMetrics of the scaled mesh): log m per
// face, degenerate faces (kDegenerateLogM) listed when degenerate is not null.
void logMetricFromMetrics(const FaceMetrics& fm, std::vector<double>& log_m, std::vector<uint32_t>* degenerate);
// logMetric with each face's area (faceArea's value); area and degenerate
// may be null. Builds the face table.
void logMetricAndArea(const Mesh& scaled, std::vector<double>& log_m, std::vector<double>* area,
                      std::vector<uint32_t>* degenerate);
// The faces not left out (left_out null: all), sorted by (log m, face id)
// ascending, as std::sort with that comparison gives. O(n) (radix sort).
std::vector<uint32_t> sortByLogM(const std::vector<double>& log_m, const std::vector<uint8_t>* left_out = nullptr);

// log(exp(a) + exp(b)) without overflow or underflow.
double logAddExp(double a, double b);

// The paper's clustering, brute force O(n^2): the same arithmetic and the
// same tie-breaking (smallest distance, then leftmost pair) as
// paperDividingIndex. Reference for the tests.
size_t paperDividingIndexBruteForce(const std::vector<double>& sorted_log_m);

// The two implementations behind paperDividingIndex (no input checks;
// sorted_log_m ascending, finite, fewer than 2^32 values).
inline constexpr size_t kNoIndex = static_cast<size_t>(-1);
// O(n) local-minimum merging; kNoIndex where rounding put a merged value
// outside its parts (the result would then not be guaranteed).
size_t paperDividingIndexChain(const std::vector<double>& sorted_log_m);
// O(n log n) exact greedy with an indexed heap.
size_t paperDividingIndexHeap(const std::vector<double>& sorted_log_m);

// cadseg's robust rule (documented in robust_rule.cpp). sorted_log_m ascending;
// weights (same size, >= 0) are the faces' areas in the same order.
size_t robustDividingIndex(const std::vector<double>& sorted_log_m, const std::vector<double>& weights);

// Otsu's two-class split of the sorted values with the given weights
// (empty: equal weights): the index k maximising the between-class variance;
// never splits equal values.
size_t otsuDividingIndex(const std::vector<double>& sorted_log_m, const std::vector<double>& weights);

// Faces whose neighbourhood is flat (SplitParams::flat_deg), ascending.
// normals: the unit face normals of the mesh adj belongs to (FaceMetrics::
// normal; zero for a degenerate face).
std::vector<uint32_t> flatFaces(const std::vector<Vec3>& normals, const Adjacency& adj, const SplitParams& p);

// Faces among `candidate` (one flag per face) whose neighbourhood among the
// candidates is doubly curved (SplitParams::doubly_curved_ratio), ascending.
// normals as for flatFaces.
std::vector<uint32_t> doublyCurvedFaces(const std::vector<Vec3>& normals, const Adjacency& adj, const SplitParams& p,
                                        const std::vector<uint8_t>& candidate);

// The doubly-curved criterion on the unit normals n of `faces` (at least 4;
// fewer: false): off one Gauss circle (fit::onOneGaussCircle with
// p.doubly_curved_ratio against the middle eigenvalue of their mean
// covariance) and that covariance's smallest eigenvalue above the square of
// sin(p.doubly_curved_min_deg).
bool offOneGaussCircle(const std::vector<Vec3>& n, const std::vector<uint32_t>& faces, const SplitParams& p);

}  // namespace cadseg::detail
