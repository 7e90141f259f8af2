// Internal: the dividing rules of paper §3 on a sorted log-m list, exposed
// for the tests and the measurement program (bench/split_quality.cpp).
#pragma once
#include <cstddef>
#include <vector>

namespace cadseg::detail {

// Distance of the paper's clustering between two clusters given by the log
// of the sum of their members' m and their sizes: |log mean1 - log mean2|.
double clusterDistance(double log_sum1, size_t n1, double log_sum2, size_t n2);
// log(exp(a) + exp(b)) without overflow or underflow.
double logAddExp(double a, double b);

// The paper's clustering, brute force O(n^2): the same arithmetic and the
// same tie-breaking (smallest distance, then leftmost pair) as
// paperDividingIndex. Reference for the tests.
size_t paperDividingIndexBruteForce(const std::vector<double>& sorted_log_m);

// cadseg's robust rule (documented in split.cpp). sorted_log_m ascending;
// weights (same size, >= 0) are the faces' areas in the same order.
size_t robustDividingIndex(const std::vector<double>& sorted_log_m, const std::vector<double>& weights);

// Otsu's two-class split of the sorted values with the given weights
// (empty: equal weights): the index k maximising the between-class variance;
// never splits equal values.
size_t otsuDividingIndex(const std::vector<double>& sorted_log_m, const std::vector<double>& weights);

}  // namespace cadseg::detail
