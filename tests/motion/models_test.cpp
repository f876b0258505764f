// Every Jacobian of every motion model — f, g, ∘, ⊞, ⊟ — and of the decoupled manifolds, against
// central differences and ceres::Jet autodiff, through the one shared checker.
#include "motion/model_fixtures.hpp"
#include "support/jacobian_check_autodiff.hpp"

#include <wolfpack/motion/pose_types.hpp>

#include <catch2/catch.hpp>

using namespace wolfpack;
using namespace wolfpack::test;

namespace {

template <class Delta>
Delta randomPoint(Rng& rng, double scale = 1.0) {
  return Delta::identity().plus(uniform<typename Delta::Tangent>(rng, -scale, scale));
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("motion: model Jacobians match numeric and autodiff", "[motion][jacobians]", AllModels) {
  using Fx = typename TestType::Fx;
  using Model = typename TestType::template Model<double>;
  using T_ = motion::ModelTypes<Model>;
  const Model m = Fx::template model<double>();
  Rng rng(7);
  const double dt = Fx::dt;

  for (int trial = 0; trial < 5; ++trial) {
    CAPTURE(Fx::kName, trial);
    const typename Model::Data u = Fx::data(rng);
    const typename Model::Calib c = Fx::calib();

    // f: v = f(u, c)
    typename T_::J_v_u J_v_u;
    typename T_::J_v_c J_v_c;
    const auto v = m.calibrate(u, c, &J_v_u, &J_v_c);
    checkJacobianAll(J_v_u, [&](const auto& u_) {
      using T = ScalarOfArg<decltype(u_)>;
      return Fx::template model<T>().calibrate(u_, castLike(u_, c));
    }, u);
    if constexpr (Model::kCalibDim > 0) {
      checkJacobianAll(J_v_c, [&](const auto& c_) {
        using T = ScalarOfArg<decltype(c_)>;
        return Fx::template model<T>().calibrate(castLike(c_, u), c_);
      }, c);
    }

    // g: δ = g(v, dt)
    typename T_::J_delta_v J_d_v;
    const auto d = m.delta(v, dt, &J_d_v);
    checkJacobianAll(J_d_v, [&](const auto& v_) {
      using T = ScalarOfArg<decltype(v_)>;
      return Fx::template model<T>().delta(v_, T(dt));
    }, v);

    // ∘: Δ ∘ δ
    const auto D = randomPoint<typename Model::Delta>(rng);
    typename T_::J_delta_delta J_D, J_d;
    (void)m.compose(D, d, dt, &J_D, &J_d);
    checkJacobianAll(J_D, [&](const auto& D_) {
      using T = ScalarOfArg<decltype(D_)>;
      return Fx::template model<T>().compose(D_, castLike(D_, d), T(dt));
    }, D);
    checkJacobianAll(J_d, [&](const auto& d_) {
      using T = ScalarOfArg<decltype(d_)>;
      return Fx::template model<T>().compose(castLike(d_, D), d_, T(dt));
    }, d);

    // ⊞: x ⊞ Δ over T, and ⊟: x_j ⊟ x_i over T
    const double T_total = 0.7;
    const auto x_i = randomPoint<typename Model::State>(rng, 2.0);
    const auto x_j = randomPoint<typename Model::State>(rng, 2.0);
    typename T_::J_state_state J_x;
    typename T_::J_state_delta J_xD;
    (void)m.plus(x_i, D, T_total, &J_x, &J_xD);
    checkJacobianAll(J_x, [&](const auto& x_) {
      using T = ScalarOfArg<decltype(x_)>;
      return Fx::template model<T>().plus(x_, castLike(x_, D), T(T_total));
    }, x_i);
    checkJacobianAll(J_xD, [&](const auto& D_) {
      using T = ScalarOfArg<decltype(D_)>;
      return Fx::template model<T>().plus(castLike(D_, x_i), D_, T(T_total));
    }, D);

    typename T_::J_delta_state J_bi, J_bj;
    const auto B = m.between(x_i, x_j, T_total, &J_bi, &J_bj);
    checkJacobianAll(J_bi, [&](const auto& x_) {
      using T = ScalarOfArg<decltype(x_)>;
      return Fx::template model<T>().between(x_, castLike(x_, x_j), T(T_total));
    }, x_i);
    checkJacobianAll(J_bj, [&](const auto& x_) {
      using T = ScalarOfArg<decltype(x_)>;
      return Fx::template model<T>().between(castLike(x_, x_i), x_, T(T_total));
    }, x_j);

    // ⊟ inverts ⊞: x_i ⊞ (x_j ⊟ x_i) = x_j
    CHECK(m.plus(x_i, B, T_total).isApprox(x_j, 1e-9));
  }
}

TEMPLATE_TEST_CASE("motion: decoupled manifolds: plus/minus laws and Jacobians", "[motion][jacobians]", motion::Pose2<double>,
                   motion::Pose3<double>, motion::NavState<double>) {
  using X = TestType;
  Rng rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    const X a = randomPoint<X>(rng, 2.0), b = randomPoint<X>(rng, 2.0);
    const typename X::Tangent tau = uniform<typename X::Tangent>(rng, -0.5, 0.5);
    CHECK(a.plus(tau).minus(a).isApprox(tau, 1e-12));
    CHECK(a.plus(b.minus(a)).isApprox(b, 1e-12));
    typename X::Jacobian J_self, J_tau, J_a, J_b;
    (void)a.plus(tau, &J_self, &J_tau);
    checkJacobianAll(J_self, [&](const auto& a_) { return a_.plus(castLike(a_, tau)); }, a);
    checkJacobianAll(J_tau, [&](const auto& t_) { return castLike(t_, a).plus(t_); }, tau);
    (void)a.minus(b, &J_a, &J_b);
    checkJacobianAll(J_a, [&](const auto& a_) { return a_.minus(castLike(a_, b)); }, a);
    checkJacobianAll(J_b, [&](const auto& b_) { return castLike(b_, a).minus(b_); }, b);
  }
}

TEST_CASE("motion: planar arc: exact constant-curvature displacement, series and closed form agree", "[motion]") {
  using K = motion::PlanarKinematics<double>;
  for (double th : {0.0, 1e-9, 1e-4, 0.0999, 0.1001, 1.0, 3.0}) {
    CAPTURE(th);
    Eigen::Matrix<double, 3, 2> J;
    const auto a = K::arc(2.0, th, &J);
    // Closed form (or its limit) computed independently.
    // 1 − cos θ = 2 sin²(θ/2): no cancellation for tiny θ.
    const Eigen::Vector2d p = th == 0.0 ? Eigen::Vector2d(2, 0)
                                        : Eigen::Vector2d(2 * std::sin(th) / th, 4 * std::pow(std::sin(th / 2), 2) / th);
    CHECK((a.p - p).norm() < 1e-12);
    CHECK(a.R.angle() == Approx(th).margin(1e-15));
    checkJacobianAll(J, [&](const auto& st) {
      using T = ScalarOfArg<decltype(st)>;
      return motion::PlanarKinematics<T>::arc(st(0), st(1));
    }, Eigen::Vector2d(2.0, th));
  }
}
