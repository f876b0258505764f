// The solver/ceres headers' "Minimal use" blocks, compiled and run: the text between the markers is
// the header's (cmake/check_doc_snippets.cmake compares them), the checks after it say what it promises.
#include <wolfpack/solver/ceres/backend_params.hpp>

#include <catch2/catch.hpp>

#include <string_view>

using namespace wolfpack;

TEST_CASE("doc snippet: solver/ceres/backend_params.hpp", "[solver][docs]") {
  // doc-snippet: include/wolfpack/solver/ceres/backend_params.hpp
  ceres_backend::BackendParams p;
  p.linear_solver = ceres_backend::LinearSolver::kDenseSchur;
  std::string_view n = ceres_backend::nameOf(p.linear_solver);   // "dense_schur"
  // doc-snippet-end
  CHECK(n == "dense_schur");
  for (const auto& [name, value] : ceres_backend::kLinearSolverNames) CHECK(ceres_backend::nameOf(value) == name);
}
