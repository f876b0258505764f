// wolfpack/solver/ceres/backend.hpp — the Ceres back-end of a Problem: an incremental mirror of
// the tree's active blocks and factors, solved synchronously or on its own thread.
//
// What: CeresBackend is the Problem's back-end slot; its Engine<Tree> keeps one ceres::Problem in
// step with the tree by draining the tree's change log (tree.hpp Event) at each solve: blocks and
// factors are added and removed one by one (enable_fast_removal), never rebuilt. Each block gets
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
//
// Invariants: the mirror holds exactly the tree's active blocks and its factors after each drain;
// the solver thread touches only the mirror and its queues (guarded by one mutex); results reach a
// tree block only while that block keeps the serial it was solved under.
//
// WARNING
//  * The estimate written back is that of the changes drained at startSolve(): blocks made later
//    keep their initial guess until the next solve.
//  * covariance() waits for a running or requested solve (it reads the solver's own problem).
#pragma once

#include <wolfpack/solver/ceres/backend_params.hpp>
#include <wolfpack/solver/ceres/cost_function.hpp>
#include <wolfpack/solver/ceres/manifold.hpp>
#include <wolfpack/tree/tree.hpp>

#include <ceres/ceres.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace wolfpack {

/// What one solve did.
struct SolveReport {
  bool solved = false;  // false: nothing to solve (no residual) or the solver failed
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;
  double seconds = 0;       // wall time of ceres::Solve
  std::size_t blocks = 0, residuals = 0;
  std::string brief;        // ceres::Solver::Summary::BriefReport()
};

namespace ceres_backend {

/// A block's prior as a TangentFactor: r = W (x ⊖ mean), J = W · J_(x⊖mean)_x.
template <class G>
struct PriorFactor : FactorTypes<G::kTangentDim, G> {
  using Base = FactorTypes<G::kTangentDim, G>;
  G mean;
  Eigen::Matrix<double, G::kTangentDim, G::kTangentDim> sqrt_info;
  bool operator()(const lie::Map<const G>& x, typename Base::Residual& r, typename Base::template Jacobian<G>* J) const {
    typename G::Jacobian J_d_x;
    const typename G::Tangent d = x.minus(mean, J ? &J_d_x : nullptr);
    r = sqrt_info * d;
    if (J) *J = sqrt_info * J_d_x;
    return true;
  }
};

inline std::size_t refHash(const tree::NodeRef& r) {
  return (std::size_t(r.index) << 20) ^ (std::size_t(r.generation) << 4) ^ std::size_t(r.type) ^
         (std::size_t(r.kind) << 60);
}
struct RefHash {
  std::size_t operator()(const tree::NodeRef& r) const { return refHash(r); }
};

inline ::ceres::LossFunction* makeLoss(const tree::Loss& l) {
  switch (l.kind) {
    case tree::Loss::Kind::kNone: return nullptr;
    case tree::Loss::Kind::kHuber: return new ::ceres::HuberLoss(l.scale);
    case tree::Loss::Kind::kCauchy: return new ::ceres::CauchyLoss(l.scale);
    case tree::Loss::Kind::kSoftLOne: return new ::ceres::SoftLOneLoss(l.scale);
    case tree::Loss::Kind::kArctan: return new ::ceres::ArctanLoss(l.scale);
    case tree::Loss::Kind::kTukey: return new ::ceres::TukeyLoss(l.scale);
  }
  return nullptr;
}

template <class TreeT>
class Engine {
 public:
  using Params = BackendParams;

  explicit Engine(const Params& p) : params_(p), problem_(problemOptions()) {
    if (params_.threaded) worker_ = std::thread([this] { run(); });
  }
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;
  ~Engine() {
    if (worker_.joinable()) {
      {
        std::lock_guard lock(mutex_);
        stop_ = true;
      }
      wake_.notify_all();
      worker_.join();
    }
  }

  const Params& params() const { return params_; }

  /// Drains the tree's change log into the solver's queue (main thread).
  void update(TreeT& tree) {
    std::vector<Op> ops = translate(tree);
    std::lock_guard lock(mutex_);
    for (auto& op : ops) inbox_.push_back(std::move(op));
  }

  /// Synchronous: update, solve, write back.
  SolveReport solve(TreeT& tree) {
    if (params_.threaded) {
      startSolve(tree);
      std::unique_lock lock(mutex_);
      done_.wait(lock, [&] { return results_ready_; });
      lock.unlock();
      poll(tree);
      return last_report_;
    }
    update(tree);
    std::vector<Op> ops;
    {
      std::lock_guard lock(mutex_);
      ops.swap(inbox_);
    }
    Results results = applyAndSolve(std::move(ops));
    writeBack(tree, results);
    last_report_ = results.report;
    return last_report_;
  }

  /// Threaded: hand the changes to the solver thread and return.
  void startSolve(TreeT& tree) {
    update(tree);
    {
      std::lock_guard lock(mutex_);
      requested_ = true;
    }
    wake_.notify_all();
  }

  /// Threaded: writes back a finished solve's estimate; false if none finished since the last poll.
  bool poll(TreeT& tree) {
    Results results;
    {
      std::lock_guard lock(mutex_);
      if (!results_ready_) return false;
      results = std::move(results_);
      results_ready_ = false;
    }
    writeBack(tree, results);
    last_report_ = results.report;
    return true;
  }

  bool busy() const {
    std::lock_guard lock(mutex_);
    return requested_ || solving_;
  }
  const SolveReport& lastReport() const { return last_report_; }
  std::size_t numBlocks() const { return live_.size(); }
  std::size_t numFactors() const { return factors_sent_.size(); }

  /// The tangent covariance of one active block (after a solve); false if it is not in the solver
  /// or Ceres cannot compute it (rank deficient).
  bool covariance(TreeT& tree, tree::NodeRef owner, std::size_t key, Eigen::MatrixXd& out) {
    const std::uint64_t s = tree.serialOf(owner, key);
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return !solving_ && !requested_; });  // the latest changes are in the mirror
    auto it = mirror_.find(s);
    if (s == 0 || it == mirror_.end() || problem_.IsParameterBlockConstant(it->second.values.data())) return false;
    ::ceres::Covariance::Options opt;
    ::ceres::Covariance cov(opt);
    double* x = it->second.values.data();
    std::vector<std::pair<const double*, const double*>> pairs{{x, x}};
    if (!cov.Compute(pairs, &problem_)) return false;
    const int n = problem_.ParameterBlockTangentSize(x);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(n, n);
    if (!cov.GetCovarianceBlockInTangentSpace(x, x, m.data())) return false;
    out = m;
    return true;
  }

 private:
  struct Op {
    enum class Kind : std::uint8_t { kAddBlock, kRemoveBlock, kSetFixed, kSetPrior, kSetValue, kAddFactor, kRemoveFactor };
    explicit Op(Kind k) : kind(k) {}
    Kind kind;
    std::uint64_t serial = 0;
    std::vector<double> values;
    bool fixed = false;
    ::ceres::Manifold* manifold = nullptr;
    std::unique_ptr<::ceres::CostFunction> cost;  // the factor's, or the block's prior (null: none)
    tree::NodeRef factor;
    std::vector<std::uint64_t> blocks;
    tree::Loss loss;
  };
  struct MirrorBlock {
    std::vector<double> values;
    ::ceres::ResidualBlockId prior = nullptr;
  };
  struct Results {
    std::vector<std::pair<std::uint64_t, std::vector<double>>> values;
    SolveReport report;
  };

  static ::ceres::Problem::Options problemOptions() {
    ::ceres::Problem::Options o;
    o.enable_fast_removal = true;
    o.manifold_ownership = ::ceres::DO_NOT_TAKE_OWNERSHIP;  // one shared manifold per group
    return o;
  }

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
    if (!b.hasPrior()) return nullptr;
    PriorFactor<G> f;
    f.mean = b.prior()->mean;
    const Eigen::Matrix<double, G::kTangentDim, G::kTangentDim> info = b.prior()->covariance.inverse();
    f.sqrt_info = info.llt().matrixU();
    return std::make_unique<CostFunction<PriorFactor<G>, G>>(f);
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
        op.cost = std::make_unique<CostFunctionOf<F>>(n.factor);
        op.blocks.assign(n.serial.begin(), n.serial.end());
        op.loss = n.loss;
        out.push_back(std::move(op));
        factors_sent_.insert(e.node);
      });
    }
    return out;
  }

  // Applies the operations to the mirror and solves (main thread in sync mode, else the solver thread).
  Results applyAndSolve(std::vector<Op> ops) {
    for (Op& op : ops) apply(op);
    Results r;
    r.report.blocks = mirror_.size();
    r.report.residuals = static_cast<std::size_t>(problem_.NumResidualBlocks());
    if (problem_.NumResidualBlocks() > 0) {
      ::ceres::Solver::Options o;
      o.max_num_iterations = params_.max_iterations;
      o.function_tolerance = params_.function_tolerance;
      o.gradient_tolerance = params_.gradient_tolerance;
      o.parameter_tolerance = params_.parameter_tolerance;
      o.max_solver_time_in_seconds = params_.max_solver_time;
      o.num_threads = params_.num_threads;
      o.linear_solver_type = linearSolver(params_.linear_solver);
      o.trust_region_strategy_type =
          params_.trust_region == TrustRegion::kDogleg ? ::ceres::DOGLEG : ::ceres::LEVENBERG_MARQUARDT;
      o.initial_trust_region_radius = params_.initial_trust_region_radius;
      o.max_trust_region_radius = std::max(o.max_trust_region_radius, o.initial_trust_region_radius);
      o.sparse_linear_algebra_library_type = ::ceres::SUITE_SPARSE;
      o.logging_type = ::ceres::SILENT;
      o.check_gradients = params_.check_gradients;
      ::ceres::Solver::Summary summary;
      const auto t0 = std::chrono::steady_clock::now();
      ::ceres::Solve(o, &problem_, &summary);
      r.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      r.report.solved = summary.IsSolutionUsable();
      r.report.iterations = static_cast<int>(summary.iterations.size());
      r.report.initial_cost = summary.initial_cost;
      r.report.final_cost = summary.final_cost;
      r.report.brief = summary.BriefReport();
      if (!r.report.solved) r.report.brief += "\n" + summary.message;
    }
    r.values.reserve(mirror_.size());
    for (const auto& [serial, block] : mirror_) r.values.emplace_back(serial, block.values);
    return r;
  }

  static ::ceres::LinearSolverType linearSolver(LinearSolver s) {
    switch (s) {
      case LinearSolver::kSparseNormalCholesky: return ::ceres::SPARSE_NORMAL_CHOLESKY;
      case LinearSolver::kDenseQr: return ::ceres::DENSE_QR;
      case LinearSolver::kDenseNormalCholesky: return ::ceres::DENSE_NORMAL_CHOLESKY;
      case LinearSolver::kDenseSchur: return ::ceres::DENSE_SCHUR;
      case LinearSolver::kSparseSchur: return ::ceres::SPARSE_SCHUR;
    }
    return ::ceres::SPARSE_NORMAL_CHOLESKY;  // not reached: the switch names every enumerator (-Wswitch)
  }

  void apply(Op& op) {
    switch (op.kind) {
      case Op::Kind::kAddBlock: {
        MirrorBlock& b = mirror_[op.serial];
        b.values = std::move(op.values);
        double* x = b.values.data();
        problem_.AddParameterBlock(x, static_cast<int>(b.values.size()), op.manifold);
        if (op.fixed) problem_.SetParameterBlockConstant(x);
        if (op.cost) b.prior = problem_.AddResidualBlock(op.cost.release(), nullptr, x);
        return;
      }
      case Op::Kind::kRemoveBlock: {
        auto it = mirror_.find(op.serial);
        if (it == mirror_.end()) return;
        if (it->second.prior) problem_.RemoveResidualBlock(it->second.prior);
        problem_.RemoveParameterBlock(it->second.values.data());
        mirror_.erase(it);
        return;
      }
      case Op::Kind::kSetFixed: {
        auto it = mirror_.find(op.serial);
        if (it == mirror_.end()) return;
        if (op.fixed)
          problem_.SetParameterBlockConstant(it->second.values.data());
        else
          problem_.SetParameterBlockVariable(it->second.values.data());
        return;
      }
      case Op::Kind::kSetPrior: {
        auto it = mirror_.find(op.serial);
        if (it == mirror_.end()) return;
        if (it->second.prior) problem_.RemoveResidualBlock(it->second.prior);
        it->second.prior = op.cost ? problem_.AddResidualBlock(op.cost.release(), nullptr, it->second.values.data()) : nullptr;
        return;
      }
      case Op::Kind::kSetValue: {
        auto it = mirror_.find(op.serial);
        if (it != mirror_.end()) it->second.values = std::move(op.values);  // same size: same buffer
        return;
      }
      case Op::Kind::kAddFactor: {
        std::vector<double*> x;
        x.reserve(op.blocks.size());
        for (std::uint64_t s : op.blocks) x.push_back(mirror_.at(s).values.data());
        residuals_[op.factor] = problem_.AddResidualBlock(op.cost.release(), makeLoss(op.loss), x);
        return;
      }
      case Op::Kind::kRemoveFactor: {
        auto it = residuals_.find(op.factor);
        if (it == residuals_.end()) return;
        problem_.RemoveResidualBlock(it->second);
        residuals_.erase(it);
        return;
      }
    }
  }

  // Copies the solver's values into the tree blocks that still carry the serial they were solved under.
  void writeBack(TreeT& tree, const Results& r) {
    for (const auto& [serial, values] : r.values) {
      auto it = live_.find(serial);
      if (it == live_.end()) continue;
      const auto [owner, key] = it->second;
      if (tree.serialOf(owner, key) != serial) continue;
      tree.visitBlock(owner, key, [&](auto& b) { std::copy(values.begin(), values.end(), b.data()); });
    }
  }

  void run() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stop_ || requested_; });
      if (stop_) return;
      requested_ = false;
      solving_ = true;
      std::vector<Op> ops;
      ops.swap(inbox_);
      lock.unlock();
      Results r = applyAndSolve(std::move(ops));
      lock.lock();
      results_ = std::move(r);
      results_ready_ = true;
      solving_ = false;
      done_.notify_all();
    }
  }

  Params params_;
  ::ceres::Problem problem_;                                                    // the mirror's solver
  std::unordered_map<std::uint64_t, MirrorBlock> mirror_;                      // solver side
  std::unordered_map<tree::NodeRef, ::ceres::ResidualBlockId, RefHash> residuals_;  // solver side
  std::unordered_map<std::uint64_t, std::pair<tree::NodeRef, std::uint16_t>> live_;  // tree side
  std::unordered_set<tree::NodeRef, RefHash> factors_sent_;                           // tree side
  SolveReport last_report_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<Op> inbox_;
  Results results_;
  bool requested_ = false, solving_ = false, results_ready_ = false, stop_ = false;
  std::thread worker_;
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
