// wolfpack/problem/marginalization.hpp — marginalizing a keyframe out of the tree into a Gaussian prior
// on its Markov blanket (the Schur complement, in square-root form).
//
// What: marginalizeFrame(tree, kf) linearizes, at the tree's current values, every factor that
// constrains keyframe kf or one of its captures (motion, absolute, landmark factors, an earlier
// marginalization prior) and the priors of kf's own blocks, each whitened and weighted by its robust
// loss at the current residual (√ρ′, as iteratively reweighted least squares does). With the blocks of
// kf and its captures as m and every other non-fixed block those factors touch as b (the blanket:
// the next keyframe, calibrations, static sensor parameters, landmarks), it forms
//   H = Σ Jᵀ J,  g = Σ Jᵀ r,   H* = H_bb − H_bm H_mm⁺ H_mb,   g* = g_b − H_bm H_mm⁺ g_m
// and factors H* = Pᵀ L Lᵀ P (Cholesky with pivoting), stopping at the first pivot below a relative
// threshold (directions the data do not observe carry no information and stay out): J̄ = Lᵀ P,
// L₁ r̄ = (P g*)₁. The result is a
// MarginalPrior r(x_b) = r̄ + J̄ (x_b ⊖ x̄_b) (factor/marginal_prior.hpp) with the blanket's BlockRefs.
// Tree managers add it (Tree::addMarginalPrior) before they remove kf, so the blanket's blocks stay
// active throughout.
//
// Decision (consistency): J̄ stays the Jacobian at x̄_b, the blanket's values at marginalization
// (first-estimate Jacobians for the prior), while the other factors on the blanket are relinearized
// at every solve; the inconsistency this leaves (the prior's null space may differ from theirs) is
// accepted, as OKVIS and VINS-Mono do, and measured (the NEES test in tests/problem/).
//
// Invariants: nothing in the tree changes; a keyframe whose factors cannot be evaluated (a factor
// refuses, a non-finite value) yields no prior (std::nullopt), and the caller falls back to removal.
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/factor/marginal_prior.hpp>
#include <wolfpack/factor/prior_factor.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/tree/nodes.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace wolfpack {

struct Marginalized {
  MarginalPrior prior;
  std::vector<tree::BlockRef> blanket;  // the prior's blocks, in its order
};

namespace detail {

// √ρ′(s) of the tree's robust losses (Ceres's definitions, scale a): the IRLS weight of a residual.
inline double lossWeight(const tree::Loss& loss, double s) {
  using K = tree::Loss::Kind;
  const double a = loss.scale, b = a * a;
  switch (loss.kind) {
    case K::kNone: return 1.0;
    case K::kHuber: return s <= b ? 1.0 : std::sqrt(a / std::sqrt(s));
    case K::kCauchy: return std::sqrt(1.0 / (1.0 + s / b));
    case K::kSoftLOne: return std::sqrt(1.0 / std::sqrt(1.0 + s / b));
    case K::kArctan: return std::sqrt(1.0 / (1.0 + (s / a) * (s / a)));
    case K::kTukey: return s <= b ? 1.0 - s / b : 0.0;
  }
  return 1.0;
}
// ρ(s) itself (Ceres' definitions): a robust factor's cost is ½ ρ(‖r‖²).
inline double lossValue(const tree::Loss& loss, double s) {
  using K = tree::Loss::Kind;
  const double a = loss.scale, b = a * a;
  switch (loss.kind) {
    case K::kNone: return s;
    case K::kHuber: return s <= b ? s : 2.0 * a * std::sqrt(s) - b;
    case K::kCauchy: return b * std::log1p(s / b);
    case K::kSoftLOne: return 2.0 * b * (std::sqrt(1.0 + s / b) - 1.0);
    case K::kArctan: return a * std::atan2(s, a);
    case K::kTukey: return s <= b ? b / 3.0 * (1.0 - std::pow(1.0 - s / b, 3)) : b / 3.0;
  }
  return s;
}

// One linearized term: its residual and, per place, the block and the tangent Jacobian.
struct LinearTerm {
  Eigen::VectorXd r;
  std::vector<std::uint64_t> serial;  // per place
  std::vector<Eigen::MatrixXd> J;     // per place, rows × tangent
};

template <class F, class Node, class... G>
bool linearizeTyped(const Node& n, LinearTerm& out, meta::TypeList<G...>) {
  typename F::Residual r;
  std::tuple<typename F::template Jacobian<G>...> J;
  const bool ok = [&]<std::size_t... k>(std::index_sequence<k...>) {
    return n.factor(lie::Map<const G>(n.data[k])..., r, &std::get<k>(J)...);
  }(std::index_sequence_for<G...>{});
  if (!ok || !r.allFinite()) return false;
  out.r = r;
  out.serial.assign(n.serial.begin(), n.serial.end());
  out.J.resize(sizeof...(G));  // assigned, not pushed: a reused term keeps its storage
  std::apply([&](const auto&... Jk) {
    std::size_t k = 0;
    ((out.J[k++] = Jk), ...);
  }, J);
  return true;
}

// The factor's whitened residual and tangent Jacobians at its blocks' values, weighted by √ρ′;
// `squared_norm`, when given, receives ‖r‖² before the weight (the loss's argument).
template <class Node>
bool linearizeFactor(const Node& n, LinearTerm& out, double* squared_norm = nullptr) {
  using F = std::remove_cvref_t<decltype(n.factor)>;
  if constexpr (requires { F::kRunTimePlaces; }) {
    std::vector<const double*> x(n.data.begin(), n.data.end());
    out.r.resize(n.factor.residualSize());
    out.J.assign(n.owner.size(), Eigen::MatrixXd());
    if (!n.factor.evaluate(x.data(), out.r.data(), out.J.data())) return false;
    out.serial.assign(n.serial.begin(), n.serial.end());
  } else {
    if (!linearizeTyped<F>(n, out, typename F::Groups{})) return false;
  }
  const double s = out.r.squaredNorm();
  if (squared_norm) *squared_norm = s;
  const double w = lossWeight(n.loss, s);
  if (w != 1.0) {
    out.r *= w;
    for (auto& J : out.J) J *= w;
  }
  for (const auto& J : out.J)
    if (!J.allFinite()) return false;
  return true;
}

// A block's prior W (x ⊖ mean) (prior_factor.hpp) as a term on that block; false when it has none.
template <class Block>
bool linearizePrior(const Block& block, std::uint64_t serial, LinearTerm& out) {
  using G = typename Block::Group;
  const auto prior = priorFactorOf(block);
  if (!prior) return false;
  typename PriorFactor<G>::Residual r;
  typename PriorFactor<G>::template Jacobian<G> J;
  (*prior)(lie::Map<const G>(block.data()), r, &J);
  out.r = r;
  out.serial.assign(1, serial);
  out.J.assign(1, Eigen::MatrixXd(J));  // constructed, not assigned into: GCC 12 misreads a 1×1 copy (-Warray-bounds)
  return true;
}

// Pivoted Cholesky of a positive semi-definite A: A(perm, perm) = L Lᵀ with L n × rank, stopping at
// the first pivot below tol (the rank). Loops on MatrixXd rather than Eigen's LDLT/eigen solvers:
// the same factor for these small dense matrices, and a fraction of their compile time (Eigen's
// LDLT<MatrixXd> alone cost 4 s of front end per TU that has a sliding window).
struct PivotedCholesky {
  Eigen::MatrixXd L;
  std::vector<int> perm;
  int rank = 0;
};
inline PivotedCholesky pivotedCholesky(Eigen::MatrixXd A, double relative_tol) {
  const int n = static_cast<int>(A.rows());
  PivotedCholesky c;
  c.L = Eigen::MatrixXd::Zero(n, n);
  c.perm.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) c.perm[static_cast<std::size_t>(i)] = i;
  double max_diag = 0;
  for (int i = 0; i < n; ++i) max_diag = std::max(max_diag, A(i, i));
  const double tol = relative_tol * std::max(1.0, max_diag);
  for (int k = 0; k < n; ++k) {
    int p = k;
    for (int i = k + 1; i < n; ++i)
      if (A(i, i) > A(p, p)) p = i;
    if (!(A(p, p) > tol)) break;
    if (p != k) {
      A.row(k).swap(A.row(p));
      A.col(k).swap(A.col(p));
      c.L.row(k).swap(c.L.row(p));
      std::swap(c.perm[static_cast<std::size_t>(k)], c.perm[static_cast<std::size_t>(p)]);
    }
    const double d = std::sqrt(A(k, k));
    c.L(k, k) = d;
    for (int i = k + 1; i < n; ++i) c.L(i, k) = A(i, k) / d;
    for (int j = k + 1; j < n; ++j)
      for (int i = j; i < n; ++i) {
        A(i, j) -= c.L(i, k) * c.L(j, k);
        A(j, i) = A(i, j);
      }
    c.rank = k + 1;
  }
  return c;
}
// X = A⁻¹ B for a full-rank factor of A.
inline Eigen::MatrixXd choleskySolve(const PivotedCholesky& c, const Eigen::MatrixXd& B) {
  const int n = static_cast<int>(c.L.rows());
  Eigen::MatrixXd Y(n, B.cols());
  for (int i = 0; i < n; ++i) Y.row(i) = B.row(c.perm[static_cast<std::size_t>(i)]);  // P B
  for (int i = 0; i < n; ++i) {                                                      // L Z = P B
    for (int k = 0; k < i; ++k) Y.row(i) -= c.L(i, k) * Y.row(k);
    Y.row(i) /= c.L(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {                                                 // Lᵀ W = Z
    for (int k = i + 1; k < n; ++k) Y.row(i) -= c.L(k, i) * Y.row(k);
    Y.row(i) /= c.L(i, i);
  }
  Eigen::MatrixXd X(n, B.cols());
  for (int i = 0; i < n; ++i) X.row(c.perm[static_cast<std::size_t>(i)]) = Y.row(i);  // Pᵀ W
  return X;
}

struct BlockInfo {
  tree::BlockRef ref;
  int tangent = 0, ambient = 0;
  bool fixed = false;
  Eigen::VectorXd value;
  MarginalPrior::MinusFn minus = nullptr;
  int column = -1;  // in H
  bool marginalized = false;  // owned by the keyframe or one of its captures
};

// The Markov blanket's prior from the linearized terms (the top of this file): not a template, so a
// TU with several windowed Problems compiles the dense part once.
inline std::optional<Marginalized> schurToPrior(std::vector<BlockInfo>& blocks, const std::vector<std::uint64_t>& serials,
                                               const std::vector<LinearTerm>& terms, double rank_threshold,
                                               Marginalized out) {
  // Columns: m first, then b; fixed blocks are constants (no column). The products below are
  // lazyProduct: these matrices are small, and Eigen's blocked GEMM costs compile time per TU.
  int dim_m = 0, dim = 0;
  for (auto& b : blocks)
    if (!b.fixed && b.marginalized) b.column = dim_m, dim_m += b.tangent;
  dim = dim_m;
  for (auto& b : blocks)
    if (!b.fixed && !b.marginalized) b.column = dim, dim += b.tangent;
  const int dim_b = dim - dim_m;
  if (dim_b == 0) return std::nullopt;  // nothing stays that kf's factors inform

  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(dim, dim);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(dim);
  for (const auto& t : terms) {
    for (std::size_t p = 0; p < t.serial.size(); ++p) {
      const auto& bp = blocks[std::find(serials.begin(), serials.end(), t.serial[p]) - serials.begin()];
      if (bp.column < 0) continue;
      g.segment(bp.column, bp.tangent) += t.J[p].transpose().lazyProduct(t.r);
      for (std::size_t q = 0; q < t.serial.size(); ++q) {
        const auto& bq = blocks[std::find(serials.begin(), serials.end(), t.serial[q]) - serials.begin()];
        if (bq.column < 0) continue;
        H.block(bp.column, bq.column, bp.tangent, bq.tangent) += t.J[p].transpose().lazyProduct(t.J[q]);
      }
    }
  }
  // Schur complement onto b (H_mm must be determined: every direction of m informed).
  Eigen::MatrixXd Hs = H.bottomRightCorner(dim_b, dim_b);
  Eigen::VectorXd gs = g.tail(dim_b);
  if (dim_m > 0) {
    const detail::PivotedCholesky mm = detail::pivotedCholesky(H.topLeftCorner(dim_m, dim_m), rank_threshold);
    if (mm.rank < dim_m) return std::nullopt;
    Eigen::MatrixXd Hm_rhs(dim_m, dim_b + 1);
    Hm_rhs << H.topRightCorner(dim_m, dim_b), g.head(dim_m);
    const Eigen::MatrixXd X = detail::choleskySolve(mm, Hm_rhs);  // H_mm⁻¹ [H_mb g_m]
    Hs -= H.topRightCorner(dim_m, dim_b).transpose().lazyProduct(X.leftCols(dim_b));
    gs -= H.topRightCorner(dim_m, dim_b).transpose().lazyProduct(X.col(dim_b));
  }
  Hs = 0.5 * (Hs + Hs.transpose());
  // H*(perm, perm) = L Lᵀ (L: dim_b × rank): J̄ = Lᵀ P, and r̄ from L₁ r̄ = (P g*)₁, L₁ the first
  // rank rows (J̄ᵀ r̄ = g* on the observed directions); unobserved directions carry no row.
  const detail::PivotedCholesky bb = detail::pivotedCholesky(Hs, rank_threshold);
  const int rank = bb.rank;
  if (rank == 0) return std::nullopt;
  out.prior.J = Eigen::MatrixXd::Zero(rank, dim_b);
  for (int i = 0; i < dim_b; ++i)
    for (int k = 0; k < rank; ++k) out.prior.J(k, bb.perm[static_cast<std::size_t>(i)]) = bb.L(i, k);
  out.prior.r_bar.resize(rank);
  for (int i = 0; i < rank; ++i) {
    double v = gs[bb.perm[static_cast<std::size_t>(i)]];
    for (int k = 0; k < i; ++k) v -= bb.L(i, k) * out.prior.r_bar[k];
    out.prior.r_bar[i] = v / bb.L(i, i);
  }
  // The blanket's blocks in column order.
  std::vector<const detail::BlockInfo*> b_blocks;
  for (const auto& b : blocks)
    if (b.column >= dim_m) b_blocks.push_back(&b);
  std::sort(b_blocks.begin(), b_blocks.end(), [](const auto* a, const auto* c) { return a->column < c->column; });
  for (const auto* b : b_blocks) {
    out.prior.blocks.push_back({b->tangent, b->ambient, b->value, b->minus});
    out.blanket.push_back(b->ref);
  }
  if (!out.prior.J.allFinite() || !out.prior.r_bar.allFinite()) return std::nullopt;
  return out;
}

}  // namespace detail

/// The prior that keyframe kf's factors leave on its blanket (see the top of this file).
template <class TreeT>
std::optional<Marginalized> marginalizeFrame(TreeT& tree, tree::Handle<typename TreeT::FrameT> kf,
                                             double rank_threshold = 1e-9) {
  const auto* frame = tree.frame(kf);
  if (!frame) return std::nullopt;
  std::vector<tree::NodeRef> m_owners{TreeT::ref(kf)};
  for (const tree::NodeRef& c : frame->captures) m_owners.push_back(c);
  auto isM = [&](const tree::NodeRef& o) { return std::find(m_owners.begin(), m_owners.end(), o) != m_owners.end(); };

  // The factors on kf and its captures, each once.
  std::vector<tree::NodeRef> factors;
  for (const tree::NodeRef& o : m_owners)
    tree.withConstrainedBy(o, [&](std::vector<tree::NodeRef>& by) {
      for (const tree::NodeRef& f : by)
        if (std::find(factors.begin(), factors.end(), f) == factors.end()) factors.push_back(f);
    });

  // Blocks by serial, and the linearized terms.
  std::vector<detail::BlockInfo> blocks;
  std::vector<std::uint64_t> serials;
  auto blockOf = [&](std::uint64_t serial, tree::NodeRef owner, std::size_t key) -> detail::BlockInfo& {
    if (auto it = std::find(serials.begin(), serials.end(), serial); it != serials.end()) return blocks[it - serials.begin()];
    detail::BlockInfo b;
    b.ref = {owner, key};
    tree.visitBlock(owner, key, [&](auto& block) {
      using G = typename std::remove_reference_t<decltype(block)>::Group;
      b.tangent = G::kTangentDim;
      b.ambient = G::kAmbientDim;
      b.fixed = block.fixed();
      b.value = Eigen::Map<const Eigen::VectorXd>(block.data(), G::kAmbientDim);
      b.minus = &MarginalPrior::minusOf<G>;
    });
    serials.push_back(serial);
    blocks.push_back(std::move(b));
    return blocks.back();
  };
  std::vector<detail::LinearTerm> terms;
  Marginalized out;
  for (const tree::NodeRef& f : factors) {
    detail::LinearTerm t;
    bool ok = false;
    std::vector<std::pair<tree::NodeRef, std::size_t>> places;
    tree.visitFactor(f, [&](const auto& n) {
      ok = detail::linearizeFactor(n, t);
      for (std::size_t p = 0; p < n.owner.size(); ++p) places.emplace_back(n.owner[p], n.key[p]);
    });
    if (!ok) return std::nullopt;
    for (std::size_t p = 0; p < places.size(); ++p) blockOf(t.serial[p], places[p].first, places[p].second);
    terms.push_back(std::move(t));
  }
  // The priors of the marginalized blocks themselves: W (x ⊖ mean).
  for (const tree::NodeRef& o : m_owners) {
    tree.visitNode(o, [&](auto& n) {
      if constexpr (requires { n.blocks; }) {
        n.blocks.forEach([&](auto k, auto, auto& block) {
          const std::uint64_t serial = n.blocks.serial[k.value];
          if (serial == 0 || block.fixed()) return;
          detail::LinearTerm t;  // the back-ends' prior residual
          if (!detail::linearizePrior(block, serial, t)) return;
          blockOf(serial, o, k.value);
          terms.push_back(std::move(t));
        });
      }
    });
  }

  for (auto& b : blocks) b.marginalized = isM(b.ref.owner);
  return detail::schurToPrior(blocks, serials, terms, rank_threshold, std::move(out));
}

}  // namespace wolfpack
