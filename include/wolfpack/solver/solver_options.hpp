// wolfpack/solver/solver_options.hpp — the trust-region options every back-end of the Problem shares.
//
// What: solver::TrustRegionOptions, the base of CeresBackend's BackendParams and EigenBackend's Params:
// one set of names, defaults (Ceres') and meanings, one JSON reader (solver_options_json.hpp), and a
// back-end's options become another's by assigning the base.
//
// Minimal use:
//   ceres_backend::BackendParams c;
//   eigen_backend::Params e;
//   static_cast<solver::TrustRegionOptions&>(e) = c;   // the shared five, nothing of Ceres' own
#pragma once

namespace wolfpack::solver {

struct TrustRegionOptions {
  int max_iterations = 20;
  double function_tolerance = 1e-8;   // stop when a step changes the cost by less than this, relatively
  double gradient_tolerance = 1e-10;  // stop when max |g| is below this
  double parameter_tolerance = 1e-8;  // stop when |δ| < this · (|x| + this)
  // Ceres' default. A warm-started incremental solve wants it large (1e8 and up): the damping is
  // diag(JᵀJ)/radius, and a stiff prior or bias random walk makes that diagonal huge along
  // directions the data constrain weakly, so a small radius crawls along them (measured:
  // imu_gnss, its README).
  double initial_trust_region_radius = 1e4;
};

}  // namespace wolfpack::solver
