// PointFeature2d: zero residual at the truth (the point measured with plain rotation matrices), a
// known residual off it, every Jacobian against the shared numeric and autodiff checkers, and
// Ceres's GradientChecker through the adapter.
#include "support/jacobian_check_autodiff.hpp"

#include <wolfpack/lie/rn.hpp>
#include <wolfpack/lie/so2.hpp>
#include <wolfpack/plugins/point_features/point_feature_factor.hpp>
#include <wolfpack/solver/ceres/cost_function.hpp>
#include <wolfpack/solver/ceres/manifold.hpp>
#include <wolfpack/io/noise.hpp>

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace wolfpack;
using namespace wolfpack::test;

namespace {

Eigen::Matrix2d rot(double a) {
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R;
}

struct Scene {
  lie::R2d p_i, p_j;
  lie::SO2d o_i, o_j;
  Eigen::Vector2d point;  // in the world
  Eigen::Vector2d zi() const { return rot(o_i.angle()).transpose() * (point - p_i.coeffs()); }
  Eigen::Vector2d zj() const { return rot(o_j.angle()).transpose() * (point - p_j.coeffs()); }
};

Scene randomScene(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0), a(-3.1, 3.1);
  return {lie::R2d(wolfpack::io::drawVector<2>(u, rng)), lie::R2d(wolfpack::io::drawVector<2>(u, rng)), lie::SO2d(a(rng)),
          lie::SO2d(a(rng)), wolfpack::io::drawVector<2>(u, rng)};
}

Eigen::Matrix2d someW() {
  Eigen::Matrix2d W;
  W << 3.0, 0.0, -0.7, 5.0;
  return W;
}

template <class G>
std::array<double, G::kAmbientDim> storage(const G& g) {
  std::array<double, G::kAmbientDim> a{};
  Eigen::Map<typename G::Coeffs>{a.data()} = g.coeffs();
  return a;
}

}  // namespace

TEST_CASE("feature_tracker: PointFeature2d is zero at the truth and known off it", "[point_features]") {
  std::mt19937 rng(2);
  for (int k = 0; k < 10; ++k) {
    const Scene s = randomScene(rng);
    const PointFeature2d f(s.zi(), s.zj(), someW());
    CHECK(f.residual(s.p_i, s.o_i, s.p_j, s.o_j).norm() < 1e-12);
    // z_j measured 0.1 m off along x: r = W · (−0.1, 0).
    const PointFeature2d g(s.zi(), s.zj() + Eigen::Vector2d(0.1, 0.0), someW());
    CHECK((g.residual(s.p_i, s.o_i, s.p_j, s.o_j) - someW() * Eigen::Vector2d(-0.1, 0.0)).norm() < 1e-12);
  }
}

TEST_CASE("feature_tracker: PointFeature2d Jacobians, numeric and autodiff", "[point_features][jacobian]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> n(-0.3, 0.3);
  for (int k = 0; k < 10; ++k) {
    INFO("scene " << k);
    const Scene s = randomScene(rng);
    const Eigen::Vector2d nj = wolfpack::io::drawVector<2>(n, rng), ni = wolfpack::io::drawVector<2>(n, rng);
    const PointFeature2d f(s.zi() + ni, s.zj() + nj, someW());
    Eigen::Vector2d r;
    Eigen::Matrix2d J_pi, J_pj;
    Eigen::Vector2d J_oi, J_oj;
    REQUIRE(f.evaluate(s.p_i, s.o_i, s.p_j, s.o_j, r, &J_pi, &J_oi, &J_pj, &J_oj));
    checkJacobianAll(J_pi, [&](const auto& x) { return f.residual(x, castLike(x, s.o_i), castLike(x, s.p_j), castLike(x, s.o_j)); }, s.p_i);
    checkJacobianAll(J_oi, [&](const auto& x) { return f.residual(castLike(x, s.p_i), x, castLike(x, s.p_j), castLike(x, s.o_j)); }, s.o_i);
    checkJacobianAll(J_pj, [&](const auto& x) { return f.residual(castLike(x, s.p_i), castLike(x, s.o_i), x, castLike(x, s.o_j)); }, s.p_j);
    checkJacobianAll(J_oj, [&](const auto& x) { return f.residual(castLike(x, s.p_i), castLike(x, s.o_i), castLike(x, s.p_j), x); }, s.o_j);
    // Asked one at a time, and through the solver's call on raw storage: the same values.
    Eigen::Matrix2d K_pi, K_pj;
    Eigen::Vector2d K_oi, K_oj, r1;
    REQUIRE(f.evaluate(s.p_i, s.o_i, s.p_j, s.o_j, r1, &K_pi, nullptr, nullptr, nullptr));
    REQUIRE(f.evaluate(s.p_i, s.o_i, s.p_j, s.o_j, r1, nullptr, &K_oi, nullptr, nullptr));
    REQUIRE(f.evaluate(s.p_i, s.o_i, s.p_j, s.o_j, r1, nullptr, nullptr, &K_pj, nullptr));
    REQUIRE(f.evaluate(s.p_i, s.o_i, s.p_j, s.o_j, r1, nullptr, nullptr, nullptr, &K_oj));
    CHECK(r1 == r);
    CHECK(K_pi == J_pi);
    CHECK(K_oi == J_oi);
    CHECK(K_pj == J_pj);
    CHECK(K_oj == J_oj);
    const auto pi = storage(s.p_i), oi = storage(s.o_i), pj = storage(s.p_j), oj = storage(s.o_j);
    PointFeature2d::Residual r_map;
    PointFeature2d::Jacobian<lie::R2d> M_pi, M_pj;
    PointFeature2d::Jacobian<lie::SO2d> M_oi, M_oj;
    REQUIRE(f(lie::Map<const lie::R2d>(pi.data()), lie::Map<const lie::SO2d>(oi.data()), lie::Map<const lie::R2d>(pj.data()),
              lie::Map<const lie::SO2d>(oj.data()), r_map, &M_pi, &M_oi, &M_pj, &M_oj));
    CHECK(r_map == r);
    CHECK(M_pi == J_pi);
    CHECK(M_oi == J_oi);
    CHECK(M_pj == J_pj);
    CHECK(M_oj == J_oj);
  }
}

TEST_CASE("feature_tracker: PointFeature2d Ceres cost function passes GradientChecker", "[point_features][ceres]") {
  namespace cb = wolfpack::ceres_backend;
  using Cost = cb::CostFunctionOf<PointFeature2d>;
  std::mt19937 rng(4);
  for (int k = 0; k < 5; ++k) {
    const Scene s = randomScene(rng);
    const Cost cost(PointFeature2d(s.zi(), s.zj() + Eigen::Vector2d(0.2, -0.1), someW()));
    REQUIRE(cost.num_residuals() == 2);
    REQUIRE(cost.parameter_block_sizes() == std::vector<int>{2, 2, 2, 2});
    auto pi = storage(s.p_i), oi = storage(s.o_i), pj = storage(s.p_j), oj = storage(s.o_j);
    const double* params[] = {pi.data(), oi.data(), pj.data(), oj.data()};
    const cb::LieManifold<lie::SO2d> so2;
    const std::vector<const ceres::Manifold*> manifolds{nullptr, &so2, nullptr, &so2};
    ceres::NumericDiffOptions nd;
    nd.ridders_relative_initial_step_size = 1e-4;
    const ceres::GradientChecker checker(&cost, &manifolds, nd);
    ceres::GradientChecker::ProbeResults results;
    (void)checker.Probe(params, 1e-6, &results);
    INFO("scene " << k << "\n" << results.error_log);
    REQUIRE(results.return_value);
    REQUIRE(results.local_jacobians.size() == 4);
    for (std::size_t b = 0; b < results.local_jacobians.size(); ++b) {
      const JacobianComparison c = compareJacobians(results.local_jacobians[b], results.local_numeric_jacobians[b], 1e-6,
                                                    "GradientChecker numeric");
      INFO("block " << b << "\n" << c.report);
      CHECK(c.ok);
    }
  }
}
