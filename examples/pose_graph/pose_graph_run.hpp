// examples/pose_graph/pose_graph_run.hpp — one g2o file through wolfpack's pose-graph solve: what the
// program prints and the tests check. Declarations only: pose_graph_run.cpp instantiates the 2D and
// 3D solves once, and the program and the tests link it.
#pragma once

#include <wolfpack/solver/ceres/backend_params.hpp>

#include <optional>
#include <string>

namespace wolfpack::examples::pose_graph {

enum class Init { kChordal, kOdometry, kFile };

struct RunOptions {
  Init init = Init::kChordal;
  bool isotropic = true;            // SE-Sync's cost (ChordalRelativePose); false: g2o's χ² (RelativePose)
  bool repair_information = false;  // io::G2oReadOptions
  std::string out;                  // write the solved graph there (g2o), if not empty
  ceres_backend::BackendParams backend = defaultBackend();
  static ceres_backend::BackendParams defaultBackend() {
    ceres_backend::BackendParams p;
    p.max_iterations = 200;
    p.function_tolerance = 1e-12;  // the published optima have 4 digits: stop on the gradient, not early
    p.gradient_tolerance = 1e-12;
    p.parameter_tolerance = 1e-12;
    return p;
  }
};

struct RunResult {
  int dim = 0;
  std::size_t vertices = 0, edges = 0, repaired = 0;
  double initial_isotropic = 0, final_isotropic = 0;  // SE-Sync's cost
  double initial_chi2 = 0, final_chi2 = 0;            // g2o's χ²
  double solver_final_cost = 0;                       // Ceres' ½‖r‖² at the end (½ the objective minimized)
  int iterations = 0;
  bool solved = false;
  double init_seconds = 0, build_seconds = 0, total_seconds = 0, ceres_seconds = 0;
  std::string brief;
};

/// The graph replayed as a stream (issue 12, item 5): odometry edges as motion samples with their
/// covariance, the other edges as loop data at their newer vertex's time, one keyframe per vertex.
struct OnlineOptions {
  std::size_t solve_every = 10;  // keyframes between two solves (the last one is always solved)
  ceres_backend::BackendParams backend = online();
  ceres_backend::BackendParams final_backend = RunOptions::defaultBackend();
  static ceres_backend::BackendParams online() {
    ceres_backend::BackendParams p;
    p.max_iterations = 10;  // warm started: each solve refines the last one's estimate
    return p;
  }
};

struct OnlineResult {
  int dim = 0;
  std::size_t vertices = 0, edges = 0, keyframes = 0, loop_data = 0, closures = 0, solves = 0;
  double final_chi2 = 0;   // g2o's χ² of the online estimate after its last solve
  double batch_chi2 = 0;   // g2o's χ² of the batch optimum (chordal start, Objective::kInformation)
  double stream_seconds = 0, last_solve_seconds = 0, batch_seconds = 0;
  bool solved = false;
  std::string health;      // the Problem's health summary (every datum by status)
};

/// Reads one file and runs it online, then batch for comparison; errors as run().
OnlineResult runOnline(const std::string& g2o_path, const OnlineOptions& options = {});

/// Reads, initializes and solves one file; io::ReadError / std::invalid_argument name what is wrong.
RunResult run(const std::string& g2o_path, const RunOptions& options = {});

/// SE-Sync's published optimum of a benchmark file by its base name (IJRR 2019, Tables 1–2), if any.
std::optional<double> publishedOptimum(const std::string& g2o_path);

}  // namespace wolfpack::examples::pose_graph
