// gnss::FixFactor: zero at the truth, the right whitened residual away from it, every Jacobian
// against the shared checker (numeric and ceres::Jet autodiff), and through the Ceres adapter:
// GradientChecker, the ambient conversion, and two small solves with known answers.
#include "solver/solver_test_common.hpp"
#include "support/jacobian_check.hpp"
#include "support/jacobian_check_autodiff.hpp"

#include <wolfpack/lie/rn.hpp>
#include <wolfpack/lie/so3.hpp>
#include <wolfpack/plugins/gnss/fix_factor.hpp>
#include <wolfpack/solver/ceres/ambient.hpp>
#include <wolfpack/solver/ceres/cost_function.hpp>
#include <wolfpack/solver/ceres/manifold.hpp>
#include <wolfpack/io/noise.hpp>

#include <ceres/gradient_checker.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <catch2/catch.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <random>
#include <string>
#include <type_traits>
#include <vector>

using namespace wolfpack;
using namespace wolfpack::test;
using gnss::FixFactor;
namespace cb = wolfpack::ceres_backend;

namespace {

struct Point {
  Eigen::Vector3d p;      // p_w_b [m], ENU
  lie::SO3d R;            // R_w_b
  Eigen::Vector3d lever;  // p_b_a [m]
};

Point randomPoint(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  return {Eigen::Vector3d(100, 100, 5).cwiseProduct(wolfpack::io::drawVector<3>(u, rng)),
          lie::SO3d::exp(wolfpack::io::drawVector<3>(u, rng) * 2.5),
          Eigen::Vector3d(0, 0, 1) + Eigen::Vector3d(0.5, 0.5, 0.3).cwiseProduct(wolfpack::io::drawVector<3>(u, rng))};
}

/// A fix covariance that is not diagonal: horizontal 2 cm / 3 cm with correlation, vertical 5 cm.
Eigen::Matrix3d fixCovariance() {
  Eigen::Matrix3d cov;
  cov << 4e-4, 1.5e-4, -1e-4,  //
      1.5e-4, 9e-4, 2e-4,      //
      -1e-4, 2e-4, 25e-4;
  return cov;
}

/// Evaluates the factor through its operator() on Maps of the point.
FixFactor::Residual evaluate(const FixFactor& f, const Point& x, FixFactor::Jacobian<lie::R3d>* J_p = nullptr,
                             FixFactor::Jacobian<lie::SO3d>* J_q = nullptr,
                             FixFactor::Jacobian<lie::R3d>* J_l = nullptr) {
  FixFactor::Residual r;
  const bool ok = f(lie::Map<const lie::R3d>(x.p.data()), lie::Map<const lie::SO3d>(x.R.coeffs().data()),
                    lie::Map<const lie::R3d>(x.lever.data()), r, J_p, J_q, J_l);
  REQUIRE(ok);
  return r;
}

}  // namespace

TEST_CASE("gnss: FixFactor is a factor on P, O of one frame and the sensor's ExtrinsicP", "[gnss][factor]") {
  STATIC_REQUIRE(FixFactor::kName == "GnssFix");
  STATIC_REQUIRE(FixFactor::kResidualDim == 3);
  STATIC_REQUIRE(std::is_same_v<FixFactor::Groups, meta::TypeList<lie::R3d, lie::SO3d, lie::R3d>>);
  STATIC_REQUIRE(std::is_same_v<FixFactor::Blocks, meta::TypeList<FrameBlock<key::P>, FrameBlock<key::O>,
                                                                   SensorBlock<key::ExtrinsicP>>>);
  STATIC_REQUIRE(kFactorFrames<FixFactor> == 1);
  STATIC_REQUIRE(TangentFactor<FixFactor, lie::R3d, lie::SO3d, lie::R3d>);
}

TEST_CASE("gnss: sqrtInformation (the core's, factor/factor.hpp) gives a lower-triangular W with WᵀW = Σ⁻¹, or refuses", "[gnss][factor]") {
  const Eigen::Matrix3d cov = fixCovariance();
  const auto W = wolfpack::sqrtInformation(cov);
  REQUIRE(W);
  CHECK(W->isLowerTriangular(0.0));
  CHECK((W->transpose() * *W * cov - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12);
  const Eigen::Matrix3d iso = Eigen::Matrix3d::Identity() * 0.04;  // 20 cm
  CHECK((*wolfpack::sqrtInformation(iso) - Eigen::Matrix3d::Identity() * 5.0).cwiseAbs().maxCoeff() < 1e-14);
  Eigen::Matrix3d indefinite = cov;
  indefinite(2, 2) = -1e-4;
  CHECK_FALSE(wolfpack::sqrtInformation(indefinite));
  CHECK_FALSE(wolfpack::sqrtInformation(Eigen::Matrix3d(Eigen::Matrix3d::Zero())));
  Eigen::Matrix3d asymmetric = cov;
  asymmetric(0, 1) += 1e-5;
  CHECK_FALSE(wolfpack::sqrtInformation(asymmetric));
  Eigen::Matrix3d nan = cov;
  nan(1, 1) = std::nan("");
  CHECK_FALSE(wolfpack::sqrtInformation(nan));
  CHECK_FALSE(FixFactor::fromCovariance(Eigen::Vector3d::Zero(), indefinite));
}

TEST_CASE("gnss: FixFactor residual is zero at the truth and W(p + R l - z) away from it", "[gnss][factor]") {
  std::mt19937_64 rng(17);
  for (int k = 0; k < 50; ++k) {
    const Point x = randomPoint(rng);
    const Eigen::Vector3d antenna = x.p + x.R.quaternion() * x.lever;  // independent of act()
    const auto f = FixFactor::fromCovariance(antenna, fixCovariance());
    REQUIRE(f);
    CHECK(evaluate(*f, x).cwiseAbs().maxCoeff() < 1e-12 * 50);  // W ≈ 50/m, |antenna| ≈ 100 m: rounding only

    // Off truth: the fix 3 cm east, 1 cm south, 5 cm low of the antenna.
    const Eigen::Vector3d offset(0.03, -0.01, -0.05);
    const auto g = FixFactor::fromCovariance(antenna + offset, fixCovariance());
    const FixFactor::Residual r = evaluate(*g, x);
    CHECK((r - g->sqrt_info * -offset).cwiseAbs().maxCoeff() < 1e-10);
    // The cost is the Mahalanobis distance of the offset.
    CHECK(r.squaredNorm() == Approx(offset.dot(fixCovariance().ldlt().solve(offset))).epsilon(1e-9));
    // operator() evaluates residual<double>().
    CHECK(r == g->residual(x.p, x.R, x.lever));
  }
}

TEST_CASE("gnss: FixFactor Jacobians against the shared checker, numeric and autodiff", "[gnss][factor][jacobian]") {
  std::mt19937_64 rng(29);
  std::vector<Point> points;
  for (int k = 0; k < 20; ++k) points.push_back(randomPoint(rng));
  points.push_back({Eigen::Vector3d(1, 2, 3), lie::SO3d::identity(), Eigen::Vector3d::Zero()});  // no lever: J_q = 0
  points.push_back({Eigen::Vector3d(0, 0, 0), lie::SO3d::exp(Eigen::Vector3d(0, 0, 3.1)), Eigen::Vector3d(0.2, 0, 0)});
  for (const Point& x : points) {
    const auto f = FixFactor::fromCovariance(x.p + Eigen::Vector3d(0.1, -0.2, 0.3), fixCovariance());
    REQUIRE(f);
    FixFactor::Jacobian<lie::R3d> J_p, J_l;
    FixFactor::Jacobian<lie::SO3d> J_q;
    const FixFactor::Residual r = evaluate(*f, x, &J_p, &J_q, &J_l);
    checkJacobianAll(J_p, [&](const auto& p_) { return f->residual(p_, castLike(p_, x.R), castLike(p_, x.lever)); }, x.p);
    checkJacobianAll(J_q, [&](const auto& q_) { return f->residual(castLike(q_, x.p), q_, castLike(q_, x.lever)); }, x.R);
    checkJacobianAll(J_l, [&](const auto& l_) { return f->residual(castLike(l_, x.p), castLike(l_, x.R), l_); }, x.lever);
    // The same through operator() on Maps (numeric only: operator() is double).
    checkJacobian(J_q, [&](const lie::SO3d& q_) { return evaluate(*f, {x.p, q_, x.lever}); }, x.R);
    // Each Jacobian alone is the same as all together, and the residual does not depend on which.
    FixFactor::Jacobian<lie::R3d> J_p1, J_l1;
    FixFactor::Jacobian<lie::SO3d> J_q1;
    CHECK(evaluate(*f, x, &J_p1) == r);
    CHECK(evaluate(*f, x, nullptr, &J_q1) == r);
    CHECK(evaluate(*f, x, nullptr, nullptr, &J_l1) == r);
    CHECK(J_p1 == J_p);
    CHECK(J_q1 == J_q);
    CHECK(J_l1 == J_l);
  }
}

TEST_CASE("gnss: FixFactor through the Ceres adapter, GradientChecker and the ambient Jacobian", "[gnss][factor][ceres]") {
  using Cost = cb::CostFunctionOf<FixFactor>;
  STATIC_REQUIRE(std::is_same_v<Cost, cb::CostFunction<FixFactor, lie::R3d, lie::SO3d, lie::R3d>>);
  std::mt19937_64 rng(41);
  for (int k = 0; k < 10; ++k) {
    const Point x = randomPoint(rng);
    const auto f = FixFactor::fromCovariance(x.p + x.R.act(x.lever) + Eigen::Vector3d(0.05, 0.02, -0.1), fixCovariance());
    REQUIRE(f);
    const Cost cost(*f);
    REQUIRE(cost.num_residuals() == 3);
    Eigen::Vector3d p = x.p, l = x.lever;
    Eigen::Vector4d q = x.R.coeffs();
    const double* params[] = {p.data(), q.data(), l.data()};

    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> A_p, A_l;
    Eigen::Matrix<double, 3, 4, Eigen::RowMajor> A_q;
    double* jacobians[] = {A_p.data(), A_q.data(), A_l.data()};
    Eigen::Vector3d r;
    REQUIRE(cost.Evaluate(params, r.data(), jacobians));
    FixFactor::Jacobian<lie::R3d> J_p, J_l;
    FixFactor::Jacobian<lie::SO3d> J_q;
    CHECK(r == evaluate(*f, x, &J_p, &J_q, &J_l));
    // J_r_x · PlusJacobian(x) gives back the factor's tangent Jacobians.
    CHECK((A_p * cb::plusJacobian<lie::R3d>(p.data()) - J_p).cwiseAbs().maxCoeff() < 1e-12 * (1 + J_p.norm()));
    CHECK((A_q * cb::plusJacobian<lie::SO3d>(q.data()) - J_q).cwiseAbs().maxCoeff() < 1e-12 * (1 + J_q.norm()));
    CHECK((A_l * cb::plusJacobian<lie::R3d>(l.data()) - J_l).cwiseAbs().maxCoeff() < 1e-12 * (1 + J_l.norm()));

    // Ceres's own check: numeric differences in ambient space, compared on the tangent.
    const cb::LieManifold<lie::SO3d> so3;
    const std::vector<const ceres::Manifold*> manifolds = {nullptr, &so3, nullptr};
    const ceres::GradientChecker checker(&cost, &manifolds, ceres::NumericDiffOptions{});
    ceres::GradientChecker::ProbeResults results;
    const bool ok = checker.Probe(params, 1e-7, &results);
    INFO(results.error_log);
    CHECK(results.return_value);
    CHECK(ok);
  }
}

TEST_CASE("gnss: Ceres solves with FixFactor — a position from 100 m off, a lever arm from fixes at many headings",
          "[gnss][factor][ceres][solve]") {
  std::mt19937_64 rng(53);
  std::normal_distribution<double> noise(0, 1);
  ceres::Solver::Options options;
  options.max_num_iterations = 50;
  options.function_tolerance = 1e-16;
  options.gradient_tolerance = 1e-16;
  options.parameter_tolerance = 1e-16;

  SECTION("the body position, orientation and lever arm held") {
    const Point x = randomPoint(rng);
    const Eigen::Vector3d z = x.p + x.R.act(x.lever);
    Eigen::Vector3d p = x.p + Eigen::Vector3d(100, -60, 20);
    Eigen::Vector4d q = x.R.coeffs();
    Eigen::Vector3d l = x.lever;
    ceres::Problem problem;
    problem.AddResidualBlock(new cb::CostFunctionOf<FixFactor>(*FixFactor::fromCovariance(z, fixCovariance())),
                             nullptr, p.data(), q.data(), l.data());
    problem.SetManifold(q.data(), new cb::LieManifold<lie::SO3d>);
    problem.SetParameterBlockConstant(q.data());
    problem.SetParameterBlockConstant(l.data());
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    INFO(summary.FullReport());
    CHECK(summary.IsSolutionUsable());
    CHECK((p - x.p).norm() < 1e-9);  // linear in p: exact up to rounding
  }

  SECTION("the lever arm, poses known at 40 headings, noisy fixes: Ceres = the closed-form least squares") {
    const Eigen::Vector3d lever_true(0.35, -0.2, 1.1);
    const Eigen::Matrix3d cov = fixCovariance();
    const Eigen::Matrix3d L = cov.llt().matrixL();
    std::vector<Point> poses;
    std::vector<Eigen::Vector3d> fixes;
    for (int k = 0; k < 40; ++k) {
      const double yaw = 2 * 3.141592653589793 * k / 40, roll = 0.2 * std::sin(0.7 * k), pitch = 0.15 * std::cos(1.3 * k);
      const lie::SO3d R(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                           Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                           Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX())));
      const Eigen::Vector3d p(10 * std::cos(0.1 * k), 5 * k * 0.1, 0.2 * std::sin(0.3 * k));
      poses.push_back({p, R, lever_true});
      fixes.push_back(p + R.act(lever_true) + L * wolfpack::io::drawVector<3>(noise, rng));
    }
    // Closed form: Σ Rₖᵀ Σ⁻¹ Rₖ l = Σ Rₖᵀ Σ⁻¹ (zₖ − pₖ).
    const Eigen::Matrix3d info = cov.inverse();
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const Eigen::Matrix3d R = poses[k].R.rotation();
      H += R.transpose() * info * R;
      b += R.transpose() * info * (fixes[k] - poses[k].p);
    }
    const Eigen::Vector3d lever_ls = H.ldlt().solve(b);

    ceres::Problem problem;
    Eigen::Vector3d lever(0, 0, 0);  // start at the body origin
    std::vector<Eigen::Vector3d> ps(poses.size());
    std::vector<Eigen::Vector4d> qs(poses.size());
    for (std::size_t k = 0; k < poses.size(); ++k) {
      ps[k] = poses[k].p;
      qs[k] = poses[k].R.coeffs();
      problem.AddResidualBlock(new cb::CostFunctionOf<FixFactor>(*FixFactor::fromCovariance(fixes[k], cov)), nullptr,
                               ps[k].data(), qs[k].data(), lever.data());
      problem.SetManifold(qs[k].data(), new cb::LieManifold<lie::SO3d>);
      problem.SetParameterBlockConstant(ps[k].data());
      problem.SetParameterBlockConstant(qs[k].data());
    }
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    INFO(summary.FullReport());
    CHECK(summary.IsSolutionUsable());
    CHECK((lever - lever_ls).norm() < 1e-9);
    // And the estimate is where the noise allows: σ(l) = √diag(H⁻¹) ≈ 1 cm here; 5σ.
    const Eigen::Vector3d sigma = H.inverse().diagonal().cwiseSqrt();
    CHECK(((lever - lever_true).array().abs() < 5 * sigma.array()).all());
  }
}
