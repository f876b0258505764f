// AbsolutePose<Space> and AbsolutePosition<Space>, 2D and 3D: the declared blocks, zero residual at
// the measurement, the known residual W·[d; θ] at (p_meas + d, R_meas·Exp(θ)), and every Jacobian
// against the shared numeric and autodiff checkers.
#include "support/jacobian_check_autodiff.hpp"

#include <wolfpack/plugins/absolute/pose_factor.hpp>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <random>
#include <type_traits>

using namespace wolfpack;
using namespace wolfpack::test;

namespace {

template <class V>
V uniformVec(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  V v;
  for (int i = 0; i < v.size(); ++i) v.data()[i] = u(rng);
  return v;
}

/// A lower-triangular W with a dominant diagonal (what sqrtInformation of a covariance looks like).
template <int N>
Eigen::Matrix<double, N, N> randomSqrtInfo(std::mt19937& rng) {
  Eigen::Matrix<double, N, N> W = uniformVec<Eigen::Matrix<double, N, N>>(rng, -0.5, 0.5);
  W.diagonal() = uniformVec<Eigen::Matrix<double, N, 1>>(rng, 1.0, 5.0);
  return W.template triangularView<Eigen::Lower>();
}

}  // namespace

TEMPLATE_TEST_CASE("absolute: declarations of AbsolutePose and AbsolutePosition", "[absolute]", Space2d, Space3d) {
  using Pose = AbsolutePose<TestType>;
  using Position = AbsolutePosition<TestType>;
  using P = KeyGroup<key::P, TestType>;
  using O = KeyGroup<key::O, TestType>;
  STATIC_REQUIRE(Pose::kName == meta::FixedString{"AbsolutePose"});
  STATIC_REQUIRE(Position::kName == meta::FixedString{"AbsolutePosition"});
  STATIC_REQUIRE(Pose::kResidualDim == (TestType::kDim == 2 ? 3 : 6));
  STATIC_REQUIRE(Position::kResidualDim == TestType::kDim);
  STATIC_REQUIRE(std::is_same_v<typename Pose::Groups, meta::TypeList<P, O>>);
  STATIC_REQUIRE(std::is_same_v<typename Pose::Blocks, meta::TypeList<FrameBlock<key::P>, FrameBlock<key::O>>>);
  STATIC_REQUIRE(std::is_same_v<typename Position::Groups, meta::TypeList<P>>);
  STATIC_REQUIRE(TangentFactor<Pose, P, O>);
  STATIC_REQUIRE(TangentFactor<Position, P>);
  STATIC_REQUIRE(kFactorFrames<Pose> == 1);
  STATIC_REQUIRE(kFactorFrames<Position> == 1);
}

TEMPLATE_TEST_CASE("absolute: pose factor zero at the measurement, W·[d; θ] off it", "[absolute]", Space2d, Space3d) {
  using F = AbsolutePose<TestType>;
  using P = typename F::PGroup;
  using O = typename F::OGroup;
  constexpr int kR = F::kR;
  std::mt19937 rng(7);
  for (int k = 0; k < 10; ++k) {
    const P p_meas(uniformVec<typename P::Coeffs>(rng, -10, 10));
    const O R_meas = O::exp(uniformVec<typename O::Tangent>(rng, -2, 2));
    const Eigen::Matrix<double, kR, kR> W = randomSqrtInfo<kR>(rng);
    const F f(p_meas.coeffs(), R_meas, W);
    typename F::Residual r;
    REQUIRE(f.evaluate(p_meas, R_meas, r));
    CHECK(r.norm() < 1e-12);

    // (p_meas + d, R_meas·Exp(θ)) with |θ| < π: the error is exactly [d; θ].
    const typename P::Tangent d = uniformVec<typename P::Tangent>(rng, -1, 1);
    const typename O::Tangent theta = uniformVec<typename O::Tangent>(rng, -0.8, 0.8);
    Eigen::Matrix<double, kR, 1> e;
    e << d, theta;
    REQUIRE(f.evaluate(p_meas.plus(d), R_meas.compose(O::exp(theta)), r));
    CHECK((r - W * e).norm() < 1e-12 * (1 + (W * e).norm()));

    // The solver's call through views of the storage: the same residual and Jacobians.
    const P p = p_meas.plus(d);
    const O R = R_meas.plus(theta);
    typename F::Residual r_map;
    typename F::template Jacobian<P> J_p, K_p;
    typename F::template Jacobian<O> J_o, K_o;
    REQUIRE(f(lie::Map<const P>(p.coeffs().data()), lie::Map<const O>(R.coeffs().data()), r_map, &J_p, &J_o));
    REQUIRE(f.evaluate(p, R, r, &K_p, &K_o));
    CHECK(r_map == r);
    CHECK(J_p == K_p);
    CHECK(J_o == K_o);
  }
}

TEMPLATE_TEST_CASE("absolute: pose factor Jacobians, numeric and autodiff", "[absolute][jacobian]", Space2d, Space3d) {
  using F = AbsolutePose<TestType>;
  using P = typename F::PGroup;
  using O = typename F::OGroup;
  std::mt19937 rng(11);
  for (int k = 0; k < 10; ++k) {
    INFO("sample " << k);
    // Drawn last argument first, the order GCC gave the three when they were the call's arguments.
    const auto W = randomSqrtInfo<F::kR>(rng);
    const O R_meas = O::exp(uniformVec<typename O::Tangent>(rng, -2, 2));
    const F f(uniformVec<typename P::Coeffs>(rng, -10, 10), R_meas, W);
    // Far enough from the measurement that Jr⁻¹(θ) is not the identity, within |θ| < π.
    const P p = P(f.p_meas).plus(uniformVec<typename P::Tangent>(rng, -2, 2));
    const O R = f.R_meas.plus(uniformVec<typename O::Tangent>(rng, -1.2, 1.2));
    typename F::Residual r;
    typename F::template Jacobian<P> J_p, J1_p;
    typename F::template Jacobian<O> J_o, J1_o;
    REQUIRE(f.evaluate(p, R, r, &J_p, &J_o));
    checkJacobianAll(J_p, [&](const auto& p_) { return f.residual(p_, castLike(p_, R)); }, p);
    checkJacobianAll(J_o, [&](const auto& o_) { return f.residual(castLike(o_, p), o_); }, R);
    // Each asked alone equals the one asked with the other.
    REQUIRE(f.evaluate(p, R, r, &J1_p, nullptr));
    REQUIRE(f.evaluate(p, R, r, nullptr, &J1_o));
    CHECK(J1_p == J_p);
    CHECK(J1_o == J_o);
  }
}

TEMPLATE_TEST_CASE("absolute: position factor zero, W·d, and its Jacobian", "[absolute][jacobian]", Space2d, Space3d) {
  using F = AbsolutePosition<TestType>;
  using P = typename F::PGroup;
  constexpr int kD = F::kDim;
  std::mt19937 rng(13);
  for (int k = 0; k < 10; ++k) {
    const P z(uniformVec<typename P::Coeffs>(rng, -10, 10));
    const Eigen::Matrix<double, kD, kD> W = randomSqrtInfo<kD>(rng);
    const F f(z.coeffs(), W);
    typename F::Residual r;
    REQUIRE(f.evaluate(z, r));
    CHECK(r.norm() < 1e-12);
    const typename P::Tangent d = uniformVec<typename P::Tangent>(rng, -1, 1);
    typename F::template Jacobian<P> J_p, J_map;
    REQUIRE(f.evaluate(z.plus(d), r, &J_p));
    CHECK((r - W * d).norm() < 1e-12 * (1 + (W * d).norm()));
    checkJacobianAll(J_p, [&](const auto& p_) { return f.residual(p_); }, z.plus(d));
    typename F::Residual r_map;
    const P p = z.plus(d);
    REQUIRE(f(lie::Map<const P>(p.coeffs().data()), r_map, &J_map));
    CHECK(r_map == r);
    CHECK(J_map == J_p);
  }
}
