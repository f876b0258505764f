// wolfpack/solver/ceres/engine_core.hpp — the part of the Ceres back-end that does not depend on
// the tree's type: the mirror (one ceres::Problem and its values), the operations that change it,
// the solve, covariances and the solver thread. Compiled once, into the wolfpack::ceres library
// (src/solver/ceres/engine_core.cpp); backend.hpp's Engine<Tree> only translates the tree's change
// log into Ops and writes results back, so a TU that names a Problem compiles only that.
//
// What: EngineCore holds the solver side. enqueue() takes Ops (main thread). Synchronously,
// solveQueued() applies them and solves on the calling thread. With BackendParams::threaded, a
// thread of its own waits; requestSolve() wakes it, takeResults()/waitResults() hand the values of
// the finished solve back. The values are keyed by the tree blocks' serials.
//
// Minimal use (backend.hpp does this; users write Problem<…, CeresBackend>):
//   ceres_backend::EngineCore core(params);
//   core.enqueue(std::move(ops));
//   ceres_backend::SolveResults r = core.solveQueued();
//
// Invariants: everything the two threads share is behind one mutex; Ops are applied in order:
// factors out, blocks out, blocks in and block changes, factors in (Engine::translate sorts them).
//
// WARNING
//  * covariance() waits for a running or requested solve (it reads the solver's own problem).
#pragma once

#include <wolfpack/solver/ceres/backend_params.hpp>
#include <wolfpack/solver/solve_report.hpp>
#include <wolfpack/tree/nodes.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace ceres {
class CostFunction;
class Manifold;
}  // namespace ceres

namespace wolfpack {

namespace ceres_backend {

/// A tree node reference as a hash key (the mirror's factors, the engine's sent set).
struct RefHash {
  std::size_t operator()(const tree::NodeRef& r) const {
    return (std::size_t(r.index) << 20) ^ (std::size_t(r.generation) << 4) ^ std::size_t(r.type) ^
           (std::size_t(r.kind) << 60);
  }
};

/// One change of the mirror.
struct Op {
  enum class Kind : std::uint8_t { kAddBlock, kRemoveBlock, kSetFixed, kSetPrior, kSetValue, kAddFactor, kRemoveFactor };
  explicit Op(Kind k);
  Op(Op&&) noexcept;
  Op& operator=(Op&&) noexcept;
  ~Op();
  Kind kind;
  std::uint64_t serial = 0;
  std::vector<double> values;
  bool fixed = false;
  ::ceres::Manifold* manifold = nullptr;        // not owned: one shared instance per group
  std::unique_ptr<::ceres::CostFunction> cost;  // the factor's, or the block's prior (null: none)
  tree::NodeRef factor;
  std::vector<std::uint64_t> blocks;            // the factor's blocks' serials, in its order
  tree::Loss loss;
};

/// The values after a solve, by block serial, and its report.
struct SolveResults {
  std::vector<std::pair<std::uint64_t, std::vector<double>>> values;
  SolveReport report;
};

class EngineCore {
 public:
  explicit EngineCore(const BackendParams& p);
  EngineCore(const EngineCore&) = delete;
  EngineCore& operator=(const EngineCore&) = delete;
  ~EngineCore();

  const BackendParams& params() const;
  /// New solver options for the next solves (a tighter last solve); std::invalid_argument if Ceres
  /// refuses them or `threaded` changes, std::logic_error while a solve is running.
  void setParams(const BackendParams& p);

  /// Queues changes for the next solve (main thread).
  void enqueue(std::vector<Op> ops);
  /// Applies the queue and solves on the calling thread (not threaded).
  SolveResults solveQueued();
  /// Threaded: wakes the solver thread for the queued changes.
  void requestSolve();
  /// Threaded: the results of a finished solve, if one finished since the last take.
  bool takeResults(SolveResults& out);
  /// Threaded: waits until the requested solve has finished, then takes its results.
  SolveResults waitResults();
  bool busy() const;

  /// The tangent covariance of the block with this serial after a solve; false if it is not in the
  /// solver, constant, or Ceres cannot compute it (rank deficient).
  bool covariance(std::uint64_t serial, Eigen::MatrixXd& out);
  /// The joint tangent covariance of these blocks, in this order (cross terms included); a constant
  /// block's rows and columns are zero. False if one is not in the solver, appears twice, or Ceres
  /// cannot compute it; `out` is then untouched.
  bool jointCovariance(std::span<const std::uint64_t> serials, Eigen::MatrixXd& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ceres_backend
}  // namespace wolfpack
