// wolfpack/io/noise.hpp — random vectors that are the same on every compiler.
//
// What: drawVector<N>(dist, rng) fills an N-vector with N draws dist(rng). Written as
// Eigen::Vector3d(n(rng), n(rng), n(rng)), the order of the three draws is the compiler's (C++ leaves
// the order of function arguments unspecified: GCC 12 evaluates them last first, clang 14 first
// first), so one seed gave the synthesized fixes, the simulated IMU and every test's noise another
// realization under clang — and a bound tuned on one realization failed on the other.
//
// Minimal use:
//   std::mt19937 rng(42);
//   std::normal_distribution<double> n(0.0, 1.0);
//   const Eigen::Vector3d w = io::drawVector<3>(n, rng);   // w[2] drawn first, then w[1], w[0]
//
// Invariants: the last component is drawn first, down to the first: the order GCC 12 gave the
// expressions this replaces, so the data and the figures measured with them stay as they were.
#pragma once

#include <Eigen/Core>

namespace wolfpack::io {

template <int N, class Dist, class Rng>
Eigen::Matrix<typename Dist::result_type, N, 1> drawVector(Dist& dist, Rng& rng) {
  static_assert(N > 0, "drawVector<N>: N is a fixed size > 0");
  Eigen::Matrix<typename Dist::result_type, N, 1> v;
  for (int i = N - 1; i >= 0; --i) v[i] = dist(rng);
  return v;
}

}  // namespace wolfpack::io
