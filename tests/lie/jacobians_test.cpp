// Every Jacobian of every group, analytic vs numeric (central differences on the manifold) vs
// autodiff (ceres::Jet), at the identity, near it, at random points and at large angles.
#include "lie/lie_test_common.hpp"
#include "support/jacobian_check_autodiff.hpp"

#include <catch2/catch.hpp>

using namespace wolfpack::test;
namespace lie = wolfpack::lie;

// Every member compiles with jets too (the autodiff leg relies on it).
template class wolfpack::lie::SO2<ceres::Jet<double, 3>>;
template class wolfpack::lie::SE2<ceres::Jet<double, 3>>;
template class wolfpack::lie::SO3<ceres::Jet<double, 3>>;
template class wolfpack::lie::SE3<ceres::Jet<double, 6>>;
template class wolfpack::lie::SE23<ceres::Jet<double, 9>>;
template class wolfpack::lie::Rn<ceres::Jet<double, 3>, 3>;
template class wolfpack::lie::Bundle<lie::Rn<ceres::Jet<double, 4>, 1>, lie::SO3<ceres::Jet<double, 4>>>;
template class wolfpack::lie::Map<lie::SE3<ceres::Jet<double, 6>>>;

TEMPLATE_LIST_TEST_CASE("lie: exp, log, rjac, rjacInv, ljac, ljacInv Jacobians", "[lie][jacobian]", AllGroups) {
  using G = TestType;
  using Tangent = typename G::Tangent;
  using Jacobian = typename G::Jacobian;
  for (const auto& sample : tangentSamples<G>()) {
    const Tangent& t = sample.value;  // not a structured binding: clang 14 cannot capture one in a lambda
    INFO("sample: " << sample.name << ", tau = " << t.transpose());
    const Tangent zero = Tangent::Zero();

    Jacobian J_X_t;
    const G X = G::exp(t, &J_X_t);
    checkJacobianAll(J_X_t, [](const auto& t_) { return GroupLike<G, decltype(t_)>::exp(t_); }, t);
    CHECK(J_X_t.isApprox(G::rjac(t), 1e-14));  // exp's Jacobian is Jr

    Jacobian J_t_X;
    const Tangent t_back = X.log(&J_t_X);
    CHECK((t_back - t).norm() <= 1e-12 * std::max(1.0, t.norm()));
    checkJacobianAll(J_t_X, [](const auto& x_) { return x_.log(); }, X);
    CHECK(J_t_X.isApprox(G::rjacInv(t), 1e-12));

    // Jl: Exp(τ + δ) = Exp(Jl δ) Exp(τ);   Jl⁻¹: Log(Exp(δ) Exp(τ)) = τ + Jl⁻¹ δ.
    checkJacobianAll(G::ljac(t),
                     [&](const auto& d) {
                       using GL = GroupLike<G, decltype(d)>;
                       const auto tt = castLike(d, t);
                       return GL::exp(tt + d).compose(GL::exp(tt).inverse());
                     },
                     zero);
    checkJacobianAll(G::ljacInv(t),
                     [&](const auto& d) {
                       using GL = GroupLike<G, decltype(d)>;
                       return GL::exp(d).compose(GL::exp(castLike(d, t))).log();
                     },
                     zero);
  }
}

TEMPLATE_LIST_TEST_CASE("lie: inverse, compose, between Jacobians", "[lie][jacobian]", AllGroups) {
  using G = TestType;
  using Jacobian = typename G::Jacobian;
  const auto others = tangentSamples<G>();
  std::size_t k = 0;
  for (const auto& [name, t] : tangentSamples<G>()) {
    const G X = G::exp(t);
    const G Y = G::exp(others[(k++ + 3) % others.size()].value);
    INFO("sample: " << name << ", X = exp(" << t.transpose() << "), Y = " << Y.coeffs().transpose());

    Jacobian J_i_X;
    X.inverse(&J_i_X);
    checkJacobianAll(J_i_X, [](const auto& x_) { return x_.inverse(); }, X);

    Jacobian J_c_X, J_c_Y;
    X.compose(Y, &J_c_X, &J_c_Y);
    checkJacobianAll(J_c_X, [&](const auto& x_) { return x_.compose(castLike(x_, Y)); }, X);
    checkJacobianAll(J_c_Y, [&](const auto& y_) { return castLike(y_, X).compose(y_); }, Y);

    Jacobian J_b_X, J_b_Y;
    X.between(Y, &J_b_X, &J_b_Y);
    checkJacobianAll(J_b_X, [&](const auto& x_) { return x_.between(castLike(x_, Y)); }, X);
    checkJacobianAll(J_b_Y, [&](const auto& y_) { return castLike(y_, X).between(y_); }, Y);
  }
}

TEMPLATE_LIST_TEST_CASE("lie: plus, minus Jacobians", "[lie][jacobian]", AllGroups) {
  using G = TestType;
  using Jacobian = typename G::Jacobian;
  const auto others = tangentSamples<G>();
  std::size_t k = 0;
  for (const auto& [name, t] : tangentSamples<G>()) {
    const G X = G::exp(others[(k + 3) % others.size()].value);
    const auto tau = t;
    const G Y = X.plus(others[k++ % others.size()].value);
    INFO("sample: " << name << ", tau = " << tau.transpose());

    Jacobian J_p_X, J_p_t;
    X.plus(tau, &J_p_X, &J_p_t);
    checkJacobianAll(J_p_X, [&](const auto& x_) { return x_.plus(castLike(x_, tau)); }, X);
    checkJacobianAll(J_p_t, [&](const auto& t_) { return castLike(t_, X).plus(t_); }, tau);

    // Y ⊖ X with Y ⊖ X small and large (Y = X ⊕ sample).
    Jacobian J_m_Y, J_m_X;
    Y.minus(X, &J_m_Y, &J_m_X);
    checkJacobianAll(J_m_Y, [&](const auto& y_) { return y_.minus(castLike(y_, X)); }, Y);
    checkJacobianAll(J_m_X, [&](const auto& x_) { return castLike(x_, Y).minus(x_); }, X);
  }
}

TEMPLATE_LIST_TEST_CASE("lie: act Jacobians", "[lie][jacobian]", AllGroups) {
  using G = TestType;
  if constexpr (kActs<G>) {
    using Point = typename G::Point;
    for (const auto& [name, t] : tangentSamples<G>()) {
      INFO("sample: " << name);
      const G X = G::exp(t);
      const Point p = randomVector<Point>(3.0);
      Eigen::Matrix<double, G::kDim, G::kTangentDim> J_a_X;
      Eigen::Matrix<double, G::kDim, G::kDim> J_a_p;
      const Point q = X.act(p, &J_a_X, &J_a_p);
      CHECK((q - X.act(p)).norm() <= 1e-14 * (1 + q.norm()));  // the Jacobian path gives the same point
      checkJacobianAll(J_a_X, [&](const auto& x_) { return x_.act(castLike(x_, p)); }, X);
      checkJacobianAll(J_a_p, [&](const auto& p_) { return castLike(p_, X).act(p_); }, p);
    }
  } else {
    SUCCEED("a Bundle does not act on points");
  }
}

TEMPLATE_LIST_TEST_CASE("lie: Jacobians through Map views equal those of values", "[lie][jacobian][map]", AllGroups) {
  using G = TestType;
  using Jacobian = typename G::Jacobian;
  const G X = G::exp(randomVector<typename G::Tangent>()), Y = G::exp(randomVector<typename G::Tangent>());
  double buffer[G::kAmbientDim + 1];
  lie::Map<G> m(buffer + 1);  // deliberately unaligned
  m = X;
  const lie::Map<const G> c(buffer + 1);
  Jacobian A1, A2, B1, B2;
  X.compose(Y, &A1, &A2);
  c.compose(Y, &B1, &B2);
  CHECK(A1 == B1);
  CHECK(A2 == B2);
  X.minus(Y, &A1, &A2);
  m.minus(Y, &B1, &B2);
  CHECK(A1 == B1);
  CHECK(A2 == B2);
  X.log(&A1);
  c.log(&B1);
  CHECK(A1 == B1);
  // The checker accepts a Map input (it works on the value it converts to).
  checkJacobian(B1, [](const auto& x_) { return x_.log(); }, c);
}

// ---------------------------------------------------------------------------------------------
// The checker itself: it must find wrong Jacobians, and handle vectors, scalars and groups.

TEST_CASE("lie: jacobian checker: vectors and scalars, exact on polynomials", "[lie][jacobian][checker]") {
  const Eigen::Vector2d x(0.3, -1.2);
  const auto f = [](const auto& v) {
    using S = typename std::decay_t<decltype(v)>::Scalar;
    return Eigen::Matrix<S, 3, 1>(v[0] * v[1], v[0] * v[0], S(2) * v[1]);
  };
  Eigen::Matrix<double, 3, 2> J;
  J << x[1], x[0], 2 * x[0], 0, 0, 2;
  CHECK(checkJacobianAll(J, f, x));
  CHECK(autodiffJacobian(f, x) == J);  // exact
  // Scalar input and scalar output are 1-vectors.
  const auto g = [](const auto& s) {
    using std::sin;
    return sin(s);
  };
  CHECK(checkJacobianAll(Eigen::Matrix<double, 1, 1>(std::cos(0.7)), g, 0.7));
  // An Eigen expression as the output is evaluated.
  CHECK(checkJacobian(Eigen::Matrix2d(2 * Eigen::Matrix2d::Identity()), [](const auto& v) { return v + v; }, x));
}

TEST_CASE("lie: jacobian checker: finds wrong Jacobians and reports both matrices", "[lie][jacobian][checker]") {
  const lie::SO3d R = lie::SO3d::exp(Eigen::Vector3d(0.3, -0.2, 0.9));
  const Eigen::Vector3d p(1, 2, 3);
  Eigen::Matrix3d J_Rp_R;
  R.act(p, &J_Rp_R);
  const auto f = [&](const auto& R_) { return R_.act(castLike(R_, p)); };
  CHECK(compareJacobians(J_Rp_R, numericJacobian(f, R), 1e-6).ok);
  CHECK(compareJacobians(J_Rp_R, autodiffJacobian(f, R), 1e-12, "autodiff").ok);
  // A classic mistake: the left-perturbation Jacobian −[Rp]× instead of −R[p]×.
  const Eigen::Matrix3d wrong = -lie::detail::skew(R.act(p));
  const JacobianComparison c = compareJacobians(wrong, numericJacobian(f, R), 1e-6);
  CHECK_FALSE(c.ok);
  CHECK(c.max_error > 0.1);
  CHECK(c.report.find("analytic:") != std::string::npos);
  CHECK(c.report.find("numeric:") != std::string::npos);
  CHECK(c.report.find("analytic - numeric:") != std::string::npos);
  // A tiny error is found too, relative to the scale of the Jacobian.
  Eigen::Matrix3d almost = J_Rp_R;
  almost(1, 2) += 1e-4;
  CHECK_FALSE(compareJacobians(almost, autodiffJacobian(f, R), 1e-6).ok);
  // NaN never passes.
  almost(0, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(compareJacobians(almost, autodiffJacobian(f, R), 1e-6).ok);
}

TEST_CASE("lie: jacobian checker: several inputs, one at a time, mixed kinds", "[lie][jacobian][checker]") {
  // r = (T ⊖ T0) for T = SE3(p, R), inputs of different kinds: a vector and a group.
  const Eigen::Vector3d p(0.5, -1, 2);
  const lie::SO3d R = lie::SO3d::exp(Eigen::Vector3d(-0.4, 0.1, 0.6));
  const lie::SE3d T0 = lie::SE3d::exp(randomVector<Eigen::Matrix<double, 6, 1>>());
  const auto r = [&](const auto& p_, const auto& R_) {
    using S = ScalarOf<PlainOf<decltype(p_)>>;
    return lie::SE3<S>(p_, R_).minus(castLike(p_, T0));
  };
  // Analytic: d(T ⊖ T0) = Jr⁻¹(τ) · dT, with dT/dp = (Rᵀ, 0) and dT/dθ = (0, I) in SE3's tangent.
  const Eigen::Matrix<double, 6, 1> tau = r(p, R);
  const Eigen::Matrix<double, 6, 6> Ji = lie::SE3d::rjacInv(tau);
  Eigen::Matrix<double, 6, 3> J_r_p, J_r_R;
  J_r_p = Ji.leftCols<3>() * R.rotation().transpose();
  J_r_R = Ji.rightCols<3>();
  checkJacobianAll(J_r_p, [&](const auto& p_) { return r(p_, castLike(p_, R)); }, p);
  checkJacobianAll(J_r_R, [&](const auto& R_) { return r(castLike(R_, p), R_); }, R);
}
