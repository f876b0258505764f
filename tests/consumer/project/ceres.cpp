// The installed wolfpack::ceres is a compiled library (the back-end's solver side): link it and use
// it, with nothing to solve.
#include <wolfpack/solver/ceres/engine_core.hpp>

bool ceresLibraryWorks() {
  wolfpack::ceres_backend::EngineCore core(wolfpack::ceres_backend::BackendParams{});
  const wolfpack::ceres_backend::SolveResults r = core.solveQueued();
  return !r.report.solved && r.report.residuals == 0 && r.values.empty();
}
