// wolfpack/solver/ceres/backend_params_json.hpp — BackendParams from JSON (the "solver" object of a
// Problem's parameters; docs/json.md). Beside its type, as every reader is: a TU that loads the
// parameters of a Problem with CeresBackend includes it (problem_json.hpp says so if it is missing).
//
// Keys: max_iterations, function_tolerance, gradient_tolerance, parameter_tolerance,
// max_solver_time, linear_solver, trust_region (names: backend_params.hpp), initial_trust_region_radius,
// num_threads, threaded, check_gradients; all optional (the defaults are BackendParams').
#pragma once

#include <wolfpack/params/params.hpp>
#include <wolfpack/problem/problem_json.hpp>
#include <wolfpack/solver/ceres/backend_params.hpp>

namespace wolfpack::params {
template <>
struct EnumNames<ceres_backend::LinearSolver> {
  static constexpr const auto& kNames = ceres_backend::kLinearSolverNames;
};
template <>
struct EnumNames<ceres_backend::TrustRegion> {
  static constexpr const auto& kNames = ceres_backend::kTrustRegionNames;
};
}  // namespace wolfpack::params

namespace wolfpack::ceres_backend {

inline void readParams(params::Reader& r, BackendParams& p) {
  // Values that would make every solve fail or do nothing are refused here, with their path: a
  // relative tolerance above 0.1 ends each solve at its first iteration, no solve fits in less than
  // 0.1 ms, a trust region below 1e-4 crawls (the damping is diag(JᵀJ)/radius) and Ceres' own
  // bounds are [1e-32, 1e16]. The back-end checks the rest with Ceres (engine_core.cpp).
  p.max_iterations = r.optional("max_iterations", p.max_iterations, params::inRange(1, 1000000));
  p.function_tolerance = r.optional("function_tolerance", p.function_tolerance, params::inRange(0.0, 0.1));
  p.gradient_tolerance = r.optional("gradient_tolerance", p.gradient_tolerance, params::inRange(0.0, 0.1));
  p.parameter_tolerance = r.optional("parameter_tolerance", p.parameter_tolerance, params::inRange(0.0, 0.1));
  p.max_solver_time = r.optional("max_solver_time", p.max_solver_time, params::inRange(1e-4, 1e9));
  p.linear_solver = r.optional("linear_solver", p.linear_solver);
  p.trust_region = r.optional("trust_region", p.trust_region);
  p.initial_trust_region_radius =
      r.optional("initial_trust_region_radius", p.initial_trust_region_radius, params::inRange(1e-4, 1e16));
  p.num_threads = r.optional("num_threads", p.num_threads, params::inRange(1, 256));
  p.threaded = r.optional("threaded", p.threaded);
  p.check_gradients = r.optional("check_gradients", p.check_gradients);
}

}  // namespace wolfpack::ceres_backend
