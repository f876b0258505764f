// LieManifold<G> for every group: the manifold laws, PlusJacobian and MinusJacobian against the
// shared numeric checker, the forward-mode PlusJacobian (groups without a closed form) against the
// closed form, the pseudo-inverse structure ambient.hpp relies on, SO3 = Ceres's
// EigenQuaternionManifold, and the tangent → ambient conversion.
#include "support/jacobian_check.hpp"

#include <wolfpack/lie/lie.hpp>
#include <wolfpack/solver/ceres/ambient.hpp>
#include <wolfpack/solver/ceres/manifold.hpp>

#include <ceres/manifold.h>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <random>
#include <tuple>
#include <vector>

using namespace wolfpack;
using namespace wolfpack::test;
namespace cb = wolfpack::ceres_backend;

namespace {

using Bundle = lie::Bundle<lie::R3d, lie::SO3d, lie::SE2d>;
using Groups = std::tuple<lie::SO2d, lie::SO3d, lie::SE2d, lie::SE3d, lie::SE23d, lie::R3d, Bundle>;

template <class V>
V uniformVec(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> d(lo, hi);
  V v;
  for (int i = 0; i < v.size(); ++i) v[i] = d(rng);
  return v;
}

/// The checks' products in dynamic size: they compile once, not once per group and size (the fixed
/// sizes are the code under test, not its checks).
Eigen::MatrixXd dyn(const Eigen::MatrixXd& m) { return m; }

/// Points to test at: identity, near identity, and random elements (rotation angles below ~2.6).
template <class G>
std::vector<G> samplePoints(std::mt19937& rng) {
  std::vector<G> xs{G::identity(), G::exp(uniformVec<typename G::Tangent>(rng, -1e-7, 1e-7))};
  for (int k = 0; k < 4; ++k) xs.push_back(G::exp(uniformVec<typename G::Tangent>(rng, -1.5, 1.5)));
  return xs;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("solver: LieManifold laws and Jacobians", "[solver][manifold]", Groups) {
  using G = TestType;
  constexpr int kA = G::kAmbientDim, kT = G::kTangentDim;
  using Tangent = Eigen::Matrix<double, kT, 1>;
  using Coeffs = Eigen::Matrix<double, kA, 1>;
  const cb::LieManifold<G> m;
  REQUIRE(m.AmbientSize() == kA);
  REQUIRE(m.TangentSize() == kT);
  std::mt19937 rng(7);

  // E = P(identity) and the constant metric EᵀE that makes M = (EᵀE)⁻¹Pᵀ a left inverse everywhere.
  const Eigen::Matrix<double, kA, kT> E = cb::plusJacobian<G>(G::identity().coeffs().data());
  const Eigen::MatrixXd EtE = dyn(E).transpose() * dyn(E);

  for (const G& x : samplePoints<G>(rng)) {
    const double* xd = x.coeffs().data();
    const Tangent delta = uniformVec<Tangent>(rng, -0.8, 0.8);

    // Plus is G's plus, in place of the coefficients.
    Coeffs x_plus = Coeffs::Zero();
    REQUIRE(m.Plus(xd, delta.data(), x_plus.data()));
    CHECK((x_plus - x.plus(delta).coeffs()).norm() < 1e-15);

    // Laws: Minus(Plus(x, δ), x) = δ,  Plus(x, Minus(y, x)) = y,  Plus(x, 0) = x,  Minus(x, x) = 0.
    Tangent back = Tangent::Zero();
    REQUIRE(m.Minus(x_plus.data(), xd, back.data()));
    CHECK((back - delta).norm() < 1e-12);
    const G y = G::exp(uniformVec<Tangent>(rng, -1.0, 1.0));
    Tangent y_minus_x = Tangent::Zero();
    Coeffs y_again = Coeffs::Zero();
    REQUIRE(m.Minus(y.coeffs().data(), xd, y_minus_x.data()));
    REQUIRE(m.Plus(xd, y_minus_x.data(), y_again.data()));
    CHECK(G(y_again, lie::detail::kUnchecked).isApprox(y, 1e-12));
    Coeffs x_zero = Coeffs::Zero();
    Tangent zero = Tangent::Ones();
    REQUIRE(m.Plus(xd, Tangent::Zero().eval().data(), x_zero.data()));
    REQUIRE(m.Minus(xd, xd, zero.data()));
    CHECK((x_zero - x.coeffs()).norm() < 1e-15);
    CHECK(zero.norm() < 1e-15);

    // Jacobians, as Ceres reads them (row-major buffers).
    Eigen::Matrix<double, kA, kT, (kT == 1 && kA != 1) ? Eigen::ColMajor : Eigen::RowMajor> P;
    Eigen::Matrix<double, kT, kA, (kA == 1 && kT != 1) ? Eigen::ColMajor : Eigen::RowMajor> M;
    REQUIRE(m.PlusJacobian(xd, P.data()));
    REQUIRE(m.MinusJacobian(xd, M.data()));

    // P = d coeffs(x ⊕ δ)/dδ at 0: the tangent is perturbed by +, the coefficients compared by −.
    checkJacobian(Eigen::Matrix<double, kA, kT>(P), [&](const Tangent& d) { return Coeffs(x.plus(d).coeffs()); }, Tangent::Zero().eval());
    // M = d(π(y) ⊖ x)/dy at y = x, perturbing the raw coefficients (off the manifold too).
    checkJacobian(Eigen::Matrix<double, kT, kA>(M), [&](const Coeffs& c) {
      Tangent t = Tangent::Zero();
      m.Minus(c.data(), xd, t.data());
      return t;
    }, x.coeffs());

    // M·P = I (the law Ceres relies on), and the structure behind M: PᵀP = EᵀE at every x.
    const Eigen::MatrixXd Pd = dyn(P), Md = dyn(M);
    CHECK((Md * Pd - Eigen::MatrixXd::Identity(kT, kT)).norm() < 1e-14);
    CHECK((Pd.transpose() * Pd - EtE).norm() < 1e-14);
    // M is the pseudo-inverse: it vanishes on the normal space (P·M is the orthogonal projector).
    const Eigen::MatrixXd PM = Pd * Md;
    CHECK((PM - PM.transpose()).norm() < 1e-14);
    CHECK((PM * PM - PM).norm() < 1e-14);
  }
}

// lie/'s groups have closed-form P; any other group gets P by forward mode through its own plus().
// One group (translation and rotation blocks) shows the fallback is the same P.
TEST_CASE("solver: the forward-mode PlusJacobian (other groups) equals the closed form", "[solver][manifold]") {
  std::mt19937 rng(5);
  for (const lie::SE23d& x : samplePoints<lie::SE23d>(rng)) {
    const double* xd = x.coeffs().data();
    CHECK((cb::detail::plusJacobianForwardMode<lie::SE23d>(xd) - cb::plusJacobian<lie::SE23d>(xd)).norm() < 1e-15);
  }
}

// Ceres's EigenQuaternionManifold has the same xyzw layout but NOT the same tangent: its
// Plus(x, δ) = [sin|δ| δ/|δ|, cos|δ|] ⊗ x is a LEFT perturbation by a rotation of angle 2|δ|, i.e.
// Exp(2δ)·x = x·Exp(2 Rᵀδ). The two manifolds are related exactly by τ = 2 R(x)ᵀ δ.
TEST_CASE("solver: LieManifold<SO3d> vs ceres::EigenQuaternionManifold: same layout, tangent τ = 2 R(x)ᵀ δ",
          "[solver][manifold]") {
  const cb::LieManifold<lie::SO3d> ours;
  const ceres::EigenQuaternionManifold theirs;
  std::mt19937 rng(11);
  for (const lie::SO3d& x : samplePoints<lie::SO3d>(rng)) {
    const double* xd = x.coeffs().data();
    const Eigen::Matrix3d R = x.rotation();
    const Eigen::Vector3d delta = uniformVec<Eigen::Vector3d>(rng, -0.7, 0.7);
    const Eigen::Vector3d tau = 2 * R.transpose() * delta;
    Eigen::Vector4d a = Eigen::Vector4d::Zero(), b = Eigen::Vector4d::Ones();
    ours.Plus(xd, tau.data(), a.data());
    theirs.Plus(xd, delta.data(), b.data());
    CHECK((a - b).norm() < 1e-14);
    Eigen::Vector3d ma = Eigen::Vector3d::Zero(), mb = Eigen::Vector3d::Ones();
    ours.Minus(a.data(), xd, ma.data());
    theirs.Minus(a.data(), xd, mb.data());
    CHECK((ma - tau).norm() < 1e-12);
    CHECK((mb - delta).norm() < 1e-12);
    // The Jacobians: P_theirs = P_ours · 2Rᵀ, and M_ours · P_theirs = dτ/dδ = 2Rᵀ.
    Eigen::Matrix<double, 4, 3, Eigen::RowMajor> Pa = Eigen::Matrix<double, 4, 3, Eigen::RowMajor>::Zero(), Pb = Pa;
    ours.PlusJacobian(xd, Pa.data());
    theirs.PlusJacobian(xd, Pb.data());
    CHECK((Pa * 2 * R.transpose() - Pb).norm() < 1e-14);
    Eigen::Matrix<double, 3, 4, Eigen::RowMajor> Ma = Eigen::Matrix<double, 3, 4, Eigen::RowMajor>::Zero();
    ours.MinusJacobian(xd, Ma.data());
    CHECK((Ma * Pb - 2 * R.transpose()).norm() < 1e-14);
  }
}

TEMPLATE_LIST_TEST_CASE("solver: tangent Jacobian to ambient, J_r_x · PlusJacobian = J_r_tau", "[solver][ambient]",
                        Groups) {
  using G = TestType;
  constexpr int kA = G::kAmbientDim, kT = G::kTangentDim, kRows = 5;
  std::mt19937 rng(3);
  for (const G& x : samplePoints<G>(rng)) {
    const double* xd = x.coeffs().data();
    const Eigen::Matrix<double, kRows, kT> J_r_tau = 3 * Eigen::Matrix<double, kRows, kT>::Random();
    const Eigen::Matrix<double, kRows, kA> J_r_x = cb::ambientJacobian<G>(xd, J_r_tau);
    CHECK((dyn(J_r_x) * dyn(cb::plusJacobian<G>(xd)) - dyn(J_r_tau)).norm() < 1e-13 * J_r_tau.norm());

    // The row-major writer (Ceres's jacobians[k] layout) holds the same matrix.
    Eigen::Matrix<double, kRows, kA, Eigen::RowMajor> buffer;
    cb::writeAmbientJacobian<G>(xd, J_r_tau, buffer.data());
    CHECK(buffer == J_r_x);

    // J_r_x is the ambient derivative of a residual r(y) = J_r_τ · (π(y) ⊖ x) (linear in the tangent).
    const cb::LieManifold<G> m;
    checkJacobian(J_r_x, [&](const Eigen::Matrix<double, kA, 1>& c) {
      Eigen::Matrix<double, kT, 1> t = Eigen::Matrix<double, kT, 1>::Zero();
      m.Minus(c.data(), xd, t.data());
      return (J_r_tau * t).eval();
    }, x.coeffs());
  }
}
