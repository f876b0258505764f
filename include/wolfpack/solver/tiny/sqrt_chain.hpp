// wolfpack/solver/tiny/sqrt_chain.hpp — least squares on a chain of blocks in square-root form: the
// Gauss–Newton step of a window of keyframes linked by motion factors, solved by Householder QR of
// the Jacobian (never its normal equations), so that it holds in float.
//
// What: SqrtChain<S, B, N, U, M> holds, for n ≤ N blocks of dimension B, the whitened linearized rows
//   a prior on block 0:            R0 δ0 + r0              (B rows, R0 upper triangular)
//   up to U unary rows on block k: J δk + r
//   M binary rows from k to k+1:   Ji δk + Jj δk+1 + r     (k + 1 < n)
// and solve() minimizes the sum of their squares over δ by eliminating the blocks in order: a QR of
// [carry; unary; binary] per block (the carry is the R the previous elimination left on this block),
// then back substitution, O(n·(B + U + M)·B²). marginalFirst() is the same first elimination alone:
// the B rows it leaves on block 1 are the square-root information block 0's rows had about block 1
// (the marginal prior of a keyframe that leaves the window).
//
// Why square root: the normal equations square the condition number. An IMU window mixes 1/σ² of
// ~1e8 (a pre-integrated position over 0.2 s) with ~1e1 (a prior, a fix): a block Cholesky of JᵀJ in
// float cancels the weak information away (measured: not positive definite at the first fix), the QR
// of J keeps it.
//
// Minimal use:
//   solver::tiny::SqrtChain<float, 15, 10, 3, 15> c;
//   c.reset(n, R0, r0);              // n blocks, the prior R0 δ0 + r0 on block 0
//   c.setUnary(k, J, r);             // rows on block k alone
//   c.setBinary(k, Ji, Jj, r_ij);    // rows between blocks k and k + 1
//   if (!c.solve(dx)) { /* a block is unobserved, or the rows are not finite */ }
//
// Embedded-safe (docs/conventions.md): fixed capacity, plain loops, no heap, no exceptions.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>

namespace wolfpack::solver::tiny {

namespace detail {
/// Householder QR of A's first `cols` columns, applied to all of A's columns: afterwards rows
/// 0..cols−1 hold R (upper triangular in those columns) and Qᵀ applied to the rest; rows below are
/// zero in those columns. The diagonal of R may be negative.
template <class S, int Rows, int Cols>
void triangularize(Eigen::Matrix<S, Rows, Cols>& A, int cols) {
  using std::sqrt;
  for (int j = 0; j < cols && j < Rows; ++j) {
    S norm2 = S(0);
    for (int i = j; i < Rows; ++i) norm2 += A(i, j) * A(i, j);
    if (!(norm2 > S(0))) continue;  // the column is already zero below (or NaN: solve() finds it)
    const S norm = sqrt(norm2);
    const S alpha = A(j, j) > S(0) ? -norm : norm;  // v = a − α e1 without cancellation
    const S v0 = A(j, j) - alpha;
    const S beta = S(1) / (norm2 - A(j, j) * alpha);  // 2 / ‖v‖² = 1 / (α² − a0 α)
    A(j, j) = alpha;
    for (int c = j + 1; c < Cols; ++c) {
      S d = v0 * A(j, c);
      for (int i = j + 1; i < Rows; ++i) d += A(i, j) * A(i, c);
      d *= beta;
      A(j, c) -= d * v0;
      for (int i = j + 1; i < Rows; ++i) A(i, c) -= d * A(i, j);
    }
    for (int i = j + 1; i < Rows; ++i) A(i, j) = S(0);
  }
}
}  // namespace detail

template <class S, int B, std::size_t N, int U, int M>
class SqrtChain {
  static_assert(B > 0 && N > 0 && U >= 0 && M > 0, "wolfpack::solver::tiny::SqrtChain: sizes");

 public:
  using Block = Eigen::Matrix<S, B, B>;
  using Vec = Eigen::Matrix<S, B, 1>;
  using UnaryJ = Eigen::Matrix<S, U, B>;
  using UnaryR = Eigen::Matrix<S, U, 1>;
  using BinaryJ = Eigen::Matrix<S, M, B>;
  using BinaryR = Eigen::Matrix<S, M, 1>;

  /// n blocks (≤ N), no rows but the prior R0 δ0 + r0 on block 0.
  void reset(std::size_t n, const Block& R0, const Vec& r0) {
    n_ = n < N ? n : N;
    R0_ = R0;
    r0_ = r0;
    for (std::size_t k = 0; k < n_; ++k) unary_rows_[k] = 0;
  }
  std::size_t size() const { return n_; }

  /// The first `rows` (≤ U) rows of J, r as block k's unary rows.
  void setUnary(std::size_t k, const UnaryJ& J, const UnaryR& r, int rows = U) {
    uJ_[k] = J;
    ur_[k] = r;
    unary_rows_[k] = rows;
  }
  /// The rows between blocks k and k + 1 (setBinary, or written in place through the references).
  void setBinary(std::size_t k, const BinaryJ& Ji, const BinaryJ& Jj, const BinaryR& r) {
    bJi_[k] = Ji;
    bJj_[k] = Jj;
    br_[k] = r;
  }
  BinaryJ& binaryJi(std::size_t k) { return bJi_[k]; }
  BinaryJ& binaryJj(std::size_t k) { return bJj_[k]; }
  BinaryR& binaryR(std::size_t k) { return br_[k]; }

  /// δ(0..n−1) minimizing Σ‖rows‖²; false if a block's R is singular or anything is not finite.
  /// cost: ½ Σ‖r‖² at δ = 0 (the linearization point), for the caller's convergence test.
  bool solve(Vec* dx, S* cost = nullptr) {
    // Carry for block k: B rows [C | c] on block k alone.
    Block C = R0_;
    Vec c = r0_;
    S total = S(0.5) * r0_.squaredNorm();
    for (std::size_t k = 0; k < n_; ++k) {
      const bool last = k + 1 == n_;
      W_.setZero();
      W_.template block<B, B>(0, 0) = C;
      W_.template block<B, 1>(0, 2 * B) = c;
      int row = B;
      for (int i = 0; i < unary_rows_[k]; ++i, ++row) {
        W_.template block<1, B>(row, 0) = uJ_[k].row(i);
        W_(row, 2 * B) = ur_[k](i);
        total += S(0.5) * ur_[k](i) * ur_[k](i);
      }
      if (!last) {
        W_.template block<M, B>(row, 0) = bJi_[k];
        W_.template block<M, B>(row, B) = bJj_[k];
        W_.template block<M, 1>(row, 2 * B) = br_[k];
        total += S(0.5) * br_[k].squaredNorm();
      }
      detail::triangularize(W_, B);
      Rkk_[k] = W_.template block<B, B>(0, 0);
      Rk1_[k] = W_.template block<B, B>(0, B);
      q_[k] = W_.template block<B, 1>(0, 2 * B);
      if (!last) {  // the rows left on block k+1 become its carry: reduce them to B rows
        Carry& T = T_;
        T = W_.template block<kRows - B, B + 1>(B, B);
        detail::triangularize(T, B);
        C = T.template block<B, B>(0, 0);
        c = T.template block<B, 1>(0, B);
      }
    }
    // Back substitution: R_kk δk = −(q_k + R_k,k+1 δk+1).
    for (std::size_t k = n_; k-- > 0;) {
      Vec rhs = -q_[k];
      if (k + 1 < n_) rhs.noalias() -= Rk1_[k].lazyProduct(dx[k + 1]);
      for (int i = B; i-- > 0;) {
        S s = rhs(i);
        for (int j = i + 1; j < B; ++j) s -= Rkk_[k](i, j) * dx[k](j);
        const S d = Rkk_[k](i, i);
        if (!(std::abs(d) > S(0))) return false;
        dx[k](i) = s / d;
      }
      if (!dx[k].allFinite()) return false;
    }
    if (cost) *cost = total;
    return true;
  }

  /// Block 0 eliminated (n ≥ 2): R δ1 + r, the square-root marginal information on block 1 that the
  /// prior, block 0's unary rows and the binary rows 0–1 carry. False if not finite.
  bool marginalFirst(Block& R, Vec& r) {
    if (n_ < 2) return false;
    W_.setZero();
    W_.template block<B, B>(0, 0) = R0_;
    W_.template block<B, 1>(0, 2 * B) = r0_;
    int row = B;
    for (int i = 0; i < unary_rows_[0]; ++i, ++row) {
      W_.template block<1, B>(row, 0) = uJ_[0].row(i);
      W_(row, 2 * B) = ur_[0](i);
    }
    W_.template block<M, B>(row, 0) = bJi_[0];
    W_.template block<M, B>(row, B) = bJj_[0];
    W_.template block<M, 1>(row, 2 * B) = br_[0];
    detail::triangularize(W_, B);
    T_ = W_.template block<kRows - B, B + 1>(B, B);
    detail::triangularize(T_, B);
    R = T_.template block<B, B>(0, 0);
    r = T_.template block<B, 1>(0, B);
    return R.allFinite() && r.allFinite();
  }

 private:
  static constexpr int kRows = B + U + M;  // carry, unary, binary
  static_assert(kRows - B >= B, "wolfpack::solver::tiny::SqrtChain: U + M >= B rows (the carry is B rows)");
  using Work = Eigen::Matrix<S, kRows, 2 * B + 1>;
  using Carry = Eigen::Matrix<S, kRows - B, B + 1>;

  std::size_t n_ = 0;
  Block R0_ = Block::Zero();
  Vec r0_ = Vec::Zero();
  std::array<UnaryJ, N> uJ_{};
  std::array<UnaryR, N> ur_{};
  std::array<int, N> unary_rows_{};
  std::array<BinaryJ, N> bJi_{}, bJj_{};
  std::array<BinaryR, N> br_{};
  std::array<Block, N> Rkk_{}, Rk1_{};
  std::array<Vec, N> q_{};
  Work W_;   // members, not locals: 33×31 floats is 4 KB, too much for a firmware stack frame
  Carry T_;
};

}  // namespace wolfpack::solver::tiny
