// AbsolutePose and AbsolutePosition through the Ceres adapter (CostFunctionOf), 2D and 3D, in small
// solves with LieManifold on the orientation: one pose prior pulls a pose from far away onto the
// measurement; a pose prior and a position fix on the same P block meet at their information-weighted
// mean.
#include <wolfpack/plugins/absolute/pose_factor.hpp>
#include <wolfpack/solver/ceres/cost_function.hpp>
#include <wolfpack/solver/ceres/manifold.hpp>

#include <ceres/problem.h>
#include <ceres/solver.h>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <limits>

using namespace wolfpack;
namespace cb = wolfpack::ceres_backend;

namespace {

ceres::Solver::Options denseOptions() {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;
  o.function_tolerance = 1e-20;
  o.gradient_tolerance = 1e-20;
  o.parameter_tolerance = 1e-14;
  o.max_num_iterations = 50;
  o.num_threads = 1;
  return o;
}

template <class G>
std::array<double, G::kAmbientDim> storage(const G& g) {
  std::array<double, G::kAmbientDim> a{};
  Eigen::Map<typename G::Coeffs>{a.data()} = g.coeffs();
  return a;
}

}  // namespace

TEMPLATE_TEST_CASE("absolute: Ceres solve, a pose prior pulls a far pose onto the measurement", "[absolute][ceres][solve]",
                   Space2d, Space3d) {
  using F = AbsolutePose<TestType>;
  using P = typename F::PGroup;
  using O = typename F::OGroup;
  constexpr int kR = F::kR;
  const P p_meas(P::Coeffs::LinSpaced(1.0, 3.0));
  const O R_meas = O::exp(O::Tangent::LinSpaced(0.4, -0.6));
  Eigen::Matrix<double, kR, kR> W = Eigen::Matrix<double, kR, kR>::Identity() * 3.0;
  W(kR - 1, 0) = 0.7;  // couples the position and rotation rows
  const F prior(p_meas.coeffs(), R_meas, W);

  // Start 2.5 m and ~1.5 rad away.
  std::array<double, P::kAmbientDim> p = storage(p_meas.plus(P::Tangent::Constant(-1.5)));
  std::array<double, O::kAmbientDim> o = storage(R_meas.plus(O::Tangent::LinSpaced(1.5, 0.2)));
  ceres::Problem problem;
  problem.AddResidualBlock(new cb::CostFunctionOf<F>(prior), nullptr, p.data(), o.data());
  problem.SetManifold(o.data(), new cb::LieManifold<O>);
  double initial_cost = 0;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &initial_cost, nullptr, nullptr, nullptr);
  ceres::Solver::Summary summary;
  ceres::Solve(denseOptions(), &problem, &summary);
  INFO(summary.FullReport());
  REQUIRE(summary.IsSolutionUsable());
  CHECK(initial_cost > 10.0);
  CHECK(summary.termination_type == ceres::CONVERGENCE);
  CHECK((lie::Map<const P>(p.data()).coeffs() - p_meas.coeffs()).norm() < 1e-10);
  CHECK(O(lie::Map<const O>(o.data())).minus(R_meas).norm() < 1e-10);
  CHECK(summary.final_cost < 1e-20);
}

TEMPLATE_TEST_CASE("absolute: Ceres solve, a pose prior and a position fix meet at their weighted mean",
                   "[absolute][ceres][solve]", Space2d, Space3d) {
  using Pose = AbsolutePose<TestType>;
  using Position = AbsolutePosition<TestType>;
  using P = typename Pose::PGroup;
  using O = typename Pose::OGroup;
  constexpr int kR = Pose::kR;
  constexpr int kD = Pose::kDim;
  // Block-diagonal W of the prior (position rows not coupled to rotation): the position optimum is
  //   p* = (W1ᵀW1 + W2ᵀW2)⁻¹ (W1ᵀW1 p1 + W2ᵀW2 p2) = (1·p1 + 9·p2)/10 with W1 = I, W2 = 3 I,
  // and the rotation goes to R_meas.
  const P p1(P::Coeffs::LinSpaced(-1.0, 2.0)), p2(P::Coeffs::LinSpaced(3.0, 0.5));
  const O R_meas = O::exp(O::Tangent::LinSpaced(-0.3, 0.9));
  const Pose prior(p1.coeffs(), R_meas, Eigen::Matrix<double, kR, kR>::Identity());
  const Position fix(p2.coeffs(), Eigen::Matrix<double, kD, kD>::Identity() * 3.0);

  std::array<double, P::kAmbientDim> p = storage(P());
  std::array<double, O::kAmbientDim> o = storage(O::identity());
  ceres::Problem problem;
  problem.AddResidualBlock(new cb::CostFunctionOf<Pose>(prior), nullptr, p.data(), o.data());
  problem.AddResidualBlock(new cb::CostFunctionOf<Position>(fix), nullptr, p.data());
  problem.SetManifold(o.data(), new cb::LieManifold<O>);
  ceres::Solver::Summary summary;
  ceres::Solve(denseOptions(), &problem, &summary);
  INFO(summary.FullReport());
  REQUIRE(summary.IsSolutionUsable());
  CHECK(summary.termination_type == ceres::CONVERGENCE);
  const Eigen::Matrix<double, kD, 1> expected = (p1.coeffs() + 9.0 * p2.coeffs()) / 10.0;
  // The optimum's cost is not zero (8.2 in 2D), and in double a cost that large does not change
  // (|Δcost| < ε·cost, so Ceres stops) within |δx| ≈ √(2ε·cost/λ) of the optimum, λ the information
  // along δx: 10 for the position (W1ᵀW1 + W2ᵀW2), 1 for the rotation — 1.9e-8 m and 6e-8 rad here
  // (observed 8.9e-9 m and 3e-9 rad in 2D). A zero-cost solve (the test above) reaches 1e-10.
  const double eps = std::numeric_limits<double>::epsilon();
  const double resolution_p = std::sqrt(2 * eps * summary.final_cost / 10.0);
  const double resolution_R = std::sqrt(2 * eps * summary.final_cost / 1.0);
  CHECK((lie::Map<const P>(p.data()).coeffs() - expected).norm() < 3 * resolution_p);
  CHECK(O(lie::Map<const O>(o.data())).minus(R_meas).norm() < 3 * resolution_R);
  // The cost left is the disagreement of the two positions: ½(|p* − p1|² + 9|p* − p2|²).
  const double expected_cost = 0.5 * ((expected - p1.coeffs()).squaredNorm() + 9.0 * (expected - p2.coeffs()).squaredNorm());
  CHECK(summary.final_cost == Approx(expected_cost).epsilon(1e-12));
}
