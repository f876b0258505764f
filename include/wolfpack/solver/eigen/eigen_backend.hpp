// wolfpack/solver/eigen/eigen_backend.hpp — a back-end of the Problem without Ceres: Levenberg–
// Marquardt on the normal equations of the tree's active blocks, for sliding windows.
//
// What: EigenBackend fills a Problem's back-end slot as CeresBackend does (Problem<…, EigenBackend>;
// the Problem's code does not change). Each solve() linearizes every factor of the tree at its
// blocks' values — the factors' analytic Jacobians, whitened, a robust loss as the IRLS weight √ρ′
// (the linearization marginalization uses, problem/marginalization.hpp) — and every active block's
// prior, forms H = Σ JᵀJ and g = Σ Jᵀr over the tangents of the non-fixed blocks (columns in time
// order, H stored and factored within its envelope: a motion chain is a band), and iterates
// Levenberg–Marquardt as Ceres' trust region does: (H + diag(H)/radius) δ = −g, the same gain ratio,
// radius update and three convergence tests, so the two back-ends stop at the same optimum. The
// blocks step in place by ⊞: there is no mirror, the tree's values are the solver's, and its change
// log is drained at each solve. covariance() inverts the H of the solution (one block, or several
// with their cross terms).
//
// Why: a sliding window is a band in time, which a Cholesky within the envelope solves without
// Ceres' fixed cost per Solve (imu_gnss on EuRoC: 1.9× faster at 10 and at 60 keyframes), and a
// Problem built with it compiles and links without Ceres.
//
// Minimal use (OnEigen = Problem<Space2d, Sensor<…>…, SlidingWindow, EigenBackend>):
//   OnEigen est(params);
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
//  * No fill-reducing ordering: a structure that is not a chain in time (a pose graph with loops, a
//    map seen from everywhere) fills H's envelope, O(n³) at worst: those belong to CeresBackend.
//  * No solver thread: Problem::startSolve()/poll() do not exist with it (a compile error).
//  * Robust losses are IRLS weights, not Ceres' second-order correction: with an outlier inside a
//    loss's curved part the two back-ends may stop a little apart.
#pragma once

#include <wolfpack/lie/map.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/problem/marginalization.hpp>
#include <wolfpack/solver/solve_report.hpp>
#include <wolfpack/solver/solver_options.hpp>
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
namespace eigen_backend {

/// The solver's options: the trust-region ones every back-end shares (solver/solver_options.hpp),
/// named and meant as CeresBackend's; a type of its own so that its JSON reader is found by ADL here.
struct Params : solver::TrustRegionOptions {};

namespace detail {

// The lower triangle of a symmetric matrix within its envelope ("skyline"), by rows: row i holds
// columns first[i]..i, contiguous. The envelope is the factors' structure (Engine::collectBlocks);
// its Cholesky factor has the same one (no fill outside it), so a motion chain ordered by time
// (banded, bandwidth b) costs O(n·b²) and a few dense last rows (calibration, landmarks: an arrow)
// O(n²) each, in storage and time.
struct Skyline {
  std::vector<Eigen::Index> first;  // per row: its first stored column
  std::vector<std::size_t> start;   // per row: where it starts in v
  std::vector<double> v;
  Eigen::Index size() const { return static_cast<Eigen::Index>(first.size()); }
  /// The envelope from each row's first column; every value zero.
  void shape(std::vector<Eigen::Index> first_column) {
    first = std::move(first_column);
    start.resize(first.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < first.size(); ++i) start[i] = n, n += i - static_cast<std::size_t>(first[i]) + 1;
    v.assign(n, 0.0);
  }
  double* row(Eigen::Index i) { return v.data() + start[static_cast<std::size_t>(i)]; }  // at column first[i]
  const double* row(Eigen::Index i) const { return v.data() + start[static_cast<std::size_t>(i)]; }
  Eigen::Index firstOf(Eigen::Index i) const { return first[static_cast<std::size_t>(i)]; }
  double& operator()(Eigen::Index i, Eigen::Index j) { return row(i)[j - firstOf(i)]; }  // first[i] ≤ j ≤ i
  double operator()(Eigen::Index i, Eigen::Index j) const { return row(i)[j - firstOf(i)]; }
};

// L with L Lᵀ = A, in place, by rows within A's envelope. False when a pivot is not positive.
inline bool choleskyInPlace(Skyline& A) {
  using Seg = Eigen::Map<const Eigen::VectorXd>;
  for (Eigen::Index i = 0; i < A.size(); ++i) {
    const Eigen::Index fi = A.firstOf(i);
    double* Li = A.row(i);
    for (Eigen::Index j = fi; j <= i; ++j) {
      const Eigen::Index fj = A.firstOf(j), s = std::max(fi, fj);
      const double* Lj = A.row(j);
      const double v = Li[j - fi] - Seg(Li + (s - fi), j - s).dot(Seg(Lj + (s - fj), j - s));
      if (j < i) {
        Li[j - fi] = v / Lj[j - fj];
      } else {
        if (!(v > 0.0) || !std::isfinite(v)) return false;
        Li[i - fi] = std::sqrt(v);
      }
    }
  }
  return true;
}
// B ← A⁻¹ B for A = L Lᵀ (L from choleskyInPlace).
template <class Rhs>
void choleskySolveInPlace(const Skyline& L, Rhs& B) {
  const Eigen::Index n = L.size();
  for (Eigen::Index i = 0; i < n; ++i) {  // L Y = B
    const double* Li = L.row(i);
    const Eigen::Index f = L.firstOf(i);
    for (Eigen::Index k = f; k < i; ++k) B.row(i) -= Li[k - f] * B.row(k);
    B.row(i) /= Li[i - f];
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {  // Lᵀ X = Y, by the rows of L
    const double* Li = L.row(i);
    const Eigen::Index f = L.firstOf(i);
    B.row(i) /= Li[i - f];
    for (Eigen::Index k = f; k < i; ++k) B.row(k) -= Li[k - f] * B.row(i);
  }
}

// The normal equations at one point: ½ Σ ρ(‖r‖²) and H, g over the columns.
struct Normal {
  Skyline H;  // its lower triangle, within the factors' envelope
  Eigen::VectorXd g;
  double cost = 0;
  std::size_t residuals = 0;  // terms: factors and block priors
  void reset(const Skyline& shape) {
    if (H.first != shape.first) H = shape;
    std::fill(H.v.begin(), H.v.end(), 0.0);
    g.setZero(shape.size());
    cost = 0;
    residuals = 0;
  }
  // A term whose place p sits at column column[p] (−1: a fixed block, a constant): JₚᵀJ_q into the
  // lower triangle only (half the products), a diagonal block's lower half.
  void add(const wolfpack::detail::LinearTerm& t, std::span<const int> column, std::span<const int> tangent) {
    for (std::size_t p = 0; p < column.size(); ++p) {
      if (column[p] < 0) continue;
      g.segment(column[p], tangent[p]).noalias() += t.J[p].transpose().lazyProduct(t.r);
      for (std::size_t q = 0; q < column.size(); ++q) {
        if (column[q] < 0 || column[q] > column[p]) continue;
        for (int a = 0; a < tangent[p]; ++a) {
          const Eigen::Index i = column[p] + a;
          const int cols = column[q] == column[p] ? a + 1 : tangent[q];
          Eigen::Map<Eigen::RowVectorXd>(&H(i, column[q]), cols).noalias() +=
              t.J[p].col(a).transpose().lazyProduct(t.J[q].leftCols(cols));
        }
      }
    }
    ++residuals;  // residual blocks, as Ceres counts them
  }
  double diagonal(Eigen::Index i) const { return H(i, i); }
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
    report.brief = std::string("Eigen LM: ") + why + ", " + std::to_string(report.iterations) + " iterations, cost " +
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
  Skyline A;
  Eigen::VectorXd delta(n), A0(n);
  while (report.iterations < p.max_iterations) {
    if (at.g.lpNorm<Eigen::Infinity>() <= p.gradient_tolerance) return finish(true, "gradient tolerance reached");
    ++report.iterations;
    A = at.H;
    for (Eigen::Index i = 0; i < n; ++i) A0(i) = std::clamp(at.diagonal(i), 1e-6, 1e32);  // Ceres' LM diagonal
    for (Eigen::Index i = 0; i < n; ++i) A(i, i) += A0(i) / radius;
    bool stepped = false;
    if (choleskyInPlace(A)) {
      delta = -at.g;
      choleskySolveInPlace(A, delta);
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
  using Params = eigen_backend::Params;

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
    detail::Skyline L = at_.H;
    if (L.size() > 0 && !detail::choleskyInPlace(L)) return false;
    int rows = 0;
    for (std::size_t w : which) rows += blocks_[w].tangent;
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(L.size(), rows);
    int r = 0;
    for (std::size_t w : which) {
      for (int i = 0; i < blocks_[w].tangent && blocks_[w].column >= 0; ++i) E(blocks_[w].column + i, r + i) = 1.0;
      r += blocks_[w].tangent;
    }
    if (L.size() > 0) detail::choleskySolveInPlace(L, E);  // H⁻¹ E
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
    std::uint64_t serial = 0;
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
        b.serial = n.serial[p];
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
    // H's envelope: each row of a block starts at the leftmost column of a block it shares a factor with.
    std::vector<Eigen::Index> first(static_cast<std::size_t>(columns));
    for (Eigen::Index i = 0; i < columns; ++i) first[static_cast<std::size_t>(i)] = i;
    forEachFactor(tree, [&](const auto& n) {
      int leftmost = columns;
      for (std::size_t p = 0; p < n.serial.size(); ++p)
        if (const int c = blocks_[index_.at(n.serial[p])].column; c >= 0) leftmost = std::min(leftmost, c);
      for (std::size_t p = 0; p < n.serial.size(); ++p) {
        const Block& b = blocks_[index_.at(n.serial[p])];
        for (int a = 0; b.column >= 0 && a < b.tangent; ++a) {
          Eigen::Index& f = first[static_cast<std::size_t>(b.column + a)];
          f = std::min<Eigen::Index>(f, leftmost);
        }
      }
    });
    shape_.shape(std::move(first));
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
      out.reset(e.shape_);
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
          if (!wolfpack::detail::linearizePrior(block, b.serial, t)) return;
          out.cost += 0.5 * t.r.squaredNorm();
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
  detail::Skyline shape_;                                 // H's envelope, from the factors' places
  SolveReport last_report_;
};

}  // namespace eigen_backend

/// The Problem's back-end slot on Eigen alone.
struct EigenBackend {
  static constexpr bool kIsBackend = true;
  using Params = eigen_backend::Params;
  template <class TreeT>
  using Engine = eigen_backend::Engine<TreeT>;
};

}  // namespace wolfpack
