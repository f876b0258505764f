// wolfpack/solver/solve_report.hpp — what one solve of a back-end did, whichever back-end it was
// (CeresBackend, EigenBackend): Problem::solve() returns it.
#pragma once

#include <cstddef>
#include <string>

namespace wolfpack {

/// What one solve did.
struct SolveReport {
  bool solved = false;  // false: nothing to solve (no residual) or the solver failed
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;
  double seconds = 0;       // wall time of the solve
  std::size_t blocks = 0, residuals = 0;
  std::string brief;        // one line: the back-end's summary (Ceres: Solver::Summary::BriefReport())
};

}  // namespace wolfpack
