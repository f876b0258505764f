// Every motion model's Ceres cost function (MotionCostFunction<Model>) at a random point away from
// the minimum: the residual is the factor's, Ceres's own GradientChecker passes (with LieManifold,
// and with EigenQuaternionManifold on SO3 blocks), the whole ambient Jacobian matches the shared
// numeric checker on the projected residual, J_r_x·PlusJacobian gives back the factor's tangent
// Jacobian, and asking for a subset of the Jacobians gives the same blocks.
#include "motion/model_fixtures.hpp"
#include "solver/solver_test_common.hpp"
#include "support/jacobian_check.hpp"

#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>
#include <wolfpack/solver/ceres/motion_factor_cost.hpp>

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

using namespace wolfpack;
using namespace wolfpack::test;
namespace cb = wolfpack::ceres_backend;

namespace {

/// GradientChecker::Probe's verdict is relative only: |a − n| / max(|a|, |n|) < precision unless a or
/// n is exactly 0. An entry that is structurally zero (e.g. d r_p/dθ_x through a skew matrix) comes
/// out as ~1e-15 analytically (J_r_x·PlusJacobian rounds) and ~1e-13 numerically, so Probe fails
/// it although both are zero. This re-reads Probe's own matrices (Ceres's numeric differences,
/// both multiplied by the PlusJacobians) with the same relative rule plus an absolute floor of
/// 1e-9·max(1, max|J_block|). Returns the number of entries outside both.
int badEntries(const ceres::GradientChecker::ProbeResults& res, double rel, std::string& report) {
  int bad = 0;
  for (std::size_t k = 0; k < res.local_jacobians.size(); ++k) {
    const ceres::Matrix& a = res.local_jacobians[k];
    const ceres::Matrix& n = res.local_numeric_jacobians[k];
    const double floor = 1e-9 * std::max(1.0, n.cwiseAbs().maxCoeff());
    for (int i = 0; i < a.rows(); ++i)
      for (int j = 0; j < a.cols(); ++j) {
        const double err = std::abs(a(i, j) - n(i, j));
        if (!(err <= rel * std::max(std::abs(a(i, j)), std::abs(n(i, j))) || err <= floor)) {
          ++bad;
          report += "block " + std::to_string(k) + " (" + std::to_string(i) + "," + std::to_string(j) +
                    "): analytic " + std::to_string(a(i, j)) + " numeric " + std::to_string(n(i, j)) + "\n";
        }
      }
  }
  return bad;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("solver: motion cost function, GradientChecker and ambient Jacobian", "[solver][cost]",
                        AllModels) {
  using Fx = typename TestType::Fx;
  using Model = typename TestType::template Model<double>;
  using Factor = motion::MotionFactor<Model>;
  using Adapter = cb::MotionFactorCost<Model>;
  using Cost = cb::MotionCostFunction<Model>;
  using Layout = cb::StateBlocks<typename Model::State>;
  using Blocks = BlockSet<typename Adapter::Groups>;
  constexpr int kR = Factor::kResidualDim;
  constexpr std::size_t kS = meta::Size<typename Layout::Blocks>;  // blocks per state
  constexpr std::size_t kN = Blocks::kNumBlocks;
  INFO("model " << Fx::kName);

  const Model model = Fx::template model<double>();
  motion::Preintegrator<TestType::template Model, double, 256> pre(model);
  pre.reset(TimeStamp::fromSeconds(1.0), Fx::calib());
  Rng rng(23);
  for (int k = 1; k <= 150; ++k)
    REQUIRE(pre.integrate(TimeStamp::fromSeconds(1.0 + k * Fx::dt), Fx::data(rng)) == motion::Status::kOk);
  const Factor factor(model, pre.result());
  REQUIRE(factor.valid());
  const Cost cost{Adapter(factor)};
  REQUIRE(cost.num_residuals() == kR);
  REQUIRE(cost.parameter_block_sizes().size() == kN);

  // A point away from the minimum: x_j off x_i ⊞ Δ̄, calibration off c̄ (both ends for the IMU).
  const auto x_i = Model::State::identity().plus(uniform<typename Model::State::Tangent>(rng, -1, 1));
  const auto x_j = pre.state(x_i).plus(uniform<typename Model::State::Tangent>(rng, -0.1, 0.1));
  typename Model::Calib c_i = Fx::calib(), c_j = Fx::calib();
  if constexpr (Model::kCalibDim > 0) {
    c_i += uniform<typename Model::Calib>(rng, -0.005, 0.005);
    c_j += uniform<typename Model::Calib>(rng, -0.005, 0.005);
  }
  Blocks b;
  auto params = b.pointers();
  Layout::store(x_i, params.data());
  Layout::store(x_j, params.data() + kS);
  if constexpr (Model::kCalibDim > 0) Eigen::Map<typename Model::Calib>{params[2 * kS]} = c_i;
  if constexpr (Model::kDynamicCalib) Eigen::Map<typename Model::Calib>{params[2 * kS + 1]} = c_j;

  // The factor itself, in tangent form.
  typename Factor::J_res_state J_xi, J_xj;
  typename Factor::J_res_calib J_ci, J_cj;
  const typename Factor::Residual r_factor = factor.residual(x_i, x_j, c_i, c_j, &J_xi, &J_xj, &J_ci, &J_cj);
  REQUIRE(r_factor.norm() > 1e-2);  // really away from the minimum

  // Residual only, and residual with every Jacobian.
  Eigen::Matrix<double, kR, 1> r0 = Eigen::Matrix<double, kR, 1>::Zero(), r1 = r0;
  REQUIRE(cost.Evaluate(params.data(), r0.data(), nullptr));
  CHECK((r0 - r_factor).norm() < 1e-12 * r_factor.norm());
  std::array<Eigen::Matrix<double, kR, Eigen::Dynamic, Eigen::RowMajor>, kN> J_ambient;
  std::array<double*, kN> jac_ptrs{};
  for (std::size_t k = 0; k < kN; ++k) {
    J_ambient[k].setConstant(kR, Blocks::kAmbientDims[k], std::nan(""));
    jac_ptrs[k] = J_ambient[k].data();
  }
  REQUIRE(cost.Evaluate(params.data(), r1.data(), jac_ptrs.data()));
  CHECK(r1 == r0);
  for (std::size_t k = 0; k < kN; ++k) CHECK(J_ambient[k].allFinite());

  // J_r_xk · PlusJacobian(xk) = the factor's tangent Jacobian columns for block k.
  std::size_t k_block = 0;
  meta::forEach<typename Adapter::Groups>([&](auto t) {
    using G = typename decltype(t)::type;
    const std::size_t k = k_block++;
    Eigen::MatrixXd J_tau;
    if (k < 2 * kS) {
      const auto& J_x = k < kS ? J_xi : J_xj;
      J_tau = J_x.middleCols(Layout::kTangentOffsets[k % kS], G::kTangentDim);
    } else {
      J_tau = (k == 2 * kS) ? Eigen::MatrixXd(J_ci) : Eigen::MatrixXd(J_cj);
    }
    const Eigen::MatrixXd back = J_ambient[k] * cb::plusJacobian<G>(params[k]);
    INFO("block " << k);
    CHECK((back - J_tau).norm() <= 1e-12 * (1 + J_tau.norm()));
  });

  // A subset: only one block's Jacobian requested, the others null — same values.
  for (std::size_t k = 0; k < kN; ++k) {
    std::array<double*, kN> one{};
    Eigen::Matrix<double, kR, Eigen::Dynamic, Eigen::RowMajor> J_one(kR, Blocks::kAmbientDims[k]);
    one[k] = J_one.data();
    REQUIRE(cost.Evaluate(params.data(), r1.data(), one.data()));
    CHECK(J_one == J_ambient[k]);
  }

  // Ceres's GradientChecker, with our manifolds (numeric differences in ambient space, compared on
  // the tangent through PlusJacobian).
  const std::vector<const ceres::Manifold*> manifolds = b.manifolds();
  // GradientChecker differentiates with RIDDERS, whose first step is max(1e-2, 1e-2·|x|) in absolute
  // terms: on a 0.1 m wheel radius that is 10 %, and its numeric d r_θ/d r_L for DiffDrive came out
  // 3311 where CENTRAL and FORWARD differences (Ceres's own), our checker and the analytic value all
  // give −1365. With an initial step of 1e-3 or 1e-4 Ridders agrees; we use 1e-4.
  ceres::NumericDiffOptions nd;
  nd.ridders_relative_initial_step_size = 1e-4;
  {
    const ceres::GradientChecker checker(&cost, &manifolds, nd);
    ceres::GradientChecker::ProbeResults results;
    const bool ok = checker.Probe(params.data(), 1e-6, &results);
    std::string report;
    const int bad = badEntries(results, 1e-6, report);
    INFO("Probe() " << (ok ? "passed" : "failed") << ", max relative error " << results.maximum_relative_error
                    << "\n" << report << results.error_log);
    CHECK(results.return_value);
    CHECK(bad == 0);
  }
  // …and with Ceres's own EigenQuaternionManifold on the SO3 blocks (a different tangent: the
  // ambient Jacobian is a true derivative, so it is right under any on-manifold Plus).
  if constexpr (meta::Contains<lie::SO3d, typename Adapter::Groups>) {
    const ceres::EigenQuaternionManifold eigen_quaternion;
    std::vector<const ceres::Manifold*> theirs = manifolds;
    std::size_t k = 0;
    meta::forEach<typename Adapter::Groups>([&](auto t) {
      if (std::is_same_v<typename decltype(t)::type, lie::SO3d>) theirs[k] = &eigen_quaternion;
      ++k;
    });
    const ceres::GradientChecker checker(&cost, &theirs, nd);
    ceres::GradientChecker::ProbeResults results;
    (void)checker.Probe(params.data(), 1e-6, &results);
    std::string report;
    INFO(report << results.error_log);
    CHECK(results.return_value);
    CHECK(badEntries(results, 1e-6, report) == 0);
  }

  // The shared checker on the whole ambient Jacobian [J_r_x0 … J_r_xN]: numeric differences of the
  // residual at π(y), y the stacked raw coefficients of every block.
  Eigen::Matrix<double, kR, Blocks::kTotalAmbient> J_all;
  for (std::size_t k = 0; k < kN; ++k) J_all.middleCols(Blocks::kOffsets[k], Blocks::kAmbientDims[k]) = J_ambient[k];
  checkJacobian(J_all, [&](const typename Blocks::Ambient& y) {
    Blocks at;
    at.values = Blocks::project(y);
    auto p = at.pointers();
    Eigen::Matrix<double, kR, 1> r = Eigen::Matrix<double, kR, 1>::Zero();
    cost.Evaluate(p.data(), r.data(), nullptr);
    return r;
  }, b.values, {1e-6, 1e-6});
}
