// RelativePose<Space2d/3d> and ChordalRelativePose (SE-Sync's cost): zero residual at the truth (measurement computed with plain matrices),
// a known residual off it, and every Jacobian against the shared numeric and autodiff checkers;
// relative_pose::relativePose() is the residual at z = identity, W = I.
#include "support/jacobian_check_autodiff.hpp"

#include <wolfpack/lie/rn.hpp>
#include <wolfpack/lie/so2.hpp>
#include <wolfpack/lie/so3.hpp>
#include <wolfpack/plugins/relative_pose/chordal_relative_pose.hpp>
#include <wolfpack/plugins/relative_pose/relative_pose_factor.hpp>
#include <wolfpack/io/noise.hpp>

#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <random>

using namespace wolfpack;
using namespace wolfpack::test;

namespace {

template <class Space>
struct Poses {
  KeyGroup<key::P, Space> p_i, p_j;
  KeyGroup<key::O, Space> o_i, o_j;
};

Poses<Space2d> random2d(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0), a(-3.1, 3.1);
  return {lie::R2d(wolfpack::io::drawVector<2>(u, rng)), lie::R2d(wolfpack::io::drawVector<2>(u, rng)), lie::SO2d(a(rng)),
          lie::SO2d(a(rng))};
}
Poses<Space3d> random3d(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0), a(-1.0, 1.0);
  return {lie::R3d(wolfpack::io::drawVector<3>(u, rng)), lie::R3d(wolfpack::io::drawVector<3>(u, rng)),
          lie::SO3d::exp(wolfpack::io::drawVector<3>(a, rng)), lie::SO3d::exp(wolfpack::io::drawVector<3>(a, rng))};
}

// The reference measurement: frame j in frame i with explicit rotation matrices.
Eigen::Vector2d zp2d(const Poses<Space2d>& s) {
  const double c = std::cos(s.o_i.angle()), n = std::sin(s.o_i.angle());
  Eigen::Matrix2d R;
  R << c, -n, n, c;
  return R.transpose() * (s.p_j.coeffs() - s.p_i.coeffs());
}

// Any factor with RelativePose's evaluate() (RelativePose, ChordalRelativePose).
template <class F, class Space>
void checkAllJacobians(const F& f, const Poses<Space>& s) {
  Eigen::Matrix<double, F::kR, 1> r;
  typename F::template JP<double> J_pi, J_pj;
  typename F::template JO<double> J_oi, J_oj;
  REQUIRE(f.evaluate(s.p_i, s.o_i, s.p_j, s.o_j, r, &J_pi, &J_oi, &J_pj, &J_oj));
  CHECK(r.isApprox(f.residual(s.p_i, s.o_i, s.p_j, s.o_j), 1e-15));
  checkJacobianAll(J_pi, [&](const auto& x) {
    return f.residual(x, castLike(x, s.o_i), castLike(x, s.p_j), castLike(x, s.o_j));
  }, s.p_i);
  checkJacobianAll(J_oi, [&](const auto& x) {
    return f.residual(castLike(x, s.p_i), x, castLike(x, s.p_j), castLike(x, s.o_j));
  }, s.o_i);
  checkJacobianAll(J_pj, [&](const auto& x) {
    return f.residual(castLike(x, s.p_i), castLike(x, s.o_i), x, castLike(x, s.o_j));
  }, s.p_j);
  checkJacobianAll(J_oj, [&](const auto& x) {
    return f.residual(castLike(x, s.p_i), castLike(x, s.o_i), castLike(x, s.p_j), x);
  }, s.o_j);
  // Each Jacobian asked alone equals the one asked with the others; the solver's call agrees.
  typename F::template JP<double> K_pi, K_pj;
  typename F::template JO<double> K_oi, K_oj;
  Eigen::Matrix<double, F::kR, 1> r1;
  REQUIRE(f.evaluate(s.p_i, s.o_i, s.p_j, s.o_j, r1, &K_pi, nullptr, nullptr, nullptr));
  REQUIRE(f.evaluate(s.p_i, s.o_i, s.p_j, s.o_j, r1, nullptr, &K_oi, nullptr, nullptr));
  REQUIRE(f.evaluate(s.p_i, s.o_i, s.p_j, s.o_j, r1, nullptr, nullptr, &K_pj, nullptr));
  REQUIRE(f.evaluate(s.p_i, s.o_i, s.p_j, s.o_j, r1, nullptr, nullptr, nullptr, &K_oj));
  CHECK(r1 == r);
  CHECK(K_pi == J_pi);
  CHECK(K_oi == J_oi);
  CHECK(K_pj == J_pj);
  CHECK(K_oj == J_oj);
  typename F::Residual r_map;
  typename F::template Jacobian<typename F::PGroup> M_pi, M_pj;
  typename F::template Jacobian<typename F::OGroup> M_oi, M_oj;
  const auto pi = s.p_i.coeffs().eval(), pj = s.p_j.coeffs().eval();
  const auto oi = s.o_i.coeffs().eval(), oj = s.o_j.coeffs().eval();
  REQUIRE(f(lie::Map<const typename F::PGroup>(pi.data()), lie::Map<const typename F::OGroup>(oi.data()),
            lie::Map<const typename F::PGroup>(pj.data()), lie::Map<const typename F::OGroup>(oj.data()), r_map, &M_pi,
            &M_oi, &M_pj, &M_oj));
  CHECK(r_map == r);
  CHECK(M_pi == J_pi);
  CHECK(M_oi == J_oi);
  CHECK(M_pj == J_pj);
  CHECK(M_oj == J_oj);
}

Eigen::Matrix3d someW2d() {
  Eigen::Matrix3d W;
  W << 2.0, 0.0, 0.0, 0.5, 3.0, 0.0, -0.3, 0.2, 10.0;
  return W;
}

}  // namespace

TEST_CASE("loop_closure: RelativePose 2D is zero at the truth and known off it", "[relative_pose]") {
  std::mt19937 rng(5);
  for (int k = 0; k < 10; ++k) {
    const Poses<Space2d> s = random2d(rng);
    const RelativePose<Space2d> f(zp2d(s), lie::SO2d(s.o_j.angle() - s.o_i.angle()), someW2d());
    CHECK(f.residual(s.p_i, s.o_i, s.p_j, s.o_j).norm() < 1e-12);
    // relativePose() gives the measurement itself.
    const Eigen::Vector3d z = relative_pose::relativePose<Space2d>(s.p_i, s.o_i, s.p_j, s.o_j);
    CHECK((z.head<2>() - f.z_p).norm() < 1e-12);
    CHECK(std::abs(lie::SO2d(z[2]).minus(f.R_z)[0]) < 1e-12);
    // Off by (0.1, −0.2) in position and 0.05 rad: r = W (−0.1, 0.2, −0.05)... for a measurement
    // z + (0.1, −0.2, 0.05), the error is q − z_p = (−0.1, 0.2) and Log(R_zᵀ D) = −0.05.
    const RelativePose<Space2d> g(f.z_p + Eigen::Vector2d(0.1, -0.2), f.R_z.compose(lie::SO2d(0.05)), someW2d());
    const Eigen::Vector3d r = g.residual(s.p_i, s.o_i, s.p_j, s.o_j);
    CHECK((r - someW2d() * Eigen::Vector3d(-0.1, 0.2, -0.05)).norm() < 1e-12);
  }
}

TEST_CASE("loop_closure: RelativePose 3D is zero at the truth", "[relative_pose]") {
  std::mt19937 rng(6);
  for (int k = 0; k < 10; ++k) {
    const Poses<Space3d> s = random3d(rng);
    const Eigen::Matrix3d Ri = s.o_i.matrix(), Rj = s.o_j.matrix();
    const Eigen::Vector3d zp = Ri.transpose() * (s.p_j.coeffs() - s.p_i.coeffs());
    const lie::SO3d Rz(Eigen::Matrix3d(Ri.transpose() * Rj));
    const RelativePose<Space3d> f(zp, Rz, Eigen::Matrix<double, 6, 6>::Identity());
    CHECK(f.residual(s.p_i, s.o_i, s.p_j, s.o_j).norm() < 1e-12);
    const RelativePose<Space3d> g(zp + Eigen::Vector3d(0.1, 0.0, -0.1), Rz, Eigen::Matrix<double, 6, 6>::Identity());
    const Eigen::Matrix<double, 6, 1> r = g.residual(s.p_i, s.o_i, s.p_j, s.o_j);
    CHECK((r.head<3>() - Eigen::Vector3d(-0.1, 0.0, 0.1)).norm() < 1e-12);
    CHECK(r.tail<3>().norm() < 1e-12);
  }
}

TEST_CASE("loop_closure: RelativePose Jacobians, numeric and autodiff, 2D and 3D", "[relative_pose][jacobian]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> n(-0.3, 0.3);
  for (int k = 0; k < 10; ++k) {
    INFO("scene " << k);
    const Poses<Space2d> s2 = random2d(rng);
    const lie::SO2d dth(n(rng));  // drawn before dp2, as the argument order once had it
    const Eigen::Vector2d dp2 = wolfpack::io::drawVector<2>(n, rng);
    checkAllJacobians(RelativePose<Space2d>(zp2d(s2) + dp2, dth, someW2d()), s2);
    const Poses<Space3d> s3 = random3d(rng);
    Eigen::Matrix<double, 6, 6> W = Eigen::Matrix<double, 6, 6>::Identity();
    W.diagonal() << 2, 3, 4, 10, 20, 30;
    W(4, 1) = 0.5;
    const lie::SO3d dR = lie::SO3d::exp(wolfpack::io::drawVector<3>(n, rng));
    const Eigen::Vector3d dp3 = wolfpack::io::drawVector<3>(n, rng);
    checkAllJacobians(RelativePose<Space3d>(dp3, dR, W), s3);
  }
}

// SE-Sync's cost term written with plain matrices: τ‖t_j − t_i − R_i z_p‖² + κ‖R_j − R_i R_z‖²_F.
template <class Space>
double seSyncTerm(const Poses<Space>& s, const Eigen::Matrix<double, Space::kDim, 1>& zp,
                  const Eigen::Matrix<double, Space::kDim, Space::kDim>& Rz, double tau, double kappa) {
  const auto Ri = s.o_i.matrix(), Rj = s.o_j.matrix();
  return tau * (s.p_j.coeffs() - s.p_i.coeffs() - Ri * zp).squaredNorm() + kappa * (Rj - Ri * Rz).squaredNorm();
}

TEST_CASE("loop_closure: ChordalRelativePose is zero at the truth and SE-Sync's cost off it", "[relative_pose]") {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> n(-0.3, 0.3);
  for (int k = 0; k < 10; ++k) {
    const Poses<Space2d> s = random2d(rng);
    const lie::SO2d Rz(s.o_j.angle() - s.o_i.angle());
    const ChordalRelativePose<Space2d> f(zp2d(s), Rz, std::sqrt(40.0), std::sqrt(900.0));
    CHECK(f.residual(s.p_i, s.o_i, s.p_j, s.o_j).norm() < 1e-12);
    const Eigen::Vector2d zp_off = zp2d(s) + wolfpack::io::drawVector<2>(n, rng);
    const lie::SO2d Rz_off(Rz.angle() + n(rng));
    const ChordalRelativePose<Space2d> g(zp_off, Rz_off, std::sqrt(40.0), std::sqrt(900.0));
    const double cost = g.residual(s.p_i, s.o_i, s.p_j, s.o_j).squaredNorm();
    CHECK(cost > 1e-3);
    CHECK(cost == Approx(seSyncTerm(s, zp_off, Rz_off.matrix(), 40.0, 900.0)).epsilon(1e-12));

    const Poses<Space3d> s3 = random3d(rng);
    const Eigen::Matrix3d Ri = s3.o_i.matrix(), Rj = s3.o_j.matrix();
    const Eigen::Vector3d zp = Ri.transpose() * (s3.p_j.coeffs() - s3.p_i.coeffs());
    const lie::SO3d Rz3(Eigen::Matrix3d(Ri.transpose() * Rj));
    CHECK(ChordalRelativePose<Space3d>(zp, Rz3, 3.0, 20.0).residual(s3.p_i, s3.o_i, s3.p_j, s3.o_j).norm() < 1e-12);
    const Eigen::Vector3d zp3_off = zp + wolfpack::io::drawVector<3>(n, rng);
    const lie::SO3d Rz3_off = Rz3.compose(lie::SO3d::exp(wolfpack::io::drawVector<3>(n, rng)));
    const double cost3 =
        ChordalRelativePose<Space3d>(zp3_off, Rz3_off, 3.0, 20.0).residual(s3.p_i, s3.o_i, s3.p_j, s3.o_j).squaredNorm();
    CHECK(cost3 > 1e-3);
    CHECK(cost3 == Approx(seSyncTerm(s3, zp3_off, Rz3_off.matrix(), 9.0, 400.0)).epsilon(1e-12));
  }
}

TEST_CASE("loop_closure: ChordalRelativePose Jacobians, numeric and autodiff, 2D and 3D", "[relative_pose][jacobian]") {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> n(-0.3, 0.3);
  for (int k = 0; k < 10; ++k) {
    INFO("scene " << k);
    const Poses<Space2d> s2 = random2d(rng);
    const lie::SO2d dth(n(rng));  // drawn before dp2, as the argument order once had it
    const Eigen::Vector2d dp2 = wolfpack::io::drawVector<2>(n, rng);
    checkAllJacobians(ChordalRelativePose<Space2d>(zp2d(s2) + dp2, dth, 2.0, 7.0), s2);
    const Poses<Space3d> s3 = random3d(rng);
    const lie::SO3d dR = lie::SO3d::exp(wolfpack::io::drawVector<3>(n, rng));
    const Eigen::Vector3d dp3 = wolfpack::io::drawVector<3>(n, rng);
    checkAllJacobians(ChordalRelativePose<Space3d>(dp3, dR, 3.0, 5.0), s3);
  }
}
