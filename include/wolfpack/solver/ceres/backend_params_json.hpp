// wolfpack/solver/ceres/backend_params_json.hpp — BackendParams from JSON (the "solver" object of a
// Problem's parameters; docs/json.md). Beside its type, as every reader is: a TU that loads the
// parameters of a Problem with CeresBackend includes it (problem_json.hpp says so if it is missing).
//
// Keys: max_iterations, function_tolerance, gradient_tolerance, parameter_tolerance,
// max_solver_time, linear_solver, trust_region (names: backend_params.hpp), initial_trust_region_radius,
// num_threads, threaded, check_gradients; all optional (the defaults are BackendParams').
#pragma once

#include <wolfpack/params/reader.hpp>
#include <wolfpack/params/rules.hpp>
#include <wolfpack/problem/problem_json.hpp>
#include <wolfpack/solver/ceres/backend_params.hpp>
#include <wolfpack/solver/solver_options_json.hpp>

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
  solver::readSharedOptions(r, p);  // iterations, tolerances, initial trust region (solver_options_json.hpp)
  // No solve fits in less than 0.1 ms; the back-end checks the rest with Ceres (engine_core.cpp).
  p.max_solver_time = r.optional("max_solver_time", p.max_solver_time, params::inRange(1e-4, 1e9));
  p.linear_solver = r.optional("linear_solver", p.linear_solver);
  p.trust_region = r.optional("trust_region", p.trust_region);
  p.num_threads = r.optional("num_threads", p.num_threads, params::inRange(1, 256));
  p.threaded = r.optional("threaded", p.threaded);
  p.check_gradients = r.optional("check_gradients", p.check_gradients);
}

}  // namespace wolfpack::ceres_backend
