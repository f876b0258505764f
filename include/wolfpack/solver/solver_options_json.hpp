// wolfpack/solver/solver_options_json.hpp — the options every back-end of the Problem shares, from
// JSON: one reader, one set of bounds, used by CeresBackend's and EigenBackend's readers.
//
// Keys: max_iterations [1, 10⁶], function_tolerance, gradient_tolerance, parameter_tolerance (each
// in [0, 0.1]), initial_trust_region_radius [10⁻⁴, 10¹⁶]; all optional (the defaults are p's).
#pragma once

#include <wolfpack/params/reader.hpp>
#include <wolfpack/params/rules.hpp>
#include <wolfpack/solver/solver_options.hpp>

namespace wolfpack::solver {

/// Reads the shared keys into a back-end's Params (its TrustRegionOptions base).
inline void readSharedOptions(params::Reader& r, TrustRegionOptions& p) {
  // Values that would make every solve fail or do nothing are refused here, with their path: a
  // relative tolerance above 0.1 ends each solve at its first iteration, a trust region below 1e-4
  // crawls (the damping is diag(JᵀJ)/radius) and Ceres' own bounds are [1e-32, 1e16].
  p.max_iterations = r.optional("max_iterations", p.max_iterations, params::inRange(1, 1000000));
  p.function_tolerance = r.optional("function_tolerance", p.function_tolerance, params::inRange(0.0, 0.1));
  p.gradient_tolerance = r.optional("gradient_tolerance", p.gradient_tolerance, params::inRange(0.0, 0.1));
  p.parameter_tolerance = r.optional("parameter_tolerance", p.parameter_tolerance, params::inRange(0.0, 0.1));
  p.initial_trust_region_radius =
      r.optional("initial_trust_region_radius", p.initial_trust_region_radius, params::inRange(1e-4, 1e16));
}

}  // namespace wolfpack::solver
