// RangeBearingBiased2d: zero residual at the truth with the bias added to the measured range, the
// bias b(β) = c₀ + c₂ β² exactly in the range error off it, every Jacobian (the calibration's
// included) against the shared numeric and autodiff checkers, and the processor's inverse model
// correcting the range by the sensor's current calibration.
#include "range_bearing_fixtures.hpp"
#include "support/jacobian_check_autodiff.hpp"

#include <wolfpack/plugins/range_bearing/range_bearing_biased.hpp>
#include <wolfpack/io/noise.hpp>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <random>

using namespace wolfpack;
using namespace wolfpack::test;
using wolfpack::test::range_bearing::Scene;

namespace {
Eigen::Matrix2d someW() {
  Eigen::Matrix2d W;
  W << 2.0, 0.0, 0.5, 10.0;
  return W;
}
}  // namespace

TEST_CASE("range_bearing: the biased factor is zero at the truth and off it by W (b, 0)", "[range_bearing]") {
  std::mt19937 rng(21);
  for (int k = 0; k < 20; ++k) {
    const Scene s = test::range_bearing::randomScene(rng);
    const Eigen::Vector2d z = test::range_bearing::measure(s);
    const lie::R2d c(Eigen::Vector2d(0.12, -1.7));
    const double b = 0.12 - 1.7 * z[1] * z[1];
    INFO("scene " << k);
    // A sensor that reads long by b: the factor with the same c explains it exactly.
    const RangeBearingBiased2d f(Eigen::Vector2d(z[0] + b, z[1]), someW());
    CHECK(f.bias(c) == Approx(b).epsilon(1e-14));
    CHECK(f.residual(s.p, s.o, s.ps, s.os, c, s.l).norm() < 1e-12);
    // With no calibration the range error is −b: r = W (−b, 0).
    const Eigen::Vector2d r0 = f.residual(s.p, s.o, s.ps, s.os, lie::R2d(), s.l);
    CHECK((r0 - someW() * Eigen::Vector2d(-b, 0.0)).norm() < 1e-12);
  }
}

TEST_CASE("range_bearing: the biased factor's Jacobians, numeric and autodiff", "[range_bearing][jacobian]") {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> n(-0.2, 0.2);
  for (int k = 0; k < 10; ++k) {
    INFO("scene " << k);
    const Scene s = test::range_bearing::randomScene(rng);
    const Eigen::Vector2d z = test::range_bearing::measure(s) + wolfpack::io::drawVector<2>(n, rng);
    const RangeBearingBiased2d f(z, someW());
    const lie::R2d c(Eigen::Vector2d(1, 5).cwiseProduct(wolfpack::io::drawVector<2>(n, rng)));
    Eigen::Vector2d r;
    Eigen::Matrix2d J_p, J_ps, J_c, J_l;
    Eigen::Vector2d J_o, J_os;
    REQUIRE(f.evaluate(s.p, s.o, s.ps, s.os, c, s.l, r, &J_p, &J_o, &J_ps, &J_os, &J_c, &J_l));
    const auto &p = s.p, &ps = s.ps, &l = s.l;
    const auto &o = s.o, &os = s.os;
    checkJacobianAll(J_p, [&](const auto& x) { return f.residual(x, castLike(x, o), castLike(x, ps), castLike(x, os), castLike(x, c), castLike(x, l)); }, p);
    checkJacobianAll(J_o, [&](const auto& x) { return f.residual(castLike(x, p), x, castLike(x, ps), castLike(x, os), castLike(x, c), castLike(x, l)); }, o);
    checkJacobianAll(J_ps, [&](const auto& x) { return f.residual(castLike(x, p), castLike(x, o), x, castLike(x, os), castLike(x, c), castLike(x, l)); }, ps);
    checkJacobianAll(J_os, [&](const auto& x) { return f.residual(castLike(x, p), castLike(x, o), castLike(x, ps), x, castLike(x, c), castLike(x, l)); }, os);
    checkJacobianAll(J_c, [&](const auto& x) { return f.residual(castLike(x, p), castLike(x, o), castLike(x, ps), castLike(x, os), x, castLike(x, l)); }, c);
    checkJacobianAll(J_l, [&](const auto& x) { return f.residual(castLike(x, p), castLike(x, o), castLike(x, ps), castLike(x, os), castLike(x, c), x); }, l);
    // The solver's call gives the same.
    RangeBearingBiased2d::Residual r_map;
    RangeBearingBiased2d::Jacobian<lie::R2d> M_c;
    const Eigen::Vector2d pv = p.coeffs(), psv = ps.coeffs(), cv = c.coeffs(), lv = l.coeffs();
    const Eigen::Vector2d ov = o.coeffs(), osv = os.coeffs();
    REQUIRE(f(lie::Map<const lie::R2d>(pv.data()), lie::Map<const lie::SO2d>(ov.data()), lie::Map<const lie::R2d>(psv.data()),
              lie::Map<const lie::SO2d>(osv.data()), lie::Map<const lie::R2d>(cv.data()), lie::Map<const lie::R2d>(lv.data()),
              r_map, nullptr, nullptr, nullptr, nullptr, &M_c, nullptr));
    CHECK(r_map == r);
    CHECK(M_c == J_c);
  }
}

TEST_CASE("range_bearing: the biased tracker initializes a landmark from the corrected range", "[range_bearing]") {
  std::mt19937 rng(23);
  const Scene s = test::range_bearing::randomScene(rng);
  const Eigen::Vector2d z = test::range_bearing::measure(s);
  const lie::R2d c(Eigen::Vector2d(0.1, -1.5));
  const double b = 0.1 - 1.5 * z[1] * z[1];
  struct FrameLike {  // the parts of the tree's nodes the policy reads and writes
    struct {
      StateComposite<Space2d, key::P, key::O> state;
    } blocks;
  } frame;
  struct SensorLike {
    struct {
      StateComposite<Space2d, key::ExtrinsicP, key::ExtrinsicO, key::Intrinsics<2>> state;
    } blocks;
  } sensor;
  struct LandmarkLike {
    struct {
      StateComposite<Space2d, key::P> state;
    } blocks;
  } landmark;
  frame.blocks.state.get<key::P>().setValue(s.p);
  frame.blocks.state.get<key::O>().setValue(s.o);
  sensor.blocks.state.get<key::ExtrinsicP>().setValue(s.ps);
  sensor.blocks.state.get<key::ExtrinsicO>().setValue(s.os);
  sensor.blocks.state.get<key::Intrinsics<2>>().setValue(c);
  const RangeBearingObservation obs{.id = 3, .range = z[0] + b, .bearing = z[1]};
  wolfpack::range_bearing::BiasedTrackerPolicy::initialize(frame, sensor, obs, landmark);
  CHECK((landmark.blocks.state.get<key::P>().coeffs() - s.l.coeffs()).norm() < 1e-12);
}
