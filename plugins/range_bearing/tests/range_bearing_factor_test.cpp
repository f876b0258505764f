// RangeBearing2d and PointLandmark2d: the declared blocks, zero residual at the truth, known residuals
// off it (bearing wrap at ±π included), the inverse model, refusal at zero range, and every Jacobian
// against the shared numeric and autodiff checkers.
#include "range_bearing_fixtures.hpp"
#include "support/jacobian_check_autodiff.hpp"

#include <wolfpack/plugins/range_bearing/point_landmark.hpp>
#include <wolfpack/plugins/range_bearing/range_bearing_factor.hpp>
#include <wolfpack/io/noise.hpp>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <cmath>
#include <numbers>
#include <random>
#include <type_traits>

using namespace wolfpack;
using namespace wolfpack::test;
using wolfpack::test::range_bearing::Scene;
using std::numbers::pi;

namespace {

/// Every Jacobian of f at the scene, each against numeric and autodiff differentiation of the same
/// generic residual; and each one asked alone equals the one asked with all the others.
void checkAllJacobians(const RangeBearing2d& f, const Scene& s) {
  const lie::R2d& p = s.p;
  const lie::SO2d& o = s.o;
  const lie::R2d& ps = s.ps;
  const lie::SO2d& os = s.os;
  const lie::R2d& l = s.l;
  Eigen::Vector2d r;
  Eigen::Matrix2d J_p, J_ps, J_l;
  Eigen::Vector2d J_o, J_os;
  REQUIRE(f.evaluate(p, o, ps, os, l, r, &J_p, &J_o, &J_ps, &J_os, &J_l));
  CHECK(r.isApprox(f.residual(p, o, ps, os, l), 1e-15));

  checkJacobianAll(J_p, [&](const auto& p_) {
    return f.residual(p_, castLike(p_, o), castLike(p_, ps), castLike(p_, os), castLike(p_, l));
  }, p);
  checkJacobianAll(J_o, [&](const auto& o_) {
    return f.residual(castLike(o_, p), o_, castLike(o_, ps), castLike(o_, os), castLike(o_, l));
  }, o);
  checkJacobianAll(J_ps, [&](const auto& ps_) {
    return f.residual(castLike(ps_, p), castLike(ps_, o), ps_, castLike(ps_, os), castLike(ps_, l));
  }, ps);
  checkJacobianAll(J_os, [&](const auto& os_) {
    return f.residual(castLike(os_, p), castLike(os_, o), castLike(os_, ps), os_, castLike(os_, l));
  }, os);
  checkJacobianAll(J_l, [&](const auto& l_) {
    return f.residual(castLike(l_, p), castLike(l_, o), castLike(l_, ps), castLike(l_, os), l_);
  }, l);

  Eigen::Vector2d r1;
  Eigen::Matrix2d J1_p, J1_ps, J1_l;
  Eigen::Vector2d J1_o, J1_os;
  REQUIRE(f.evaluate(p, o, ps, os, l, r1, &J1_p, nullptr, nullptr, nullptr, nullptr));
  REQUIRE(f.evaluate(p, o, ps, os, l, r1, nullptr, &J1_o, nullptr, nullptr, nullptr));
  REQUIRE(f.evaluate(p, o, ps, os, l, r1, nullptr, nullptr, &J1_ps, nullptr, nullptr));
  REQUIRE(f.evaluate(p, o, ps, os, l, r1, nullptr, nullptr, nullptr, &J1_os, nullptr));
  REQUIRE(f.evaluate(p, o, ps, os, l, r1, nullptr, nullptr, nullptr, nullptr, &J1_l));
  CHECK(r1 == r);
  CHECK(J1_p == J_p);
  CHECK(J1_o == J_o);
  CHECK(J1_ps == J_ps);
  CHECK(J1_os == J_os);
  CHECK(J1_l == J_l);
}

Eigen::Matrix2d someSqrtInfo() {
  Eigen::Matrix2d W;
  W << 2.0, 0.0, 0.5, 10.0;
  return W;
}

}  // namespace

TEST_CASE("range_bearing: declarations of the landmark and the factor", "[range_bearing]") {
  STATIC_REQUIRE(std::is_same_v<PointLandmark2d::Keys, meta::TypeList<key::P>>);
  STATIC_REQUIRE(PointLandmark2d::kName == meta::FixedString{"PointLandmark2d"});
  STATIC_REQUIRE(RangeBearing2d::kName == meta::FixedString{"RangeBearing"});
  STATIC_REQUIRE(RangeBearing2d::kResidualDim == 2);
  STATIC_REQUIRE(std::is_same_v<RangeBearing2d::Groups,
                                meta::TypeList<lie::R2d, lie::SO2d, lie::R2d, lie::SO2d, lie::R2d>>);
  STATIC_REQUIRE(std::is_same_v<RangeBearing2d::Blocks,
                                meta::TypeList<FrameBlock<key::P>, FrameBlock<key::O>, SensorBlock<key::ExtrinsicP>,
                                               SensorBlock<key::ExtrinsicO>, LandmarkBlock<PointLandmark2d, key::P>>>);
  STATIC_REQUIRE(TangentFactor<RangeBearing2d, lie::R2d, lie::SO2d, lie::R2d, lie::SO2d, lie::R2d>);
  STATIC_REQUIRE(kFactorFrames<RangeBearing2d> == 1);
  const PointLandmark2d unknown{};
  CHECK(unknown.id == PointLandmark2d::kNoId);
  const PointLandmark2d seven{.id = 7};
  CHECK(seven.id == 7);
}

TEST_CASE("range_bearing: zero residual at the truth, and the inverse model", "[range_bearing]") {
  std::mt19937 rng(5);
  for (int k = 0; k < 20; ++k) {
    const Scene s = test::range_bearing::randomScene(rng);
    const Eigen::Vector2d z = test::range_bearing::measure(s);
    INFO("scene " << k << ", z = " << z.transpose());
    const RangeBearing2d f(z, someSqrtInfo());
    Eigen::Vector2d r;
    REQUIRE(f.evaluate(s.p, s.o, s.ps, s.os, s.l, r));
    CHECK(r.norm() < 1e-12);
    // landmarkFromObservation inverts the model: back to the landmark the scene was built with.
    const Eigen::Vector2d l0 = wolfpack::range_bearing::landmarkFromObservation(s.p, s.o, s.ps, s.os, z);
    CHECK((l0 - s.l.coeffs()).norm() < 1e-12);
  }
}

TEST_CASE("range_bearing: known residual off the truth", "[range_bearing]") {
  std::mt19937 rng(9);
  const Scene s = test::range_bearing::randomScene(rng);
  const Eigen::Vector2d z_true = test::range_bearing::measure(s);
  // Measured 0.1 m farther and 0.05 rad less than predicted: e = h − z = (−0.1, 0.05),
  // r = W e = (2·(−0.1), 0.5·(−0.1) + 10·0.05) = (−0.2, 0.45).
  const RangeBearing2d f(z_true + Eigen::Vector2d(0.1, -0.05), someSqrtInfo());
  Eigen::Vector2d r;
  REQUIRE(f.evaluate(s.p, s.o, s.ps, s.os, s.l, r));
  CHECK(r[0] == Approx(-0.2).margin(1e-12));
  CHECK(r[1] == Approx(0.45).margin(1e-12));

  // The solver's call through views of raw storage gives the same residual and Jacobians.
  const double p[2] = {s.p.coeffs()[0], s.p.coeffs()[1]}, o[2] = {s.o.coeffs()[0], s.o.coeffs()[1]};
  const double ps[2] = {s.ps.coeffs()[0], s.ps.coeffs()[1]}, os[2] = {s.os.coeffs()[0], s.os.coeffs()[1]};
  const double l[2] = {s.l.coeffs()[0], s.l.coeffs()[1]};
  RangeBearing2d::Residual r_map;
  RangeBearing2d::Jacobian<lie::R2d> J_p, J_ps, J_l, K_p, K_ps, K_l;
  RangeBearing2d::Jacobian<lie::SO2d> J_o, J_os, K_o, K_os;
  REQUIRE(f(lie::Map<const lie::R2d>(p), lie::Map<const lie::SO2d>(o), lie::Map<const lie::R2d>(ps),
            lie::Map<const lie::SO2d>(os), lie::Map<const lie::R2d>(l), r_map, &J_p, &J_o, &J_ps, &J_os, &J_l));
  REQUIRE(f.evaluate(s.p, s.o, s.ps, s.os, s.l, r, &K_p, &K_o, &K_ps, &K_os, &K_l));
  CHECK(r_map == r);
  CHECK(J_p == K_p);
  CHECK(J_o == K_o);
  CHECK(J_ps == K_ps);
  CHECK(J_os == K_os);
  CHECK(J_l == K_l);
}

TEST_CASE("range_bearing: the bearing error wraps at ±π", "[range_bearing]") {
  std::mt19937 rng(13);
  const Scene base = test::range_bearing::randomScene(rng);
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  struct Case {
    double bearing_true, bearing_measured, error;  // error = h − z wrapped to (−π, π]
  };
  const Case cases[] = {
      {pi - 0.05, -pi + 0.05, -0.1},  // raw difference 2π − 0.1
      {-pi + 0.05, pi - 0.05, 0.1},   // raw difference −2π + 0.1
      {pi - 1e-9, -pi + 1e-9, -2e-9}, // both at the cut
      {3.0, 3.0, 0.0},
  };
  for (const Case& c : cases) {
    INFO("bearing " << c.bearing_true << ", measured " << c.bearing_measured);
    Scene s = base;
    s.l = lie::R2d(wolfpack::range_bearing::landmarkFromObservation(s.p, s.o, s.ps, s.os, Eigen::Vector2d(2.5, c.bearing_true)));
    const RangeBearing2d f(Eigen::Vector2d(2.5, c.bearing_measured), I);
    Eigen::Vector2d r;
    REQUIRE(f.evaluate(s.p, s.o, s.ps, s.os, s.l, r));
    CHECK(r[0] == Approx(0.0).margin(1e-12));
    CHECK(r[1] == Approx(c.error).margin(1e-12));
    // Jacobians across the cut of atan2: the wrapped error is smooth there.
    checkAllJacobians(RangeBearing2d(Eigen::Vector2d(2.5, c.bearing_measured), someSqrtInfo()), s);
  }
  // A prediction exactly behind the sensor (bearing π) against a measurement of −π is no error.
  Scene s = base;
  s.l = lie::R2d(wolfpack::range_bearing::landmarkFromObservation(s.p, s.o, s.ps, s.os, Eigen::Vector2d(2.0, pi)));
  Eigen::Vector2d r;
  REQUIRE(RangeBearing2d(Eigen::Vector2d(2.0, -pi), I).evaluate(s.p, s.o, s.ps, s.os, s.l, r));
  CHECK(std::abs(r[1]) < 1e-12);
}

TEST_CASE("range_bearing: every Jacobian, numeric and autodiff, at random scenes", "[range_bearing][jacobian]") {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> noise(-0.3, 0.3);
  for (int k = 0; k < 10; ++k) {
    const Scene s = test::range_bearing::randomScene(rng);
    INFO("scene " << k);
    // Off the truth, so that the residual (and the range-error part of J) is not zero.
    const Eigen::Vector2d z = test::range_bearing::measure(s) + wolfpack::io::drawVector<2>(noise, rng);
    Eigen::Matrix2d W;
    W << 1.5 + noise(rng), 0.0, noise(rng), 4.0 + noise(rng);
    checkAllJacobians(RangeBearing2d(z, W), s);
  }
}

TEST_CASE("range_bearing: not evaluable at zero range", "[range_bearing]") {
  std::mt19937 rng(3);
  Scene s = test::range_bearing::randomScene(rng);
  // The landmark at the sensor: l = p + R p_s.
  s.l = lie::R2d(Eigen::Vector2d(s.p.coeffs() + s.o.act(s.ps.coeffs())));
  const RangeBearing2d f(Eigen::Vector2d(1.0, 0.2), Eigen::Matrix2d::Identity());
  Eigen::Vector2d r;
  Eigen::Matrix2d J_p, J_ps, J_l;
  Eigen::Vector2d J_o, J_os;
  CHECK_FALSE(f.evaluate(s.p, s.o, s.ps, s.os, s.l, r, &J_p, &J_o, &J_ps, &J_os, &J_l));
  CHECK(r.array().isNaN().all());
  CHECK_FALSE(f.evaluate(s.p, s.o, s.ps, s.os, s.l, r));
  CHECK(f.residual(s.p, s.o, s.ps, s.os, s.l).array().isNaN().all());
  // Just above kMinRange it evaluates.
  s.l = lie::R2d(Eigen::Vector2d(s.l.coeffs() + s.o.act(s.os.act(Eigen::Vector2d(1e-6, 0.0)))));
  CHECK(f.evaluate(s.p, s.o, s.ps, s.os, s.l, r));
  CHECK(r.allFinite());
}

TEST_CASE("range_bearing: sqrtInformation gives W with Wᵀ W = Σ⁻¹", "[range_bearing]") {
  Eigen::Matrix2d cov;
  cov << 0.04, 0.003, 0.003, 0.0009;
  const auto W = wolfpack::sqrtInformation(cov);
  REQUIRE(W.has_value());
  CHECK((W->transpose() * *W * cov - Eigen::Matrix2d::Identity()).norm() < 1e-12);
  CHECK((*W)(0, 1) == 0.0);  // lower triangular
  Eigen::Matrix2d singular;
  singular << 1.0, 1.0, 1.0, 1.0;
  CHECK_FALSE(wolfpack::sqrtInformation(singular).has_value());
  CHECK_FALSE(wolfpack::sqrtInformation(Eigen::Matrix2d(-Eigen::Matrix2d::Identity())).has_value());
}
