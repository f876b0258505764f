// wolfpack/solver/eigen/eigen_backend_json.hpp — EigenBackend's parameters from JSON (the "solver"
// object of a Problem's parameters; docs/json.md), beside their type as every reader is.
//
// Keys: max_iterations, function_tolerance, gradient_tolerance, parameter_tolerance,
// initial_trust_region_radius; all optional (the defaults are eigen_backend::Params'), read and
// bounded as CeresBackend's same keys are (solver/solver_options_json.hpp). Ceres' other keys
// (linear_solver, …) are unknown here: an error that names them.
#pragma once

#include <wolfpack/params/reader.hpp>
#include <wolfpack/params/rules.hpp>
#include <wolfpack/problem/problem_json.hpp>
#include <wolfpack/solver/eigen/eigen_backend.hpp>
#include <wolfpack/solver/solver_options_json.hpp>

namespace wolfpack::eigen_backend {

inline void readParams(params::Reader& r, Params& p) { solver::readSharedOptions(r, p); }

}  // namespace wolfpack::eigen_backend
