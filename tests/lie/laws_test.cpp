// The group laws, exp/log round trips (identity, 1e-9, random, π − 1e-6), ⊕/⊖, act vs matrix form,
// exp vs the matrix exponential of hat, the adjoint, Jr/Jl relations; constructors and accessors;
// Map views over raw buffers.
#include "lie/lie_test_common.hpp"
#include "support/matrix_exp.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace wolfpack::test;
namespace lie = wolfpack::lie;

namespace {

template <class G>
G randomElement(double scale = 1.0) {
  return G::exp(randomVector<typename G::Tangent>(scale));
}

/// X's action on p through its matrix: M p (rotations), M [p; 1] (poses, Rn), M [p; 0; 1] (SE23).
template <class G>
typename G::Point actByMatrix(const G& X, const typename G::Point& p) {
  const auto M = X.matrix();
  constexpr int n = decltype(M)::RowsAtCompileTime;
  if constexpr (n == G::kDim) {
    return M * p;
  } else {
    Eigen::Matrix<double, n, 1> h = Eigen::Matrix<double, n, 1>::Zero();
    h.template head<G::kDim>() = p;
    h[n - 1] = 1;
    return (M * h).template head<G::kDim>();
  }
}

template <class A, class B>
double dist(const A& a, const B& b) {
  return (a - b).norm();
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("lie: group axioms: identity, inverse, associativity", "[lie][laws]", AllGroups) {
  using G = TestType;
  const G I = G::identity();
  CHECK(G().coeffs() == I.coeffs());
  CHECK(G::exp(G::Tangent::Zero()).coeffs() == I.coeffs());
  CHECK(I.log() == G::Tangent::Zero());
  for (int k = 0; k < 20; ++k) {
    const G X = randomElement<G>(), Y = randomElement<G>(), Z = randomElement<G>();
    CHECK(X.compose(I).isApprox(X, 1e-15));
    CHECK(I.compose(X).isApprox(X, 1e-15));
    CHECK(X.compose(X.inverse()).isApprox(I, 1e-14));
    CHECK(X.inverse().compose(X).isApprox(I, 1e-14));
    CHECK(X.inverse().inverse().isApprox(X, 1e-14));
    CHECK(X.compose(Y).compose(Z).isApprox(X.compose(Y.compose(Z)), 1e-13));
    CHECK(X.between(Y).isApprox(X.inverse().compose(Y), 1e-14));
    CHECK(X.compose(X.between(Y)).isApprox(Y, 1e-13));
    CHECK((X * Y).coeffs() == X.compose(Y).coeffs());
    CHECK(!X.isApprox(X.plus(G::Tangent::Constant(1e-3)), 1e-6));
  }
}

TEMPLATE_LIST_TEST_CASE("lie: exp/log round trips: identity, 1e-9, random, near π", "[lie][laws]", AllGroups) {
  using G = TestType;
  using Tangent = typename G::Tangent;
  for (int k = 0; k < 20; ++k) {
    const Tangent tiny = randomVector<Tangent>(1e-9);
    CHECK(dist(G::exp(tiny).log(), tiny) <= 1e-15 * tiny.norm());  // relative: the series are exact there
    const Tangent t = randomVector<Tangent>(1.5);
    CHECK(dist(G::exp(t).log(), t) <= 1e-14 * t.norm());
    for (double angle : {M_PI - 1e-6, M_PI - 1e-3, 3.0, 1e-4, 0.099, 0.101, 0.499, 0.501}) {
      const Tangent big = tangentWithAngle<G>(angle);
      INFO("angle " << angle << ", tau = " << big.transpose());
      CHECK(dist(G::exp(big).log(), big) <= 1e-12 * big.norm());
      CHECK(G::exp(big).log(nullptr).isApprox(G::exp(big).log()));
    }
    const G X = randomElement<G>(1.5);
    CHECK(G::exp(X.log()).isApprox(X, 1e-14));
  }
}

TEMPLATE_LIST_TEST_CASE("lie: plus and minus are consistent", "[lie][laws]", AllGroups) {
  using G = TestType;
  for (int k = 0; k < 20; ++k) {
    const G X = randomElement<G>(), Y = randomElement<G>();
    const typename G::Tangent t = randomVector<typename G::Tangent>();
    CHECK(X.plus(Y.minus(X)).isApprox(Y, 1e-13));
    CHECK(dist(X.plus(t).minus(X), t) <= 1e-13);
    CHECK(X.plus(t).isApprox(X.compose(G::exp(t)), 1e-15));
    CHECK(dist(Y.minus(X), X.between(Y).log()) <= 1e-14);
    CHECK((X + t).coeffs() == X.plus(t).coeffs());
    CHECK(dist(Y - X, Y.minus(X)) == 0.0);
    G Z = X;
    Z += t;
    CHECK(Z.coeffs() == X.plus(t).coeffs());
  }
}

TEMPLATE_LIST_TEST_CASE("lie: act, compose and exp agree with the matrix form", "[lie][laws]", AllGroups) {
  using G = TestType;
  if constexpr (kActs<G> && kHasHat<G>) {
    for (int k = 0; k < 10; ++k) {
      const typename G::Tangent t = randomVector<typename G::Tangent>(1.5);
      const G X = G::exp(t), Y = randomElement<G>();
      const typename G::Point p = randomVector<typename G::Point>(3.0);
      CHECK(dist(X.act(p), actByMatrix(X, p)) <= 1e-13);
      CHECK(dist(X.compose(Y).matrix(), X.matrix() * Y.matrix()) <= 1e-13);
      CHECK(dist(X.inverse().matrix(), X.matrix().inverse()) <= 1e-12);
      // Exp is the matrix exponential of the hat.
      const auto H = G::hat(t);
      CHECK(dist(X.matrix(), decltype(H)(matrixExp(H))) <= 1e-12);
      CHECK(G::vee(H) == t);
      // Ad(X) τ = vee(X hat(τ) X⁻¹).
      const auto M = X.matrix();
      CHECK(dist(X.adjoint() * t, G::vee(M * H * M.inverse())) <= 1e-12);
    }
  } else {
    SUCCEED("a Bundle has no matrix form; its elements are checked on their own");
  }
}

TEMPLATE_LIST_TEST_CASE("lie: adjoint: Exp(Ad τ) = X Exp(τ) X⁻¹, and Ad of products", "[lie][laws]", AllGroups) {
  using G = TestType;
  for (int k = 0; k < 20; ++k) {
    const G X = randomElement<G>(), Y = randomElement<G>();
    const typename G::Tangent t = randomVector<typename G::Tangent>();
    CHECK(G::exp(X.adjoint() * t).isApprox(X.compose(G::exp(t)).compose(X.inverse()), 1e-13));
    CHECK(dist(X.compose(Y).adjoint(), X.adjoint() * Y.adjoint()) <= 1e-13);
    CHECK(dist(X.inverse().adjoint(), X.adjoint().inverse()) <= 1e-12);
  }
}

TEMPLATE_LIST_TEST_CASE("lie: Jr, Jl and their inverses", "[lie][laws]", AllGroups) {
  using G = TestType;
  using J = typename G::Jacobian;
  const J I = J::Identity();
  for (const auto& [name, t] : tangentSamples<G>(M_PI - 1e-6)) {
    INFO("sample: " << name);
    CHECK(dist(G::rjacInv(t) * G::rjac(t), I) <= 1e-12);
    CHECK(dist(G::ljacInv(t) * G::ljac(t), I) <= 1e-12);
    CHECK(dist(G::ljac(t), G::rjac(-t)) <= 1e-15);
    CHECK(dist(G::ljac(t), G::exp(t).adjoint() * G::rjac(t)) <= 1e-12);
    CHECK(dist(G::ljacInv(t), G::rjacInv(-t)) <= 1e-15);
  }
  CHECK(G::rjac(G::Tangent::Zero()) == I);
  CHECK(G::rjacInv(G::Tangent::Zero()) == I);
}

TEMPLATE_LIST_TEST_CASE("lie: cast to float and back, and float matches double", "[lie][laws]", AllGroups) {
  using G = TestType;
  using Gf = GroupLike<G, float>;
  for (const auto& [name, t] : tangentSamples<G>()) {
    INFO("sample: " << name);
    const G X = G::exp(t);
    const Gf Xf = X.template cast<float>();
    CHECK(Xf.template cast<double>().isApprox(X, 1e-6));
    // The float series thresholds and closed forms agree with double to float precision.
    typename Gf::Jacobian Jf;
    typename G::Jacobian Jd;
    Gf::exp(t.template cast<float>(), &Jf);
    G::exp(t, &Jd);
    CHECK(dist(Jf.template cast<double>(), Jd) <= 1e-5);
    Xf.log(&Jf);
    X.log(&Jd);
    CHECK(dist(Jf.template cast<double>(), Jd) <= 1e-5);
    CHECK(dist(Gf::rjacInv(t.template cast<float>()).template cast<double>(), G::rjacInv(t)) <= 1e-5);
  }
}

TEST_CASE("lie: SO3 log near and at π", "[lie][so3]") {
  using lie::SO3d;
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  // Exactly π from a rotation matrix: |log| = π and exp(log) gives the rotation back.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI, axis).toRotationMatrix();
  const SO3d X(R);
  CHECK(std::abs(X.log().norm() - M_PI) <= 1e-12);
  CHECK(dist(SO3d::exp(X.log()).rotation(), R) <= 1e-12);
  // Just beyond π (w < 0): log returns the equivalent rotation with |θ| < π about −axis.
  const SO3d Y = SO3d::exp((M_PI + 1e-4) * axis);
  CHECK(Y.log().norm() <= M_PI);
  CHECK(dist(Y.log(), -(M_PI - 1e-4) * axis) <= 1e-12);
  CHECK(SO3d::exp(Y.log()).isApprox(Y, 1e-12));
  // π − 1e-6: the axis and angle survive (the quaternion w is ~5e-7 there).
  const Eigen::Vector3d t = (M_PI - 1e-6) * axis;
  CHECK(dist(SO3d::exp(t).log(), t) <= 1e-13);
}

TEST_CASE("lie: SO2 and SE2 log near π", "[lie][se2]") {
  using lie::SE2d;
  using lie::SO2d;
  CHECK(std::abs(SO2d(M_PI - 1e-9).log()[0] - (M_PI - 1e-9)) <= 1e-15);
  const Eigen::Vector3d t(1.5, -0.5, M_PI - 1e-6);
  CHECK(dist(SE2d::exp(t).log(), t) <= 1e-12);
  CHECK(std::abs(SE2d(1, 2, -M_PI + 1e-6).angle() - (-M_PI + 1e-6)) <= 1e-15);
}

TEST_CASE("lie: constructors normalize user input; accessors", "[lie][construct]") {
  using namespace lie;
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized();
  const Eigen::Quaterniond q_scaled(q.coeffs() * 3.0);  // not unit
  const Eigen::Vector3d p(1, -2, 3), v(0.5, 0.25, -1);

  const SO3d R1(q_scaled), R2(q.toRotationMatrix()), R3(Eigen::Vector4d(q_scaled.coeffs()));
  CHECK(R1.coeffs().norm() == Approx(1.0).epsilon(1e-15));
  CHECK(R1.isApprox(R2, 1e-14));
  CHECK(R1.isApprox(R3, 1e-15));
  CHECK(R1.quaternion().coeffs().isApprox(q.coeffs()));
  CHECK(dist(R1.rotation(), q.toRotationMatrix()) <= 1e-15);
  CHECK(dist(R1.act(p), q * p) <= 1e-14);

  const SE3d T(p, q_scaled);
  CHECK(T.translation() == p);
  CHECK(T.quaternion().coeffs().isApprox(q.coeffs()));
  CHECK(SE3d(p, q.toRotationMatrix()).isApprox(T, 1e-14));
  CHECK(SE3d(p, R1).isApprox(T, 1e-15));
  Eigen::Matrix<double, 7, 1> c7;
  c7 << p, q_scaled.coeffs();
  CHECK(SE3d(c7).isApprox(T, 1e-15));
  CHECK(T.so3().isApprox(R1, 1e-15));

  const SE2d P(1.0, 2.0, 0.5);
  CHECK(P.x() == 1.0);
  CHECK(P.y() == 2.0);
  CHECK(P.angle() == Approx(0.5).epsilon(1e-15));
  CHECK(SE2d(Eigen::Vector4d(1, 2, 3 * std::cos(0.5), 3 * std::sin(0.5))).isApprox(P, 1e-15));
  CHECK(SE2d(Eigen::Vector2d(1, 2), SO2d(0.5)).isApprox(P, 1e-15));
  CHECK(P.so2().angle() == Approx(0.5));
  CHECK(SO2d(Eigen::Vector2d(0, 2)).angle() == Approx(M_PI / 2));

  const SE23d X(p, v, q_scaled);
  CHECK(X.translation() == p);
  CHECK(X.velocity() == v);
  CHECK(X.quaternion().coeffs().isApprox(q.coeffs()));
  CHECK(SE23d(p, v, R1).isApprox(X, 1e-15));

  const R3d t(p);
  CHECK(t.translation() == p);
  CHECK(t.act(v) == p + v);

  const TestBundle B(R3d(p), R1, P);
  CHECK(B.element<0>().translation() == p);
  CHECK(SO3d(B.element<1>()).coeffs() == R1.coeffs());
  CHECK(SE2d(B.element<2>()).coeffs() == P.coeffs());
  typename TestBundle::Coeffs cb = B.coeffs();
  cb.segment<4>(3) *= 2.0;  // a non-unit quaternion inside the bundle's coefficients
  CHECK(TestBundle(cb).isApprox(B, 1e-15));
}

TEMPLATE_LIST_TEST_CASE("lie: Map views update raw buffers in place", "[lie][map]", AllGroups) {
  using G = TestType;
  const G X = randomElement<G>();
  const typename G::Tangent t = randomVector<typename G::Tangent>();
  double buffer[G::kAmbientDim + 2] = {};
  lie::Map<G> m(buffer + 1);  // unaligned on purpose, as ceres blocks may be
  m = X;
  CHECK(Eigen::Map<const typename G::Coeffs>(buffer + 1) == X.coeffs());
  CHECK(buffer[0] == 0.0);
  CHECK(buffer[G::kAmbientDim + 1] == 0.0);

  m += t;  // in place: the buffer now holds X ⊕ τ
  const G Xt = X.plus(t);
  CHECK(Eigen::Map<const typename G::Coeffs>(buffer + 1) == Xt.coeffs());

  const lie::Map<const G> c(buffer + 1);
  CHECK(G(c).coeffs() == Xt.coeffs());
  CHECK(c.log() == Xt.log());
  CHECK(c.compose(X).coeffs() == Xt.compose(X).coeffs());
  CHECK(dist(c.minus(X), Xt.minus(X)) == 0.0);
  CHECK(c.inverse().coeffs() == Xt.inverse().coeffs());
  CHECK(c.adjoint() == Xt.adjoint());
  CHECK(X.compose(c).coeffs() == X.compose(Xt).coeffs());  // a Map where a G is expected
  CHECK(c.data() == buffer + 1);

  // Map-to-Map assignment copies values, not the pointer.
  double other[G::kAmbientDim];
  lie::Map<G> m2(other);
  m2 = G::identity();
  m2 = m;
  CHECK(m2.data() == other);
  CHECK(G(m2).coeffs() == Xt.coeffs());
  // A Map's coefficients are the buffer itself.
  m.data()[0] = 42.0;
  CHECK(c.coeffs()[0] == 42.0);
}

TEST_CASE("lie: Bundle element views write into the bundle", "[lie][map][bundle]") {
  using namespace lie;
  TestBundle B;
  B.element<1>() = SO3d::exp(Eigen::Vector3d(0.1, 0.2, 0.3));
  B.element<0>() += Eigen::Vector3d(1, 2, 3);
  CHECK(B.element<0>().translation() == Eigen::Vector3d(1, 2, 3));
  CHECK(dist(B.element<1>().log(), Eigen::Vector3d(0.1, 0.2, 0.3)) <= 1e-15);
  CHECK(SE2d(B.element<2>()).coeffs() == SE2d::identity().coeffs());
  // A bundle over a solver's buffer, element views into it.
  double x[TestBundle::kAmbientDim];
  Map<TestBundle> mb(x);
  mb = B;
  mb.element<2>() = SE2d(1, 2, 0.3);
  CHECK(x[7] == 1.0);
  CHECK(x[8] == 2.0);
  CHECK(TestBundle(mb).element<2>().angle() == Approx(0.3));
  // Bundle ⊕ acts per element, blocks in template order.
  TestBundle::Tangent d = TestBundle::Tangent::LinSpaced(0.1, 0.9);
  const TestBundle C = B.plus(d);
  CHECK(dist(C.element<0>().translation(), B.element<0>().translation() + d.head<3>()) <= 1e-15);
  CHECK(SO3d(C.element<1>()).isApprox(SO3d(B.element<1>()).plus(d.segment<3>(3)), 1e-15));
  CHECK(SE2d(C.element<2>()).isApprox(SE2d(B.element<2>()).plus(d.tail<3>()), 1e-15));
}
