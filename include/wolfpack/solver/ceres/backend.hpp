// wolfpack/solver/ceres/backend.hpp — the Ceres back-end of a Problem: an incremental mirror of
// the tree's active blocks and factors, solved synchronously or on its own thread.
//
// What: CeresBackend is the Problem's back-end slot; its Engine<Tree> keeps one ceres::Problem in
// step with the tree by draining the tree's change log (tree.hpp Event) at each solve: blocks and
// factors are added and removed one by one (enable_fast_removal), never rebuilt. Engine<Tree> is
// only the tree-typed half (events -> Ops, results -> blocks); the solver side is EngineCore
// (engine_core.hpp), compiled once into the wolfpack::ceres library. Each block gets
// the LieManifold of its group (one shared instance per group; none for Rn), a fixed block is
// constant, a block's prior becomes a residual W(x ⊖ mean). Factors become CostFunctionOf<F>
// (cost_function.hpp) with the loss the tree gives them (Huber, Cauchy, SoftLOne, Arctan, Tukey).
// The solver works on its own copy of the values (the mirror): solve() writes the estimate back;
// with Params::threaded, startSolve() hands the changes to the solver thread and returns, the
// processors keep processing, and poll() writes the estimate back once a solve finished.
// Defaults: sparse normal Cholesky on SuiteSparse, Levenberg–Marquardt.
//
// Minimal use:
//   using Estimator = Problem<Space2d, Sensor<…>…, CeresBackend>;
//   SolveReport r = est.solve();            // synchronous
//   est.startSolve(); … est.poll();         // threaded (Params::threaded = true)
//   Eigen::MatrixXd P; est.backend().covariance(est.tree(), owner, key, P);
//   std::vector<tree::BlockRef> blocks{{frame, 0}, {landmark, 0}};     // joint, with cross terms
//   est.backend().covariance(est.tree(), blocks, P);
//
// Invariants: the mirror holds exactly the tree's active blocks and its factors after each drain;
// the solver thread touches only the mirror and its queues (guarded by one mutex); results reach a
// tree block only while that block keeps the serial it was solved under.
//
// WARNING
//  * The estimate written back is that of the changes drained at startSolve(): blocks made later
//    keep their initial guess until the next solve.
//  * covariance() waits for a running or requested solve (it reads the solver's own problem).
//  * Without Params::threaded, startSolve() solves at once (there is no thread to hand it to) and
//    poll() writes the estimate back.
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/factor/prior_factor.hpp>
#include <wolfpack/solver/ceres/backend_params.hpp>
#include <wolfpack/solver/ceres/cost_function.hpp>
#include <wolfpack/solver/ceres/engine_core.hpp>
#include <wolfpack/solver/ceres/marginal_prior_cost.hpp>
#include <wolfpack/solver/ceres/manifold.hpp>
#include <wolfpack/tree/tree.hpp>

#include <Eigen/Core>

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace wolfpack {
namespace ceres_backend {

template <class TreeT>
class Engine {
 public:
  using Params = BackendParams;

  explicit Engine(const Params& p) : core_(p) {}

  const Params& params() const { return core_.params(); }
  /// The options of the next solves (EngineCore::setParams: not `threaded`, not during a solve).
  void setParams(const Params& p) { core_.setParams(p); }

  /// Drains the tree's change log into the solver's queue (main thread).
  void update(TreeT& tree) { core_.enqueue(translate(tree)); }

  /// Synchronous: update, solve, write back.
  SolveReport solve(TreeT& tree) {
    update(tree);
    SolveResults results;
    if (params().threaded) {
      core_.requestSolve();
      results = core_.waitResults();
    } else {
      results = core_.solveQueued();
    }
    writeBack(tree, results);
    last_report_ = results.report;
    return last_report_;
  }

  /// Threaded: hand the changes to the solver thread and return.
  void startSolve(TreeT& tree) {
    update(tree);
    core_.requestSolve();
  }

  /// Writes back a finished solve's estimate; false if none finished since the last poll.
  bool poll(TreeT& tree) {
    SolveResults results;
    if (!core_.takeResults(results)) return false;
    writeBack(tree, results);
    last_report_ = results.report;
    return true;
  }

  bool busy() const { return core_.busy(); }
  const SolveReport& lastReport() const { return last_report_; }
  std::size_t numBlocks() const { return live_.size(); }
  std::size_t numFactors() const { return factors_sent_.size(); }

  /// The tangent covariance of one active block (after a solve); false if it is not in the solver
  /// or Ceres cannot compute it (rank deficient).
  bool covariance(TreeT& tree, tree::NodeRef owner, std::size_t key, Eigen::MatrixXd& out) {
    return core_.covariance(tree.serialOf(owner, key), out);
  }
  /// The joint tangent covariance of several active blocks — a frame's P and O, a landmark, the
  /// calibration — with their cross terms, rows in the given order; a fixed block's rows and columns
  /// are zero. False if one is not in the solver (or appears twice) or Ceres cannot compute it.
  bool covariance(TreeT& tree, std::span<const tree::BlockRef> blocks, Eigen::MatrixXd& out) {
    std::vector<std::uint64_t> serials;
    serials.reserve(blocks.size());
    for (const tree::BlockRef& b : blocks) serials.push_back(tree.serialOf(b.owner, b.key));
    return core_.jointCovariance(serials, out);
  }

 private:
  template <class G>
  static ::ceres::Manifold* manifoldOf() {
    if constexpr (G::kAmbientDim == G::kTangentDim && requires { G::kDim; }) {
      return nullptr;  // Rn: Euclidean
    } else {
      static LieManifold<G> m;
      return &m;
    }
  }

  template <class Block>
  static std::unique_ptr<::ceres::CostFunction> priorCost(const Block& b) {
    using G = typename Block::Group;
    // setPrior refused any Σ that sqrtInformation would refuse (factor/prior_factor.hpp).
    const auto f = priorFactorOf(b);
    assert((f || !b.hasPrior()) && "a block's prior covariance passed setPrior's checks");
    if (!f) return nullptr;
    return std::make_unique<CostFunction<PriorFactor<G>, G>>(*f);
  }

  // The tree's events since the last drain, as solver operations (main thread).
  std::vector<Op> translate(TreeT& tree) {
    using Type = tree::Event::Type;
    const std::vector<tree::Event> events = tree.takeEvents();
    std::unordered_set<std::uint64_t> removed_blocks;
    std::unordered_set<tree::NodeRef, RefHash> removed_factors;
    for (const auto& e : events) {
      if (e.type == Type::kBlockRemoved) removed_blocks.insert(e.serial);
      if (e.type == Type::kFactorRemoved) removed_factors.insert(e.node);
    }
    std::vector<Op> out;
    // 1. factors out, 2. blocks out, 3. blocks in and block changes, 4. factors in.
    for (const auto& e : events) {
      if (e.type != Type::kFactorRemoved || !factors_sent_.erase(e.node)) continue;
      Op op(Op::Kind::kRemoveFactor);
      op.factor = e.node;
      out.push_back(std::move(op));
    }
    for (const auto& e : events) {
      if (e.type != Type::kBlockRemoved || !live_.erase(e.serial)) continue;
      Op op(Op::Kind::kRemoveBlock);
      op.serial = e.serial;
      out.push_back(std::move(op));
    }
    for (const auto& e : events) {
      if (e.type == Type::kBlockAdded) {
        if (removed_blocks.count(e.serial)) continue;  // added and gone again since the last drain
        tree.visitBlock(e.node, e.key, [&](auto& b) {
          using G = typename std::remove_reference_t<decltype(b)>::Group;
          Op op(Op::Kind::kAddBlock);
          op.serial = e.serial;
          op.values.assign(b.data(), b.data() + G::kAmbientDim);
          op.fixed = b.fixed();
          op.manifold = manifoldOf<G>();
          op.cost = priorCost(b);
          out.push_back(std::move(op));
        });
        live_[e.serial] = {e.node, e.key};
      } else if (e.type == Type::kBlockFixed || e.type == Type::kBlockPrior || e.type == Type::kBlockValue) {
        if (!live_.count(e.serial) || removed_blocks.count(e.serial)) continue;
        tree.visitBlock(e.node, e.key, [&](auto& b) {
          using G = typename std::remove_reference_t<decltype(b)>::Group;
          Op op(e.type == Type::kBlockFixed ? Op::Kind::kSetFixed : e.type == Type::kBlockPrior ? Op::Kind::kSetPrior : Op::Kind::kSetValue);
          op.serial = e.serial;
          op.fixed = b.fixed();
          if (op.kind == Op::Kind::kSetPrior) op.cost = priorCost(b);
          if (op.kind == Op::Kind::kSetValue) op.values.assign(b.data(), b.data() + G::kAmbientDim);
          out.push_back(std::move(op));
        });
      }
    }
    for (const auto& e : events) {
      if (e.type != Type::kFactorAdded || removed_factors.count(e.node)) continue;
      tree.visitFactor(e.node, [&](auto& n) {
        using F = std::remove_cvref_t<decltype(n.factor)>;
        Op op(Op::Kind::kAddFactor);
        op.factor = e.node;
        if constexpr (requires { F::kRunTimePlaces; }) {  // the marginalization prior: sizes at run time
          std::vector<MarginalPriorCost::MinusJacobianFn> M;
          for (std::size_t p = 0; p < n.owner.size(); ++p)
            tree.visitBlock(n.owner[p], n.key[p], [&](auto& b) {
              M.push_back(&MarginalPriorCost::minusJacobianOf<typename std::remove_reference_t<decltype(b)>::Group>);
            });
          op.cost = std::make_unique<MarginalPriorCost>(n.factor, std::move(M));
        } else {
          op.cost = std::make_unique<CostFunctionOf<F>>(n.factor);
        }
        op.blocks.assign(n.serial.begin(), n.serial.end());
        op.loss = n.loss;
        out.push_back(std::move(op));
        factors_sent_.insert(e.node);
      });
    }
    return out;
  }

  // Copies the solver's values into the tree blocks that still carry the serial they were solved under.
  void writeBack(TreeT& tree, const SolveResults& r) {
    for (const auto& solved : r.values) {  // not a structured binding: clang 14 cannot capture one
      const std::uint64_t serial = solved.first;
      const auto& values = solved.second;
      auto it = live_.find(serial);
      if (it == live_.end()) continue;
      const auto [owner, key] = it->second;
      if (tree.serialOf(owner, key) != serial) continue;
      tree.visitBlock(owner, key, [&](auto& b) { std::copy(values.begin(), values.end(), b.data()); });
    }
  }

  EngineCore core_;                                                                   // the solver side
  std::unordered_map<std::uint64_t, std::pair<tree::NodeRef, std::uint16_t>> live_;  // tree side
  std::unordered_set<tree::NodeRef, RefHash> factors_sent_;                           // tree side
  SolveReport last_report_;
};

}  // namespace ceres_backend

/// The Problem's back-end slot for Ceres.
struct CeresBackend {
  static constexpr bool kIsBackend = true;
  using Params = ceres_backend::BackendParams;
  template <class TreeT>
  using Engine = ceres_backend::Engine<TreeT>;
};

}  // namespace wolfpack
