// wolfpack/solver/dense/dense_backend_json.hpp — DenseBackend's parameters from JSON (the "solver"
// object of a Problem's parameters; docs/json.md), beside their type as every reader is.
//
// Keys: max_iterations, function_tolerance, gradient_tolerance, parameter_tolerance,
// initial_trust_region_radius; all optional (the defaults are dense_backend::Params'), bounded as
// CeresBackend's same keys are (solver/ceres/backend_params_json.hpp). Ceres' other keys
// (linear_solver, …) are unknown here: an error that names them.
#pragma once

#include <wolfpack/params/params.hpp>
#include <wolfpack/problem/problem_json.hpp>
#include <wolfpack/solver/dense/dense_backend.hpp>

namespace wolfpack::dense_backend {

inline void readParams(params::Reader& r, Params& p) {
  p.max_iterations = r.optional("max_iterations", p.max_iterations, params::inRange(1, 1000000));
  p.function_tolerance = r.optional("function_tolerance", p.function_tolerance, params::inRange(0.0, 0.1));
  p.gradient_tolerance = r.optional("gradient_tolerance", p.gradient_tolerance, params::inRange(0.0, 0.1));
  p.parameter_tolerance = r.optional("parameter_tolerance", p.parameter_tolerance, params::inRange(0.0, 0.1));
  p.initial_trust_region_radius =
      r.optional("initial_trust_region_radius", p.initial_trust_region_radius, params::inRange(1e-4, 1e16));
}

}  // namespace wolfpack::dense_backend
