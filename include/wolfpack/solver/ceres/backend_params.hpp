// wolfpack/solver/ceres/backend_params.hpp — the Ceres back-end's parameters, without Ceres.
//
// What: BackendParams (CeresBackend::Params) with the linear solver and the trust-region strategy
// as enums, and each enum's names (kLinearSolverNames, kTrustRegionNames): the one list that the
// JSON reader (backend_params_json.hpp), the back-end's mapping to Ceres (backend.hpp) and printing
// share. A name that is not listed cannot reach the solver: from C++ it does not compile, from JSON
// it is a range error that lists the names.
//
// Minimal use:
//   ceres_backend::BackendParams p;
//   p.linear_solver = ceres_backend::LinearSolver::kDenseSchur;
//   std::string_view n = ceres_backend::nameOf(p.linear_solver);   // "dense_schur"
#pragma once

#include <wolfpack/solver/solver_options.hpp>

#include <array>
#include <string_view>
#include <utility>

namespace wolfpack::ceres_backend {

enum class LinearSolver { kSparseNormalCholesky, kDenseQr, kDenseNormalCholesky, kDenseSchur, kSparseSchur };
enum class TrustRegion { kLevenbergMarquardt, kDogleg };

inline constexpr std::array<std::pair<std::string_view, LinearSolver>, 5> kLinearSolverNames{
    {{"sparse_normal_cholesky", LinearSolver::kSparseNormalCholesky},
     {"dense_qr", LinearSolver::kDenseQr},
     {"dense_normal_cholesky", LinearSolver::kDenseNormalCholesky},
     {"dense_schur", LinearSolver::kDenseSchur},
     {"sparse_schur", LinearSolver::kSparseSchur}}};
inline constexpr std::array<std::pair<std::string_view, TrustRegion>, 2> kTrustRegionNames{
    {{"levenberg_marquardt", TrustRegion::kLevenbergMarquardt}, {"dogleg", TrustRegion::kDogleg}}};

namespace detail {
template <class E, std::size_t N>
constexpr std::string_view nameIn(const std::array<std::pair<std::string_view, E>, N>& names, E e) {
  for (const auto& [name, value] : names)
    if (value == e) return name;
  return "?";  // an enumerator missing from its table: add it there (the JSON reader uses the same table)
}
}  // namespace detail

constexpr std::string_view nameOf(LinearSolver s) { return detail::nameIn(kLinearSolverNames, s); }
constexpr std::string_view nameOf(TrustRegion s) { return detail::nameIn(kTrustRegionNames, s); }

/// Ceres' options: the shared trust-region ones (solver/solver_options.hpp) and Ceres' own.
struct BackendParams : solver::TrustRegionOptions {
  double max_solver_time = 1e6;  // [s]
  LinearSolver linear_solver = LinearSolver::kSparseNormalCholesky;  // on SuiteSparse
  TrustRegion trust_region = TrustRegion::kLevenbergMarquardt;
  int num_threads = 1;
  bool threaded = false;  // solve on the back-end's own thread (startSolve/poll)
  bool check_gradients = false;  // Ceres compares every Jacobian with finite differences (slow; debugging)
};

}  // namespace wolfpack::ceres_backend
