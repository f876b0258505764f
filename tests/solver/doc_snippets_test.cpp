// The solver/ceres headers' "Minimal use" blocks, compiled and run: the text between the markers is
// the header's (cmake/check_doc_snippets.cmake compares them), the checks after it say what it promises.
#include <wolfpack/factor/factor.hpp>
#include <wolfpack/solver/ceres/ambient.hpp>
#include <wolfpack/solver/ceres/backend_params.hpp>
#include <wolfpack/solver/ceres/cost_function.hpp>
#include <wolfpack/solver/ceres/manifold.hpp>

#include <ceres/ceres.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <string_view>
#include <type_traits>

using namespace wolfpack;

namespace solver_docs {
// A 2D pose prior: what cost_function.hpp's block calls MyFactor.
struct MyFactor : FactorOn<Space2d, 3, FrameBlock<key::P>, FrameBlock<key::O>> {
  Eigen::Vector2d z_p;
  double z_th = 0.0;
  bool operator()(const lie::Map<const lie::R2d>& p, const lie::Map<const lie::SO2d>& R, Residual& r,
                  Jacobian<lie::R2d>* J_p, Jacobian<lie::SO2d>* J_R) const {
    r << p.coeffs() - z_p, R.minus(lie::SO2d(z_th));
    if (J_p) *J_p << Eigen::Matrix2d::Identity(), Eigen::RowVector2d::Zero();
    if (J_R) *J_R << 0, 0, 1;  // d(θ − z)/dθ in SO2's tangent
    return true;
  }
};
}  // namespace solver_docs
using namespace solver_docs;

TEST_CASE("doc snippet: solver/ceres/backend_params.hpp", "[solver][docs]") {
  // doc-snippet: include/wolfpack/solver/ceres/backend_params.hpp
  ceres_backend::BackendParams p;
  p.linear_solver = ceres_backend::LinearSolver::kDenseSchur;
  std::string_view n = ceres_backend::nameOf(p.linear_solver);   // "dense_schur"
  // doc-snippet-end
  CHECK(n == "dense_schur");
  for (const auto& [name, value] : ceres_backend::kLinearSolverNames) CHECK(ceres_backend::nameOf(value) == name);
}

TEST_CASE("doc snippets: solver/ceres/manifold.hpp and cost_function.hpp", "[solver][docs]") {
  ceres::Problem problem;
  // doc-snippet: include/wolfpack/solver/ceres/manifold.hpp
  double q[4] = {0, 0, 0, 1};                                     // SO3: x y z w
  problem.AddParameterBlock(q, 4, new ceres_backend::LieManifold<lie::SO3d>);  // the Problem owns it
  // doc-snippet-end
  CHECK(problem.ParameterBlockTangentSize(q) == 3);

  MyFactor my_factor;
  my_factor.z_p = Eigen::Vector2d(1.0, 2.0);
  my_factor.z_th = 0.3;
  double p_block[2] = {0.0, 0.0}, R_block[2] = {1.0, 0.0};  // SO2: cos, sin
  // doc-snippet: include/wolfpack/solver/ceres/cost_function.hpp
  using Cost = ceres_backend::CostFunctionOf<MyFactor>;      // = CostFunction<MyFactor, R2d, SO2d>
  problem.AddResidualBlock(new Cost(my_factor), nullptr, p_block, R_block);
  problem.SetManifold(R_block, new ceres_backend::LieManifold<lie::SO2d>);
  // doc-snippet-end
  static_assert(std::is_same_v<Cost, ceres_backend::CostFunction<MyFactor, lie::R2d, lie::SO2d>>);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  CHECK(summary.IsSolutionUsable());
  CHECK(p_block[0] == Approx(1.0));
  CHECK(p_block[1] == Approx(2.0));
  CHECK(std::atan2(R_block[1], R_block[0]) == Approx(0.3));
}

TEST_CASE("doc snippet: solver/ceres/ambient.hpp", "[solver][docs]") {
  const lie::SO3d R = lie::SO3d::exp(Eigen::Vector3d(0.1, -0.2, 0.3));
  double q[4];
  Eigen::Map<Eigen::Vector4d>{q} = R.coeffs();
  const double* parameters[3] = {nullptr, nullptr, q};
  const Eigen::Matrix<double, 15, 3> J_tangent = Eigen::Matrix<double, 15, 3>::Random();
  double out[15 * 4];
  double* jacobian_blocks[3] = {nullptr, nullptr, out};
  double** jacobians = jacobian_blocks;
  using namespace wolfpack::ceres_backend;  // where a cost function's Evaluate lives
  // doc-snippet: include/wolfpack/solver/ceres/ambient.hpp
  const Eigen::Matrix<double, 15, 3> J_r_q = J_tangent;     // the factor's Jacobian in q's tangent
  if (jacobians && jacobians[2]) writeAmbientJacobian<lie::SO3d>(parameters[2], J_r_q, jacobians[2]);
  // doc-snippet-end
  // The ambient Jacobian times the plus Jacobian gives back the tangent one: J_a · P = J_t.
  const Eigen::Map<const Eigen::Matrix<double, 15, 4, Eigen::RowMajor>> J_ambient(out);
  CHECK((J_ambient * ceres_backend::plusJacobian<lie::SO3d>(q)).isApprox(J_tangent, 1e-12));
}
