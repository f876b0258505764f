// wolfpack/motion/detail/fixed_size.hpp — small fixed-size linear algebra the motion layer needs, written
// so that it stays embedded-safe.
//
// What: mul(A, B), a fixed-size product evaluated coefficient by coefficient (Eigen's lazyProduct), and
// lowerSqrtInformation(Q, W), W = L⁻¹ with Q = L Lᵀ (lie/detail/cholesky.hpp), by plain loops over compile-time sizes.
//
// Why not Eigen's own: above EIGEN_GEMM_TO_COEFFBASED_THRESHOLD (rows + cols + depth ≥ 20, e.g. 9×9·9×9)
// a fixed-size `A * B` goes through the blocked GEMM kernel, and Eigen::LLT and triangularView().solve()
// through the blocked level-3 triangular solver. At run time those paths use stack buffers for these
// sizes, but their code references aligned_malloc/free and a function-local static (the cache sizes,
// __cxa_guard_acquire), so a firmware link pulls in the heap and libsupc++, and the embedded check
// (firmware/size_report.cmake) refuses them. At 9×9 the plain loops are also as fast.
//
// Minimal use:
//   Eigen::Matrix<S, 9, 9> C = motion::detail::mul(A, B);
//   if (!motion::detail::lowerSqrtInformation(Q, W)) { /* Q not positive definite, W zeroed */ }
//
// WARNING
//  * Do not chain mul(): mul(mul(A, B), C) evaluates the inner product once (it returns a matrix), but
//    A.lazyProduct(B).lazyProduct(C) would recompute it per coefficient.
//  * lowerSqrtInformation reads the lower triangle of Q only (as Eigen::LLT<…, Lower> does).
#pragma once

#include <wolfpack/lie/detail/cholesky.hpp>

#include <Eigen/Core>

namespace wolfpack::motion::detail {

/// A·B for fixed-size operands, evaluated coefficient-wise (no GEMM kernel, no temporary blocking).
template <class A, class B>
Eigen::Matrix<typename A::Scalar, A::RowsAtCompileTime, B::ColsAtCompileTime> mul(const Eigen::MatrixBase<A>& a,
                                                                                 const Eigen::MatrixBase<B>& b) {
  static_assert(A::RowsAtCompileTime >= 0 && A::ColsAtCompileTime >= 0 && B::ColsAtCompileTime >= 0,
                "wolfpack::motion::detail::mul is for fixed-size operands");
  return a.lazyProduct(b);
}

/// W = L⁻¹ (lower triangular, zeros above the diagonal) with Q = L Lᵀ; returns false when Q is not
/// positive definite (W zeroed) or W is not finite. Works for any scalar (double, float, Jet).
template <class S, int N>
bool lowerSqrtInformation(const Eigen::Matrix<S, N, N>& Q, Eigen::Matrix<S, N, N>& W) {
  static_assert(N > 0, "wolfpack::motion::detail::lowerSqrtInformation: fixed size N > 0");
  Eigen::Matrix<S, N, N> L;
  if (!lie::detail::lowerCholesky(Q, L)) {
    W.setZero();
    return false;
  }
  W.setZero();
  for (int j = 0; j < N; ++j) {  // forward substitution L W = I, column j
    W(j, j) = S(1) / L(j, j);
    for (int i = j + 1; i < N; ++i) {
      S s = S(0);
      for (int k = j; k < i; ++k) s -= L(i, k) * W(k, j);
      W(i, j) = s / L(i, i);
    }
  }
  return W.allFinite();
}

}  // namespace wolfpack::motion::detail
