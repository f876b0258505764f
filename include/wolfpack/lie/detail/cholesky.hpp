// wolfpack/lie/detail/cholesky.hpp — the Cholesky factor of a small fixed-size matrix, by plain loops.
//
// What: lowerCholesky(Q, L): Q = L Lᵀ with L lower triangular (zeros above the diagonal); false when
// Q is not positive definite (a pivot ≤ 0 or NaN). It reads the lower triangle of Q only, as
// Eigen::LLT<…, Lower> does. The state layer checks prior covariances with it and the motion layer
// builds square-root informations on it (motion/detail/fixed_size.hpp).
//
// Why not Eigen::LLT: its blocked routine references the heap and a function-local static (see
// motion/detail/fixed_size.hpp), and it is one heavy instantiation per matrix size (clang
// -ftime-trace of hello_wolfpack: ~1 s of templates for each of the 1×1 and 2×2 block covariances).
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace wolfpack::lie::detail {

/// Q = L Lᵀ (L lower triangular); false if Q is not positive definite. Any scalar (double, float, Jet).
template <class S, int N>
bool lowerCholesky(const Eigen::Matrix<S, N, N>& Q, Eigen::Matrix<S, N, N>& L) {
  using std::sqrt;
  static_assert(N > 0, "wolfpack::lie::detail::lowerCholesky: fixed size N > 0");
  L.setZero();
  for (int j = 0; j < N; ++j) {  // column j (left-looking, as Eigen's unblocked LLT)
    S d = Q(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > S(0))) return false;  // also refuses NaN
    L(j, j) = sqrt(d);
    for (int i = j + 1; i < N; ++i) {
      S s = Q(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s / L(j, j);
    }
  }
  return true;
}

}  // namespace wolfpack::lie::detail
