// gnss::PlanarFixFactor: zero at the truth, the whitened offset off it, every Jacobian against the
// shared checker (numeric and autodiff), and the solver's call equal to the generic one.
#include "support/jacobian_check_autodiff.hpp"

#include <wolfpack/plugins/gnss/planar_fix.hpp>
#include <wolfpack/io/noise.hpp>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <cmath>
#include <random>

using namespace wolfpack;
using namespace wolfpack::test;
using gnss::PlanarFixFactor;

TEST_CASE("gnss: the planar fix is zero at the truth and the whitened offset off it", "[gnss][planar]") {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-5.0, 5.0), a(-3.1, 3.1);
  Eigen::Matrix2d cov;
  cov << 0.04, 0.01, 0.01, 0.09;
  for (int k = 0; k < 20; ++k) {
    const lie::R2d p(wolfpack::io::drawVector<2>(u, rng)), l(0.1 * wolfpack::io::drawVector<2>(u, rng));
    const lie::SO2d o(a(rng));
    const double c = std::cos(o.angle()), s = std::sin(o.angle());
    const Eigen::Vector2d antenna = p.coeffs() + Eigen::Vector2d(c * l.coeffs().x() - s * l.coeffs().y(), s * l.coeffs().x() + c * l.coeffs().y());
    const auto f = PlanarFixFactor::fromCovariance(antenna, cov);
    REQUIRE(f);
    CHECK(f->residual(p, o, l).norm() < 1e-12);
    const auto g = PlanarFixFactor::fromCovariance(antenna + Eigen::Vector2d(0.3, -0.2), cov);
    const Eigen::Vector2d r = g->residual(p, o, l);
    CHECK(r.squaredNorm() == Approx(Eigen::Vector2d(-0.3, 0.2).dot(cov.inverse() * Eigen::Vector2d(-0.3, 0.2))).epsilon(1e-12));
  }
  CHECK_FALSE(PlanarFixFactor::fromCovariance(Eigen::Vector2d::Zero(), Eigen::Matrix2d::Zero()));
}

TEST_CASE("gnss: the planar fix's Jacobians, numeric and autodiff", "[gnss][planar][jacobian]") {
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> u(-5.0, 5.0), a(-3.1, 3.1);
  Eigen::Matrix2d cov;
  cov << 0.04, 0.01, 0.01, 0.09;
  for (int k = 0; k < 10; ++k) {
    const lie::R2d p(wolfpack::io::drawVector<2>(u, rng)), l(0.2 * wolfpack::io::drawVector<2>(u, rng));
    const lie::SO2d o(a(rng));
    const auto f = *PlanarFixFactor::fromCovariance(wolfpack::io::drawVector<2>(u, rng), cov);
    Eigen::Vector2d r, J_o;
    Eigen::Matrix2d J_p, J_l;
    REQUIRE(f.evaluate(p, o, l, r, &J_p, &J_o, &J_l));
    checkJacobianAll(J_p, [&](const auto& x) { return f.residual(x, castLike(x, o), castLike(x, l)); }, p);
    checkJacobianAll(J_o, [&](const auto& x) { return f.residual(castLike(x, p), x, castLike(x, l)); }, o);
    checkJacobianAll(J_l, [&](const auto& x) { return f.residual(castLike(x, p), castLike(x, o), x); }, l);
    PlanarFixFactor::Residual r_map;
    PlanarFixFactor::Jacobian<lie::SO2d> M_o;
    const Eigen::Vector2d pv = p.coeffs(), ov = o.coeffs(), lv = l.coeffs();
    REQUIRE(f(lie::Map<const lie::R2d>(pv.data()), lie::Map<const lie::SO2d>(ov.data()), lie::Map<const lie::R2d>(lv.data()),
              r_map, nullptr, &M_o, nullptr));
    CHECK(r_map == r);
    CHECK(M_o == J_o);
  }
}
