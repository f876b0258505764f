// RangeBearing2d through the Ceres adapter (CostFunctionOf): Ceres's GradientChecker with LieManifold
// on the SO2 blocks (its numeric Jacobians read with the shared checker's rule), and two small solves — a landmark from three fixed frames, and a frame pose from
// three fixed landmarks — that recover the truth from a perturbed start.
#include "range_bearing_fixtures.hpp"
#include "support/jacobian_check.hpp"

#include <wolfpack/lie/rn.hpp>
#include <wolfpack/lie/so2.hpp>
#include <wolfpack/plugins/range_bearing/range_bearing_factor.hpp>
#include <wolfpack/solver/ceres/cost_function.hpp>
#include <wolfpack/solver/ceres/manifold.hpp>

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <random>
#include <vector>

using namespace wolfpack;
using wolfpack::test::range_bearing::Scene;
namespace cb = wolfpack::ceres_backend;
using Cost = cb::CostFunctionOf<RangeBearing2d>;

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

Eigen::Matrix2d sqrtInfo() {
  const auto W = wolfpack::sqrtInformation(Eigen::Matrix2d(Eigen::Vector2d(0.01, 1e-4).asDiagonal()));
  REQUIRE(W.has_value());
  return *W;
}

/// A block's storage (coefficients copied out of a group value).
template <class G>
std::array<double, G::kAmbientDim> storage(const G& g) {
  std::array<double, G::kAmbientDim> a{};
  Eigen::Map<typename G::Coeffs>{a.data()} = g.coeffs();
  return a;
}

}  // namespace

TEST_CASE("range_bearing: Ceres cost function passes GradientChecker", "[range_bearing][ceres]") {
  std::mt19937 rng(31);
  for (int k = 0; k < 5; ++k) {
    const Scene s = test::range_bearing::randomScene(rng);
    const Cost cost(RangeBearing2d(test::range_bearing::measure(s) + Eigen::Vector2d(0.2, -0.1), sqrtInfo()));
    REQUIRE(cost.num_residuals() == 2);
    REQUIRE(cost.parameter_block_sizes() == std::vector<int>{2, 2, 2, 2, 2});
    auto p = storage(s.p), o = storage(s.o), ps = storage(s.ps), os = storage(s.os), l = storage(s.l);
    const double* params[] = {p.data(), o.data(), ps.data(), os.data(), l.data()};
    const cb::LieManifold<lie::SO2d> so2;
    const std::vector<const ceres::Manifold*> manifolds{nullptr, &so2, nullptr, &so2, nullptr};
    // GradientChecker differentiates with RIDDERS from an initial step of 1e-2·|x| (4 cm on a 4 m
    // coordinate, where the bearing curves); 1e-4, as tests/solver/motion_cost_test.cpp does.
    ceres::NumericDiffOptions nd;
    nd.ridders_relative_initial_step_size = 1e-4;
    const ceres::GradientChecker checker(&cost, &manifolds, nd);
    ceres::GradientChecker::ProbeResults results;
    (void)checker.Probe(params, 1e-6, &results);
    INFO("scene " << k << "\n" << results.error_log);
    REQUIRE(results.return_value);
    // Probe's own verdict is relative only, and d range/dθ_s is structurally zero (rotating the sensor
    // keeps the distance): ~1e-15 analytic against ~1e-13 numeric fails it although both are zero. So
    // Probe's tangent Jacobians (Ceres's numeric ones, and ours through the adapter and PlusJacobian)
    // are compared with the shared checker's rule, |a − n| ≤ 1e-6·max(1, max|n|).
    REQUIRE(results.local_jacobians.size() == 5);
    for (std::size_t b = 0; b < results.local_jacobians.size(); ++b) {
      const test::JacobianComparison c = test::compareJacobians(
          results.local_jacobians[b], results.local_numeric_jacobians[b], 1e-6, "GradientChecker numeric");
      INFO("block " << b << "\n" << c.report);
      CHECK(c.ok);
    }
  }
}

TEST_CASE("range_bearing: Ceres solve recovers a landmark from three frames", "[range_bearing][ceres][solve]") {
  std::mt19937 rng(41);
  const Scene s0 = test::range_bearing::randomScene(rng);
  const lie::R2d l_true = s0.l;
  // Three frames around the landmark, the same sensor mounting; all of them fixed.
  struct FrameBlocks {
    std::array<double, 2> p, o;
  };
  std::array<FrameBlocks, 3> frames;
  std::array<double, 2> ps = storage(s0.ps), os = storage(s0.os);
  std::vector<Eigen::Vector2d> z;
  for (int i = 0; i < 3; ++i) {
    Scene s = s0;
    s.p = lie::R2d(Eigen::Vector2d(s0.l.coeffs() + 3.0 * Eigen::Vector2d(std::cos(2.1 * i), std::sin(2.1 * i))));
    s.o = lie::SO2d(0.4 + 1.9 * i);
    frames[i] = {storage(s.p), storage(s.o)};
    z.push_back(test::range_bearing::measure(s));
  }
  // The first estimate: the inverse model on a measurement 0.5 m and 0.3 rad off.
  const lie::R2d p0(Eigen::Vector2d(frames[0].p[0], frames[0].p[1]));
  const lie::SO2d o0(Eigen::Vector2d(frames[0].o[0], frames[0].o[1]));
  const Eigen::Vector2d z0_off = z[0] + Eigen::Vector2d(0.5, 0.3);
  std::array<double, 2> l =
      storage(lie::R2d(wolfpack::range_bearing::landmarkFromObservation(p0, o0, s0.ps, s0.os, z0_off)));
  const double start_error = (Eigen::Vector2d(l[0], l[1]) - l_true.coeffs()).norm();
  REQUIRE(start_error > 0.5);

  ceres::Problem problem;
  for (int i = 0; i < 3; ++i) {
    problem.AddResidualBlock(new Cost(RangeBearing2d(z[i], sqrtInfo())), nullptr, frames[i].p.data(),
                             frames[i].o.data(), ps.data(), os.data(), l.data());
    problem.SetManifold(frames[i].o.data(), new cb::LieManifold<lie::SO2d>);
    problem.SetParameterBlockConstant(frames[i].p.data());
    problem.SetParameterBlockConstant(frames[i].o.data());
  }
  problem.SetManifold(os.data(), new cb::LieManifold<lie::SO2d>);
  problem.SetParameterBlockConstant(ps.data());
  problem.SetParameterBlockConstant(os.data());
  ceres::Solver::Summary summary;
  ceres::Solve(denseOptions(), &problem, &summary);
  INFO(summary.FullReport());
  REQUIRE(summary.IsSolutionUsable());
  CHECK(summary.termination_type == ceres::CONVERGENCE);
  CHECK((Eigen::Vector2d(l[0], l[1]) - l_true.coeffs()).norm() < 1e-9);
  CHECK(summary.final_cost < 1e-16);
}

TEST_CASE("range_bearing: Ceres solve recovers a frame pose from three landmarks", "[range_bearing][ceres][solve]") {
  std::mt19937 rng(43);
  const Scene s0 = test::range_bearing::randomScene(rng);
  std::array<std::array<double, 2>, 3> landmarks;
  std::vector<Eigen::Vector2d> z;
  for (int i = 0; i < 3; ++i) {
    Scene s = s0;
    s.l = lie::R2d(Eigen::Vector2d(s0.p.coeffs() + (2.0 + i) * Eigen::Vector2d(std::cos(2.0 * i + 0.3), std::sin(2.0 * i + 0.3))));
    landmarks[i] = storage(s.l);
    z.push_back(test::range_bearing::measure(s));
  }
  // Start 0.4 m and 0.3 rad off.
  std::array<double, 2> p = storage(lie::R2d(Eigen::Vector2d(s0.p.coeffs() + Eigen::Vector2d(0.4, -0.3))));
  std::array<double, 2> o = storage(s0.o.plus(Eigen::Matrix<double, 1, 1>(0.3)));
  std::array<double, 2> ps = storage(s0.ps), os = storage(s0.os);

  ceres::Problem problem;
  for (int i = 0; i < 3; ++i) {
    problem.AddResidualBlock(new Cost(RangeBearing2d(z[i], sqrtInfo())), nullptr, p.data(), o.data(), ps.data(),
                             os.data(), landmarks[i].data());
    problem.SetParameterBlockConstant(landmarks[i].data());
  }
  problem.SetManifold(o.data(), new cb::LieManifold<lie::SO2d>);
  problem.SetManifold(os.data(), new cb::LieManifold<lie::SO2d>);
  problem.SetParameterBlockConstant(ps.data());
  problem.SetParameterBlockConstant(os.data());
  ceres::Solver::Summary summary;
  ceres::Solve(denseOptions(), &problem, &summary);
  INFO(summary.FullReport());
  REQUIRE(summary.IsSolutionUsable());
  CHECK(summary.termination_type == ceres::CONVERGENCE);
  CHECK((Eigen::Vector2d(p[0], p[1]) - s0.p.coeffs()).norm() < 1e-9);
  CHECK(std::abs(lie::SO2d(Eigen::Vector2d(o[0], o[1])).minus(s0.o)[0]) < 1e-9);
  CHECK(summary.final_cost < 1e-16);
}
