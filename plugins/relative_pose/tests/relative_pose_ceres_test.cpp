// RelativePose<Space2d> and ChordalRelativePose<Space3d> through the Ceres adapter (CostFunctionOf): Ceres's GradientChecker with
// LieManifold on the rotation blocks, its tangent Jacobians compared with the shared checker's rule.
#include "support/jacobian_check.hpp"

#include <wolfpack/lie/rn.hpp>
#include <wolfpack/lie/so2.hpp>
#include <wolfpack/lie/so3.hpp>
#include <wolfpack/plugins/relative_pose/chordal_relative_pose.hpp>
#include <wolfpack/plugins/relative_pose/relative_pose_factor.hpp>
#include <wolfpack/solver/ceres/cost_function.hpp>
#include <wolfpack/solver/ceres/manifold.hpp>
#include <wolfpack/io/noise.hpp>

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <random>
#include <vector>

using namespace wolfpack;
namespace cb = wolfpack::ceres_backend;

namespace {
template <class G>
std::array<double, G::kAmbientDim> storage(const G& g) {
  std::array<double, G::kAmbientDim> a{};
  Eigen::Map<typename G::Coeffs>{a.data()} = g.coeffs();
  return a;
}

// Ceres' GradientChecker on the cost at `params` (manifolds per block, nullptr for ℝⁿ), each
// tangent Jacobian compared with its numeric one by the shared checker's rule.
void checkGradients(const ceres::CostFunction& cost, const double* const* params,
                    const std::vector<const ceres::Manifold*>& manifolds) {
  ceres::NumericDiffOptions nd;
  nd.ridders_relative_initial_step_size = 1e-4;
  const ceres::GradientChecker checker(&cost, &manifolds, nd);
  ceres::GradientChecker::ProbeResults results;
  (void)checker.Probe(params, 1e-6, &results);
  INFO(results.error_log);
  REQUIRE(results.return_value);
  REQUIRE(results.local_jacobians.size() == manifolds.size());
  for (std::size_t b = 0; b < results.local_jacobians.size(); ++b) {
    const test::JacobianComparison c = test::compareJacobians(
        results.local_jacobians[b], results.local_numeric_jacobians[b], 1e-6, "GradientChecker numeric");
    INFO("block " << b << "\n" << c.report);
    CHECK(c.ok);
  }
}
}  // namespace

TEST_CASE("loop_closure: RelativePose Ceres cost function passes GradientChecker", "[relative_pose][ceres]") {
  using Cost = cb::CostFunctionOf<RelativePose<Space2d>>;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-3.0, 3.0), a(-3.1, 3.1);
  Eigen::Matrix3d W;
  W << 2.0, 0.0, 0.0, 0.5, 3.0, 0.0, -0.3, 0.2, 10.0;
  for (int k = 0; k < 5; ++k) {
    const lie::R2d p_i(wolfpack::io::drawVector<2>(u, rng)), p_j(wolfpack::io::drawVector<2>(u, rng));
    const lie::SO2d o_i(a(rng)), o_j(a(rng));
    const lie::SO2d R_z(a(rng));  // drawn before z_p, as the argument order once had it
    const Cost cost(RelativePose<Space2d>(wolfpack::io::drawVector<2>(u, rng), R_z, W));
    REQUIRE(cost.num_residuals() == 3);
    REQUIRE(cost.parameter_block_sizes() == std::vector<int>{2, 2, 2, 2});
    auto pi = storage(p_i), oi = storage(o_i), pj = storage(p_j), oj = storage(o_j);
    const double* params[] = {pi.data(), oi.data(), pj.data(), oj.data()};
    const cb::LieManifold<lie::SO2d> so2;
    INFO("scene " << k);
    checkGradients(cost, params, {nullptr, &so2, nullptr, &so2});
  }
}

TEST_CASE("loop_closure: ChordalRelativePose 3D Ceres cost function passes GradientChecker", "[relative_pose][ceres]") {
  using Cost = cb::CostFunctionOf<ChordalRelativePose<Space3d>>;
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> u(-3.0, 3.0), a(-1.0, 1.0);
  for (int k = 0; k < 5; ++k) {
    const lie::R3d p_i(wolfpack::io::drawVector<3>(u, rng)), p_j(wolfpack::io::drawVector<3>(u, rng));
    const lie::SO3d o_i = lie::SO3d::exp(wolfpack::io::drawVector<3>(a, rng));
    const lie::SO3d o_j = lie::SO3d::exp(wolfpack::io::drawVector<3>(a, rng));
    const lie::SO3d R_z = lie::SO3d::exp(wolfpack::io::drawVector<3>(a, rng));  // drawn before z_p, as the argument order once had it
    const Cost cost(ChordalRelativePose<Space3d>(wolfpack::io::drawVector<3>(u, rng), R_z, 2.0, 5.0));
    REQUIRE(cost.num_residuals() == 12);
    REQUIRE(cost.parameter_block_sizes() == std::vector<int>{3, 4, 3, 4});
    auto pi = storage(p_i), pj = storage(p_j);
    auto oi = storage(o_i), oj = storage(o_j);
    const double* params[] = {pi.data(), oi.data(), pj.data(), oj.data()};
    const cb::LieManifold<lie::SO3d> so3;
    INFO("scene " << k);
    checkGradients(cost, params, {nullptr, &so3, nullptr, &so3});
  }
}
