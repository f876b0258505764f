// The tree-independent part of the Ceres back-end (include/wolfpack/solver/ceres/engine_core.hpp):
// compiled once into wolfpack::ceres instead of in every TU that names a Problem.
#include <wolfpack/solver/ceres/engine_core.hpp>

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>

namespace wolfpack::ceres_backend {

Op::Op(Kind k) : kind(k) {}
Op::Op(Op&&) noexcept = default;
Op& Op::operator=(Op&&) noexcept = default;
Op::~Op() = default;

namespace {

::ceres::LossFunction* makeLoss(const tree::Loss& l) {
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

::ceres::LinearSolverType linearSolver(LinearSolver s) {
  switch (s) {
    case LinearSolver::kSparseNormalCholesky: return ::ceres::SPARSE_NORMAL_CHOLESKY;
    case LinearSolver::kDenseQr: return ::ceres::DENSE_QR;
    case LinearSolver::kDenseNormalCholesky: return ::ceres::DENSE_NORMAL_CHOLESKY;
    case LinearSolver::kDenseSchur: return ::ceres::DENSE_SCHUR;
    case LinearSolver::kSparseSchur: return ::ceres::SPARSE_SCHUR;
  }
  return ::ceres::SPARSE_NORMAL_CHOLESKY;  // not reached: the switch names every enumerator (-Wswitch)
}

// Ceres' options from ours, checked once: options Ceres refuses would fail every solve, silently
// (its Solve() returns the reason in a summary), so they are an error where the back-end is made.
::ceres::Solver::Options solverOptions(const BackendParams& p) {
  ::ceres::Solver::Options o;
  o.max_num_iterations = p.max_iterations;
  o.function_tolerance = p.function_tolerance;
  o.gradient_tolerance = p.gradient_tolerance;
  o.parameter_tolerance = p.parameter_tolerance;
  o.max_solver_time_in_seconds = p.max_solver_time;
  o.num_threads = p.num_threads;
  o.linear_solver_type = linearSolver(p.linear_solver);
  o.trust_region_strategy_type = p.trust_region == TrustRegion::kDogleg ? ::ceres::DOGLEG : ::ceres::LEVENBERG_MARQUARDT;
  o.initial_trust_region_radius = p.initial_trust_region_radius;
  o.max_trust_region_radius = std::max(o.max_trust_region_radius, o.initial_trust_region_radius);
  o.sparse_linear_algebra_library_type = ::ceres::SUITE_SPARSE;
  o.logging_type = ::ceres::SILENT;
  o.check_gradients = p.check_gradients;
  std::string why;
  if (!o.IsValid(&why)) {
    throw std::invalid_argument("wolfpack::ceres_backend: BackendParams that Ceres refuses (every solve would fail): " + why);
  }
  return o;
}

::ceres::Problem::Options problemOptions() {
  ::ceres::Problem::Options o;
  o.enable_fast_removal = true;
  o.manifold_ownership = ::ceres::DO_NOT_TAKE_OWNERSHIP;  // one shared manifold per group
  return o;
}

struct MirrorBlock {
  std::vector<double> values;
  ::ceres::ResidualBlockId prior = nullptr;
};

}  // namespace

struct EngineCore::Impl {
  explicit Impl(const BackendParams& p) : params(p), options(solverOptions(p)), problem(problemOptions()) {}

  // Applies the operations to the mirror and solves (the caller's thread, or the solver thread).
  SolveResults applyAndSolve(std::vector<Op> ops) {
    for (Op& op : ops) apply(op);
    SolveResults r;
    r.report.blocks = mirror.size();
    r.report.residuals = static_cast<std::size_t>(problem.NumResidualBlocks());
    if (problem.NumResidualBlocks() > 0) {
      ::ceres::Solver::Summary summary;
      const auto t0 = std::chrono::steady_clock::now();
      ::ceres::Solve(options, &problem, &summary);
      r.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      r.report.solved = summary.IsSolutionUsable();
      r.report.iterations = static_cast<int>(summary.iterations.size());
      r.report.initial_cost = summary.initial_cost;
      r.report.final_cost = summary.final_cost;
      r.report.brief = summary.BriefReport();
      if (!r.report.solved) r.report.brief += "\n" + summary.message;
    }
    r.values.reserve(mirror.size());
    for (const auto& [serial, block] : mirror) r.values.emplace_back(serial, block.values);
    return r;
  }

  void apply(Op& op) {
    switch (op.kind) {
      case Op::Kind::kAddBlock: {
        MirrorBlock& b = mirror[op.serial];
        b.values = std::move(op.values);
        double* x = b.values.data();
        problem.AddParameterBlock(x, static_cast<int>(b.values.size()), op.manifold);
        if (op.fixed) problem.SetParameterBlockConstant(x);
        if (op.cost) b.prior = problem.AddResidualBlock(op.cost.release(), nullptr, x);
        return;
      }
      case Op::Kind::kRemoveBlock: {
        auto it = mirror.find(op.serial);
        if (it == mirror.end()) return;
        if (it->second.prior) problem.RemoveResidualBlock(it->second.prior);
        problem.RemoveParameterBlock(it->second.values.data());
        mirror.erase(it);
        return;
      }
      case Op::Kind::kSetFixed: {
        auto it = mirror.find(op.serial);
        if (it == mirror.end()) return;
        if (op.fixed)
          problem.SetParameterBlockConstant(it->second.values.data());
        else
          problem.SetParameterBlockVariable(it->second.values.data());
        return;
      }
      case Op::Kind::kSetPrior: {
        auto it = mirror.find(op.serial);
        if (it == mirror.end()) return;
        if (it->second.prior) problem.RemoveResidualBlock(it->second.prior);
        it->second.prior = op.cost ? problem.AddResidualBlock(op.cost.release(), nullptr, it->second.values.data()) : nullptr;
        return;
      }
      case Op::Kind::kSetValue: {
        auto it = mirror.find(op.serial);
        if (it != mirror.end()) it->second.values = std::move(op.values);  // same size: same buffer
        return;
      }
      case Op::Kind::kAddFactor: {
        std::vector<double*> x;
        x.reserve(op.blocks.size());
        for (std::uint64_t s : op.blocks) x.push_back(mirror.at(s).values.data());
        residuals[op.factor] = problem.AddResidualBlock(op.cost.release(), makeLoss(op.loss), x);
        return;
      }
      case Op::Kind::kRemoveFactor: {
        auto it = residuals.find(op.factor);
        if (it == residuals.end()) return;
        problem.RemoveResidualBlock(it->second);
        residuals.erase(it);
        return;
      }
    }
  }

  void run() {
    std::unique_lock lock(mutex);
    for (;;) {
      wake.wait(lock, [&] { return stop || requested; });
      if (stop) return;
      requested = false;
      solving = true;
      std::vector<Op> ops;
      ops.swap(inbox);
      lock.unlock();
      SolveResults r = applyAndSolve(std::move(ops));
      lock.lock();
      results = std::move(r);
      results_ready = true;
      solving = false;
      done.notify_all();
    }
  }

  BackendParams params;
  ::ceres::Solver::Options options;
  ::ceres::Problem problem;                                                    // the mirror's solver
  std::unordered_map<std::uint64_t, MirrorBlock> mirror;                      // solver side
  std::unordered_map<tree::NodeRef, ::ceres::ResidualBlockId, RefHash> residuals;  // solver side
  mutable std::mutex mutex;
  std::condition_variable wake, done;
  std::vector<Op> inbox;
  SolveResults results;
  bool requested = false, solving = false, results_ready = false, stop = false;
  std::thread worker;
};

EngineCore::EngineCore(const BackendParams& p) : impl_(std::make_unique<Impl>(p)) {
  if (p.threaded) impl_->worker = std::thread([this] { impl_->run(); });
}

EngineCore::~EngineCore() {
  if (impl_->worker.joinable()) {
    {
      std::lock_guard lock(impl_->mutex);
      impl_->stop = true;
    }
    impl_->wake.notify_all();
    impl_->worker.join();
  }
}

const BackendParams& EngineCore::params() const { return impl_->params; }

void EngineCore::enqueue(std::vector<Op> ops) {
  std::lock_guard lock(impl_->mutex);
  for (auto& op : ops) impl_->inbox.push_back(std::move(op));
}

SolveResults EngineCore::solveQueued() {
  std::vector<Op> ops;
  {
    std::lock_guard lock(impl_->mutex);
    ops.swap(impl_->inbox);
  }
  return impl_->applyAndSolve(std::move(ops));
}

void EngineCore::requestSolve() {
  if (!impl_->worker.joinable()) {  // not threaded: solve now, the results wait for takeResults()
    SolveResults r = solveQueued();
    std::lock_guard lock(impl_->mutex);
    impl_->results = std::move(r);
    impl_->results_ready = true;
    return;
  }
  {
    std::lock_guard lock(impl_->mutex);
    impl_->requested = true;
  }
  impl_->wake.notify_all();
}

bool EngineCore::takeResults(SolveResults& out) {
  std::lock_guard lock(impl_->mutex);
  if (!impl_->results_ready) return false;
  out = std::move(impl_->results);
  impl_->results_ready = false;
  return true;
}

SolveResults EngineCore::waitResults() {
  std::unique_lock lock(impl_->mutex);
  impl_->done.wait(lock, [&] { return impl_->results_ready; });
  impl_->results_ready = false;
  return std::move(impl_->results);
}

void EngineCore::setParams(const BackendParams& p) {
  if (p.threaded != impl_->params.threaded)
    throw std::invalid_argument("wolfpack::ceres_backend: setParams cannot change `threaded` (the solver thread exists or not)");
  ::ceres::Solver::Options options = solverOptions(p);  // throws on what Ceres refuses, nothing changed
  std::lock_guard lock(impl_->mutex);
  if (impl_->requested || impl_->solving)
    throw std::logic_error("wolfpack::ceres_backend: setParams during a solve (poll() until it is written back)");
  impl_->params = p;
  impl_->options = std::move(options);
}

bool EngineCore::busy() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->requested || impl_->solving;
}

bool EngineCore::covariance(std::uint64_t serial, Eigen::MatrixXd& out) {
  std::unique_lock lock(impl_->mutex);
  impl_->done.wait(lock, [&] { return !impl_->solving && !impl_->requested; });  // the latest changes are in the mirror
  auto it = impl_->mirror.find(serial);
  ::ceres::Problem& problem = impl_->problem;
  if (serial == 0 || it == impl_->mirror.end() || problem.IsParameterBlockConstant(it->second.values.data())) return false;
  ::ceres::Covariance::Options opt;
  ::ceres::Covariance cov(opt);
  double* x = it->second.values.data();
  std::vector<std::pair<const double*, const double*>> pairs{{x, x}};
  if (!cov.Compute(pairs, &problem)) return false;
  const int n = problem.ParameterBlockTangentSize(x);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(n, n);
  if (!cov.GetCovarianceBlockInTangentSpace(x, x, m.data())) return false;
  out = m;
  return true;
}

bool EngineCore::jointCovariance(std::span<const std::uint64_t> serials, Eigen::MatrixXd& out) {
  std::unique_lock lock(impl_->mutex);
  impl_->done.wait(lock, [&] { return !impl_->solving && !impl_->requested; });
  ::ceres::Problem& problem = impl_->problem;
  std::vector<const double*> blocks;
  int n = 0;
  for (const std::uint64_t serial : serials) {
    auto it = impl_->mirror.find(serial);
    if (serial == 0 || it == impl_->mirror.end()) return false;
    const double* x = it->second.values.data();
    if (std::find(blocks.begin(), blocks.end(), x) != blocks.end()) return false;
    blocks.push_back(x);
    n += problem.ParameterBlockTangentSize(x);
  }
  if (blocks.empty()) return false;
  ::ceres::Covariance::Options opt;
  ::ceres::Covariance cov(opt);
  if (!cov.Compute(blocks, &problem)) return false;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(n, n);
  if (!cov.GetCovarianceMatrixInTangentSpace(blocks, m.data())) return false;
  out = m;
  return true;
}

}  // namespace wolfpack::ceres_backend
