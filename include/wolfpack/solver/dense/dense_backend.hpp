// wolfpack/solver/dense/dense_backend.hpp — a back-end of the Problem without Ceres: Levenberg–
// Marquardt on the dense normal equations of the tree's active blocks, for small windows.
//
// What: DenseBackend fills a Problem's back-end slot as CeresBackend does (Problem<…, DenseBackend>;
// the Problem's code does not change). Each solve() linearizes every factor of the tree at its
// blocks' values — the factors' analytic Jacobians, whitened, a robust loss as the IRLS weight √ρ′
// (the linearization marginalization uses, problem/marginalization.hpp) — and every active block's
// prior, forms H = Σ JᵀJ and g = Σ Jᵀr over the tangents of the non-fixed blocks, and iterates
// Levenberg–Marquardt as Ceres' trust region does: (H + diag(H)/radius) δ = −g, the same gain ratio,
// radius update and three convergence tests, so the two back-ends stop at the same optimum. The
// blocks step in place by ⊞: there is no mirror, the tree's values are the solver's, and its change
// log is drained at each solve. covariance() inverts the H of the solution (one block, or several
// with their cross terms).
//
// Why: a window of a few hundred tangent dimensions solves faster by one dense Cholesky than
// through Ceres' fixed cost per Solve (backends_bench), and a Problem built with it compiles and
// links without Ceres.
//
// Minimal use (Dense = Problem<Space2d, Sensor<…>…, SlidingWindow, DenseBackend>):
//   Dense est(params);
//   feed(est);  // the data, through est.process<"name">(t, data)
//   const SolveReport r = est.solve();
//   Eigen::MatrixXd P;  // the joint covariance of `blocks` (tree::BlockRef), cross terms included
//   const bool have_P = est.backend().covariance(est.tree(), blocks, P);
//
// Invariants: a solve that fails (a factor refuses or is not finite at the start, H cannot be
// factored at any damping) leaves every block at its value before the solve; a rejected step is
// undone before the next.
//
// WARNING
//  * O(n³) per iteration in the tangent dimension n: pose graphs and maps belong to CeresBackend.
//  * No solver thread: Problem::startSolve()/poll() do not exist with it (a compile error).
//  * Robust losses are IRLS weights, not Ceres' second-order correction: with an outlier inside a
//    loss's curved part the two back-ends may stop a little apart.
#pragma once

#include <wolfpack/factor/prior_factor.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/problem/marginalization.hpp>
#include <wolfpack/solver/solve_report.hpp>
#include <wolfpack/tree/nodes.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace wolfpack {
namespace dense_backend {

/// The solver's options; their names and meaning are CeresBackend's (solver/ceres/backend_params.hpp).
struct Params {
  int max_iterations = 20;
  double function_tolerance = 1e-8;   // stop when a step changes the cost by less than this, relatively
  double gradient_tolerance = 1e-10;  // stop when max |g| is below this
  double parameter_tolerance = 1e-8;  // stop when |δ| < this · (|x| + this)
  double initial_trust_region_radius = 1e4;
};

namespace detail {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The lower Cholesky factor of a symmetric positive definite A, in place, by rows within A's
// envelope: row i of L starts where row i of A does (first[i], its first non-zero), so a motion
// chain ordered by time (banded) costs O(n·b²) and a few dense last rows (calibration, landmarks:
// an arrow) O(n²) each; no fill outside the envelope. Rows are contiguous (row-major). False when
// a pivot is not positive.
inline bool choleskyInPlace(RowMatrix& A, std::vector<Eigen::Index>& first) {
  const Eigen::Index n = A.rows();
  first.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Index f = 0;
    while (f < i && A(i, f) == 0.0) ++f;
    first[static_cast<std::size_t>(i)] = f;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index fi = first[static_cast<std::size_t>(i)];
    for (Eigen::Index j = fi; j <= i; ++j) {
      const Eigen::Index s = std::max(fi, first[static_cast<std::size_t>(j)]);
      const double v = A(i, j) - A.row(i).segment(s, j - s).dot(A.row(j).segment(s, j - s));
      if (j < i) {
        A(i, j) = v / A(j, j);
      } else {
        if (!(v > 0.0) || !std::isfinite(v)) return false;
        A(i, i) = std::sqrt(v);
      }
    }
  }
  return true;
}
// B ← A⁻¹ B for A = L Lᵀ (L and its envelope from choleskyInPlace).
template <class Rhs>
void choleskySolveInPlace(const RowMatrix& L, const std::vector<Eigen::Index>& first, Rhs& B) {
  const Eigen::Index n = L.rows();
  for (Eigen::Index i = 0; i < n; ++i) {  // L Y = B
    const Eigen::Index f = first[static_cast<std::size_t>(i)];
    for (Eigen::Index k = f; k < i; ++k) B.row(i) -= L(i, k) * B.row(k);
    B.row(i) /= L(i, i);
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {  // Lᵀ X = Y, by the rows of L
    B.row(i) /= L(i, i);
    const Eigen::Index f = first[static_cast<std::size_t>(i)];
    for (Eigen::Index k = f; k < i; ++k) B.row(k) -= L(i, k) * B.row(i);
  }
}

// The normal equations at one point: ½ Σ ρ(‖r‖²) and H, g over the columns.
struct Normal {
  RowMatrix H;  // its lower triangle
  Eigen::VectorXd g;
  double cost = 0;
  std::size_t residuals = 0;  // terms: factors and block priors
  void reset(Eigen::Index n) {
    H.setZero(n, n);
    g.setZero(n);
    cost = 0;
    residuals = 0;
  }
  // A term whose place p sits at column column[p] (−1: a fixed block, a constant). Only H's lower
  // triangle is formed (and read: choleskyInPlace): half the products.
  void add(const wolfpack::detail::LinearTerm& t, std::span<const int> column, std::span<const int> tangent) {
    for (std::size_t p = 0; p < column.size(); ++p) {
      if (column[p] < 0) continue;
      g.segment(column[p], tangent[p]).noalias() += t.J[p].transpose().lazyProduct(t.r);
      for (std::size_t q = 0; q < column.size(); ++q) {
        if (column[q] < 0 || column[q] > column[p]) continue;
        H.block(column[p], column[q], tangent[p], tangent[q]).noalias() += t.J[p].transpose().lazyProduct(t.J[q]);
      }
    }
    ++residuals;  // residual blocks, as Ceres counts them
  }
};

/// Ceres' Levenberg–Marquardt (trust_region_minimizer.cc, levenberg_marquardt_strategy.cc) on a
/// model of the tree: linearize(Normal&) → bool at the current values, plus(δ), undo() of the last
/// plus, norm() of the values. `at` ends as the normal equations at the solution.
template <class Model>
SolveReport levenbergMarquardt(Model& model, const Params& p, Normal& at) {
  SolveReport report;
  const auto t0 = std::chrono::steady_clock::now();
  auto finish = [&](bool ok, const char* why) {
    report.solved = ok;
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report.brief = std::string("dense LM: ") + why + ", " + std::to_string(report.iterations) + " iterations, cost " +
                   std::to_string(report.initial_cost) + " -> " + std::to_string(report.final_cost);
    return report;
  };
  if (!model.linearize(at)) return finish(false, "a factor could not be evaluated at the start");
  report.residuals = at.residuals;
  report.initial_cost = report.final_cost = at.cost;
  if (at.residuals == 0) return finish(false, "no residual");
  const Eigen::Index n = at.g.size();
  if (n == 0) return finish(true, "every block is fixed");
  double radius = p.initial_trust_region_radius, decrease_factor = 2.0;
  Normal trial;
  RowMatrix A;
  std::vector<Eigen::Index> first;
  Eigen::VectorXd delta(n), A0(n);
  while (report.iterations < p.max_iterations) {
    if (at.g.lpNorm<Eigen::Infinity>() <= p.gradient_tolerance) return finish(true, "gradient tolerance reached");
    ++report.iterations;
    A = at.H;
    for (Eigen::Index i = 0; i < n; ++i) A0(i) = std::clamp(at.H(i, i), 1e-6, 1e32);  // Ceres' LM diagonal
    for (Eigen::Index i = 0; i < n; ++i) A(i, i) += A0(i) / radius;
    bool stepped = false;
    if (choleskyInPlace(A, first)) {
      delta = -at.g;
      choleskySolveInPlace(A, first, delta);
      // −(gᵀδ + ½ δᵀHδ), with (H + D/radius) δ = −g: no product with H (only its lower triangle is formed).
      double damping = 0;
      for (Eigen::Index i = 0; i < n; ++i) damping += (A0(i) / radius) * delta(i) * delta(i);
      const double model_decrease = -0.5 * at.g.dot(delta) + 0.5 * damping;
      if (delta.norm() <= p.parameter_tolerance * (model.norm() + p.parameter_tolerance))
        return finish(true, "parameter tolerance reached");
      model.plus(delta);
      if (model.linearize(trial) && model_decrease > 0) {
        const double change = at.cost - trial.cost, rho = change / model_decrease;
        if (rho > 1e-3) {  // a successful step
          const bool converged = std::abs(change) <= p.function_tolerance * at.cost;
          std::swap(at, trial);
          report.final_cost = at.cost;
          radius = std::min(1e16, radius / std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3)));
          decrease_factor = 2.0;
          stepped = true;
          if (converged) return finish(true, "function tolerance reached");
        }
      }
      if (!stepped) model.undo();
    }
    if (!stepped) {
      radius /= decrease_factor;
      decrease_factor *= 2.0;
      if (radius < 1e-32) return finish(false, "the trust region collapsed");
    }
  }
  return finish(true, "maximum iterations");
}

}  // namespace detail

template <class TreeT>
class Engine {
 public:
  using Params = dense_backend::Params;

  explicit Engine(const Params& p) : params_(p) {}
  const Params& params() const { return params_; }
  void setParams(const Params& p) { params_ = p; }

  /// Linearizes, iterates and leaves the estimate in the tree (see the top).
  SolveReport solve(TreeT& tree) {
    tree.clearEvents();  // nothing mirrors the tree: its values are this solver's
    collectBlocks(tree);
    Model model{*this, tree, {}, {}, {}};
    last_report_ = detail::levenbergMarquardt(model, params_, at_);
    last_report_.blocks = blocks_.size();
    if (!last_report_.solved && last_report_.residuals > 0) model.restoreStart();
    return last_report_;
  }

  const SolveReport& lastReport() const { return last_report_; }
  std::size_t numBlocks() const { return blocks_.size(); }

  /// The tangent covariance of one block of the last solve; false if it was not in it, is fixed,
  /// or H is singular (a direction no factor observes).
  bool covariance(TreeT& tree, tree::NodeRef owner, std::size_t key, Eigen::MatrixXd& out) {
    const tree::BlockRef b{owner, key};
    if (auto it = index_.find(tree.serialOf(owner, key)); it == index_.end() || blocks_[it->second].column < 0) return false;
    return covariance(tree, std::span<const tree::BlockRef>(&b, 1), out);
  }
  /// The joint tangent covariance of several blocks of the last solve, rows in the given order, cross
  /// terms included; a fixed block's rows and columns are zero. False if one was not in the solve
  /// (or appears twice) or H is singular; `out` is then untouched.
  bool covariance(TreeT& tree, std::span<const tree::BlockRef> blocks, Eigen::MatrixXd& out) {
    std::vector<std::size_t> which;
    for (const tree::BlockRef& b : blocks) {
      const auto it = index_.find(tree.serialOf(b.owner, b.key));
      if (it == index_.end() || std::find(which.begin(), which.end(), it->second) != which.end()) return false;
      which.push_back(it->second);
    }
    detail::RowMatrix L = at_.H;
    std::vector<Eigen::Index> first;
    if (L.rows() > 0 && !detail::choleskyInPlace(L, first)) return false;
    int rows = 0;
    for (std::size_t w : which) rows += blocks_[w].tangent;
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(L.rows(), rows);
    int r = 0;
    for (std::size_t w : which) {
      for (int i = 0; i < blocks_[w].tangent && blocks_[w].column >= 0; ++i) E(blocks_[w].column + i, r + i) = 1.0;
      r += blocks_[w].tangent;
    }
    if (L.rows() > 0) detail::choleskySolveInPlace(L, first, E);  // H⁻¹ E
    Eigen::MatrixXd P = Eigen::MatrixXd::Zero(rows, rows);
    r = 0;
    for (std::size_t w : which) {
      if (blocks_[w].column >= 0) P.middleRows(r, blocks_[w].tangent) = E.middleRows(blocks_[w].column, blocks_[w].tangent);
      r += blocks_[w].tangent;
    }
    for (int i = 0, c = 0; i < static_cast<int>(which.size()); c += blocks_[which[static_cast<std::size_t>(i)]].tangent, ++i)
      if (blocks_[which[static_cast<std::size_t>(i)]].column < 0) P.middleCols(c, blocks_[which[static_cast<std::size_t>(i)]].tangent).setZero();
    out = std::move(P);
    return true;
  }

 private:
  using PlusFn = void (*)(double* x, const double* delta);
  template <class G>
  static void plusOf(double* x, const double* delta) {
    const G y = lie::Map<const G>(x).plus(Eigen::Map<const typename G::Tangent>(delta));
    lie::Map<G> out(x);
    out = y;  // through a value: y was computed from x
  }

  static constexpr int kUnplaced = -2;
  struct Block {
    tree::NodeRef owner;
    std::size_t key = 0;
    int tangent = 0, ambient = 0;
    int column = -1;  // in H; −1: fixed
    double* data = nullptr;
    PlusFn plus = nullptr;
    bool has_prior = false;
    std::int64_t order = std::numeric_limits<std::int64_t>::max();  // its node's time [ns]; none: last
  };

  // The active blocks (those a factor uses) and their columns, from the factors' places.
  void collectBlocks(TreeT& tree) {
    blocks_.clear();
    index_.clear();
    int columns = 0;
    forEachFactor(tree, [&](const auto& n) {
      for (std::size_t p = 0; p < n.serial.size(); ++p) {
        if (index_.count(n.serial[p])) continue;
        Block b;
        b.owner = n.owner[p];
        b.key = n.key[p];
        bool fixed = true;
        tree.visitBlock(b.owner, b.key, [&](auto& block) {
          using G = typename std::remove_reference_t<decltype(block)>::Group;
          b.tangent = G::kTangentDim;
          b.ambient = G::kAmbientDim;
          b.data = block.data();
          b.plus = &plusOf<G>;
          b.has_prior = block.hasPrior();
          fixed = block.fixed();
        });
        b.column = fixed ? -1 : kUnplaced;
        tree.visitNode(b.owner, [&](const auto& node) {  // frames and captures by time; the rest last
          if constexpr (requires { node.t; }) b.order = node.t.ns();
        });
        index_.emplace(n.serial[p], blocks_.size());
        blocks_.push_back(b);
      }
    });
    // Columns in time order: a motion chain's H is then banded and its Cholesky stays in the band.
    std::vector<std::size_t> order(blocks_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return blocks_[a].order < blocks_[c].order; });
    for (std::size_t i : order)
      if (blocks_[i].column == kUnplaced) blocks_[i].column = columns, columns += blocks_[i].tangent;
    columns_ = columns;
    start_.clear();
    for (const Block& b : blocks_)
      if (b.column >= 0) start_.insert(start_.end(), b.data, b.data + b.ambient);
  }

  template <class Fn>
  static void forEachFactor(TreeT& tree, Fn&& fn) {
    meta::forEach<typename TreeT::FactorKinds>([&](auto kind) {
      using F = typename decltype(kind)::type;
      tree.template factors<F>().forEach([&](auto, auto& n) { fn(n); });
    });
  }

  // The tree seen by the LM loop.
  struct Model {
    Engine& e;
    TreeT& tree;
    std::vector<double> before;  // the non-fixed blocks' values before the last plus()
    std::vector<int> column, tangent;

    bool linearize(detail::Normal& out) {
      out.reset(e.columns_);
      wolfpack::detail::LinearTerm t;
      bool ok = true;
      forEachFactor(tree, [&](const auto& n) {
        if (!ok) return;
        double s = 0;
        if (!wolfpack::detail::linearizeFactor(n, t, &s)) {
          ok = false;
          return;
        }
        out.cost += 0.5 * wolfpack::detail::lossValue(n.loss, s);
        column.clear();
        tangent.clear();
        for (std::size_t p = 0; p < n.serial.size(); ++p) {
          const Block& b = e.blocks_[e.index_.at(n.serial[p])];
          column.push_back(b.column);
          tangent.push_back(b.tangent);
        }
        out.add(t, column, tangent);
      });
      if (!ok) return false;
      for (const Block& b : e.blocks_) {  // the blocks' priors: W (x ⊖ mean)
        if (!b.has_prior || b.column < 0) continue;
        tree.visitBlock(b.owner, b.key, [&](auto& block) {
          using G = typename std::remove_reference_t<decltype(block)>::Group;
          const auto prior = priorFactorOf(block);
          if (!prior) return;
          typename PriorFactor<G>::Residual r;
          typename PriorFactor<G>::template Jacobian<G> J;
          (*prior)(lie::Map<const G>(block.data()), r, &J);
          t.r = r;
          t.J.assign(1, Eigen::MatrixXd(J));
          out.cost += 0.5 * r.squaredNorm();
          const int c[1] = {b.column}, d[1] = {b.tangent};
          out.add(t, c, d);
        });
      }
      return std::isfinite(out.cost);
    }
    double norm() const {  // |x| over the non-fixed blocks' coefficients
      double s = 0;
      for (const Block& b : e.blocks_)
        if (b.column >= 0) s += Eigen::Map<const Eigen::VectorXd>(b.data, b.ambient).squaredNorm();
      return std::sqrt(s);
    }
    void plus(const Eigen::VectorXd& delta) {
      before.clear();
      for (const Block& b : e.blocks_) {
        if (b.column < 0) continue;
        before.insert(before.end(), b.data, b.data + b.ambient);
        b.plus(b.data, delta.data() + b.column);
      }
    }
    void undo() { restore(before); }
    void restoreStart() { restore(e.start_); }
    void restore(const std::vector<double>& values) {
      std::size_t i = 0;
      for (const Block& b : e.blocks_) {
        if (b.column < 0) continue;
        std::copy(values.begin() + static_cast<std::ptrdiff_t>(i), values.begin() + static_cast<std::ptrdiff_t>(i + b.ambient), b.data);
        i += static_cast<std::size_t>(b.ambient);
      }
    }
  };

  Params params_;
  std::vector<Block> blocks_;
  std::unordered_map<std::uint64_t, std::size_t> index_;  // block serial → blocks_
  std::vector<double> start_;                             // the non-fixed blocks' values at the solve's start
  detail::Normal at_;                                     // the normal equations at the solution
  Eigen::Index columns_ = 0;                              // Σ tangent of the non-fixed blocks
  SolveReport last_report_;
};

}  // namespace dense_backend

/// The Problem's back-end slot for the dense solver.
struct DenseBackend {
  static constexpr bool kIsBackend = true;
  using Params = dense_backend::Params;
  template <class TreeT>
  using Engine = dense_backend::Engine<TreeT>;
};

}  // namespace wolfpack
