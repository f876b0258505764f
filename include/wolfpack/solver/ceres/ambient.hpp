// wolfpack/solver/ceres/ambient.hpp — a group's Jacobians in its stored coefficients, and the
// conversion of a factor's tangent Jacobian into the ambient one Ceres asks for.
//
// What: for any lie group G<double> (lie/), at a point x given by its kAmbientDim coefficients:
//   plusJacobian<G>(x)   P(x) = d coeffs(x ⊕ δ)/dδ at δ = 0          (kAmbientDim × kTangentDim)
//   minusJacobian<G>(x)  M(x) = d (π(y) ⊖ x)/dy at y = x               (kTangentDim × kAmbientDim)
//   ambientJacobian<G>(x, J_r_tau)  J_r_x = J_r_τ · M(x)               (rows × kAmbientDim)
//   writeAmbientJacobian<G>(x, J_r_tau, out)  the same, into Ceres's row-major jacobians[k]
// where π is the closest point of the manifold (G's normalizing constructor from coefficients:
// unit quaternion / unit complex part rescaled, vector parts untouched).
//
// How P and M are derived, once for every group:
//   * P(x) in closed form for lie/'s groups, from x·Exp(δ) at δ = 0: a rotation matrix R(x) on each
//     vector part (SE2, SE3: translation; SE23: position and velocity), (−s, c) for SO2's (c, s),
//     ½ [w I + [v]×; −vᵀ] for a quaternion (v, w) (q ⊗ (δ/2, 1)), I for Rn, the elements' blocks on
//     the diagonal for a Bundle. Any other group: forward-mode differentiation of its own plus(), one
//     evaluation of x.cast<Jet>() ⊕ δ with δ_j = Jet(0, j) (exact, no per-group formula; tests/solver/
//     checks both ways agree). The closed forms are there for cost: under the sanitizers the Jet
//     plus of SE23 alone compiled to a quarter of its test's code, and Ceres calls P at every
//     Jacobian evaluation.
//   * M(x) = (EᵀE)⁻¹ P(x)ᵀ with E = P(identity). For every group of lie/ the coefficients of x·g are
//     an orthogonal map of those of g (rotation matrices act on the vector parts, quaternion or complex
//     multiplication on the rotation part), so P(x) = A(x)·E with A(x) orthogonal and P(x)ᵀP(x) = EᵀE
//     is a constant. Hence M·P = (EᵀE)⁻¹ PᵀP = I, and M is P's Moore–Penrose pseudo-inverse: it
//     vanishes on the normal directions (the quaternion's radial one), which is exactly the
//     derivative of ⊖ composed with the projection π. (The tests check PᵀP = EᵀE at random points.)
//     For lie/'s groups EᵀE is diagonal (1 per vector or SO2 coordinate, ¼ per quaternion one), so
//     (EᵀE)⁻¹ is a diagonal scaling; only a group without a closed form gets a matrix inverse.
//
// Why J_r_x = J_r_τ · M is the right thing to hand to Ceres: Ceres never uses J_r_x alone; it
// forms the tangent Jacobian J_r_x · P(x) (and solves for δ in the tangent). With J_r_x = J_r_τ · M,
//   J_r_x · P = J_r_τ · (M · P) = J_r_τ    exactly (up to one rounding),
// so the solver sees the factor's analytic tangent Jacobian unchanged. Any left inverse of P would
// do that; the pseudo-inverse also makes J_r_x the true ambient derivative of r(π(y)), so a
// finite-difference check in ambient coordinates of the projected residual agrees with it entry by
// entry (tests/solver/). A consequence: J_r_x is right under ANY manifold on the block whose Plus
// stays on the group — e.g. ceres::EigenQuaternionManifold, a left half-angle perturbation: Ceres
// then forms J_r_x · P_other = J_r_τ · dτ/dδ_other, the chain rule (tested with GradientChecker).
//
// Minimal use (inside a ceres::CostFunction::Evaluate):
//   const Eigen::Matrix<double, 15, 3> J_r_q = J_tangent;     // the factor's Jacobian in q's tangent
//   if (jacobians && jacobians[2]) writeAmbientJacobian<lie::SO3d>(parameters[2], J_r_q, jacobians[2]);
//
// Invariants: x holds a valid element (unit quaternion, unit complex …), as lie::Map requires.
// Everything is fixed-size, allocation-free and never throws.
//
// WARNING
//  * The orthogonality argument holds for lie/'s groups (SO2, SE2, SO3, SE3, SE23, Rn, Bundles of
//    them). A group whose left translation scales its coefficients (Sim3, a non-unit
//    parametrization) needs its own M: the law test M·P = I in tests/solver/ would fail for it.
//  * writeAmbientJacobian writes row-major (Ceres's layout); ambientJacobian returns an Eigen
//    (column-major) matrix. Do not mix them up.
//  * The tangent Jacobian must be in the group's own tangent order (docs/conventions.md).
#pragma once

#include <wolfpack/lie/bundle.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/lie/rn.hpp>

#include <ceres/jet.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <type_traits>

namespace wolfpack::lie {  // the groups with a closed-form P (their headers stay the user's choice)
template <class S>
class SO2;
template <class S>
class SO3;
template <class S>
class SE2;
template <class S>
class SE3;
template <class S>
class SE23;
}  // namespace wolfpack::lie

namespace wolfpack::ceres_backend {

namespace detail {

template <class G>
struct IsRn : std::false_type {};
template <class S, int N>
struct IsRn<lie::Rn<S, N>> : std::true_type {};

/// Which closed form of P a group has (kNone: forward-mode differentiation).
enum class PlusForm { kNone, kSO2, kSO3, kSE2, kSE3, kSE23, kBundle };
template <class G>
inline constexpr PlusForm kPlusForm = PlusForm::kNone;
template <>
inline constexpr PlusForm kPlusForm<lie::SO2<double>> = PlusForm::kSO2;
template <>
inline constexpr PlusForm kPlusForm<lie::SO3<double>> = PlusForm::kSO3;
template <>
inline constexpr PlusForm kPlusForm<lie::SE2<double>> = PlusForm::kSE2;
template <>
inline constexpr PlusForm kPlusForm<lie::SE3<double>> = PlusForm::kSE3;
template <>
inline constexpr PlusForm kPlusForm<lie::SE23<double>> = PlusForm::kSE23;
template <class... G>
inline constexpr PlusForm kPlusForm<lie::Bundle<G...>> = PlusForm::kBundle;

/// ½ [w I + [v]×; −vᵀ] = d (q ⊗ Exp(θ))/dθ at θ = 0, for q = (x, y, z, w) of unit norm.
inline Eigen::Matrix<double, 4, 3> quaternionPlusJacobian(const double* q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  Eigen::Matrix<double, 4, 3> P;
  P << w, -z, y,  //
      z, w, -x,   //
      -y, x, w,   //
      -x, -y, -z;
  return 0.5 * P;
}

inline Eigen::Matrix3d quaternionRotation(const double* q) {
  return Eigen::Map<const Eigen::Quaterniond>(q).toRotationMatrix();
}

/// A lie group value type with scalar double (what a Ceres parameter block can hold).
template <class G>
concept DoubleGroup = requires {
  typename lie::detail::Traits<G>::Group;
  G::kTangentDim;
  G::kAmbientDim;
} && std::is_same_v<typename G::Group, G> && std::is_same_v<typename G::Scalar, double>;

template <class G>
struct CheckDoubleGroup {
  static_assert(DoubleGroup<G>,
                "wolfpack::ceres_backend: G is not a lie group with scalar double (use lie::SO3d, lie::R3d, "
                "lie::Bundle<…> of double groups); Ceres parameter blocks are double");
  static constexpr bool value = true;
};

/// Eigen refuses row-major column vectors: a 1-column row-major matrix is stored as a column.
template <int Rows, int Cols>
using RowMajorMatrix = Eigen::Matrix<double, Rows, Cols, (Cols == 1 && Rows != 1) ? Eigen::ColMajor : Eigen::RowMajor>;

}  // namespace detail

template <class G>
using PlusJacobian = Eigen::Matrix<double, G::kAmbientDim, G::kTangentDim>;
template <class G>
using MinusJacobian = Eigen::Matrix<double, G::kTangentDim, G::kAmbientDim>;

namespace detail {

/// P(x) by one forward-mode evaluation of G's plus (exact; any group).
template <class G>
PlusJacobian<G> plusJacobianForwardMode(const double* x) {
  constexpr int kT = G::kTangentDim;
  using Jet = ceres::Jet<double, kT>;
  using GJet = typename lie::detail::Traits<G>::template Rebind<Jet>;
  const GJet x_jet = lie::Map<const G>(x).template cast<Jet>();
  typename GJet::Tangent delta;
  for (int j = 0; j < kT; ++j) delta[j] = Jet(0.0, j);
  const GJet y = x_jet.plus(delta);
  PlusJacobian<G> P;
  for (int i = 0; i < G::kAmbientDim; ++i) P.row(i) = y.coeffs()[i].v.transpose();
  return P;
}

}  // namespace detail

/// P(x) = d coeffs(x ⊕ δ)/dδ at δ = 0 (closed form for lie/'s groups, forward mode otherwise).
template <class G>
PlusJacobian<G> plusJacobian(const double* x) {
  static_assert(detail::CheckDoubleGroup<G>::value);
  using detail::PlusForm;
  constexpr PlusForm kForm = detail::kPlusForm<G>;
  PlusJacobian<G> P = PlusJacobian<G>::Zero();
  if constexpr (detail::IsRn<G>::value) {
    P.setIdentity();
  } else if constexpr (kForm == PlusForm::kSO2) {  // (c, s)
    P << -x[1], x[0];
  } else if constexpr (kForm == PlusForm::kSO3) {
    P = detail::quaternionPlusJacobian(x);
  } else if constexpr (kForm == PlusForm::kSE2) {  // (x, y, c, s), tangent (ρ, θ)
    P.template topLeftCorner<2, 2>() << x[2], -x[3], x[3], x[2];
    P(2, 2) = -x[3];
    P(3, 2) = x[2];
  } else if constexpr (kForm == PlusForm::kSE3) {  // (t, q), tangent (ρ, θ)
    P.template topLeftCorner<3, 3>() = detail::quaternionRotation(x + 3);
    P.template bottomRightCorner<4, 3>() = detail::quaternionPlusJacobian(x + 3);
  } else if constexpr (kForm == PlusForm::kSE23) {  // (p, v, q), tangent (ρ, ν, θ)
    const Eigen::Matrix3d R = detail::quaternionRotation(x + 6);
    P.template block<3, 3>(0, 0) = R;
    P.template block<3, 3>(3, 3) = R;
    P.template block<4, 3>(6, 6) = detail::quaternionPlusJacobian(x + 6);
  } else if constexpr (kForm == PlusForm::kBundle) {
    using Tr = lie::detail::Traits<G>;
    lie::detail::forEachIndex<Tr::kSize>([&](auto i) {
      using E = typename Tr::template Element<i>;
      P.template block<E::kAmbientDim, E::kTangentDim>(Tr::kAmbientOffsets[i], Tr::kTangentOffsets[i]) =
          plusJacobian<E>(x + Tr::kAmbientOffsets[i]);
    });
  } else {
    P = detail::plusJacobianForwardMode<G>(x);
  }
  return P;
}

/// (EᵀE)⁻¹ with E = P(identity): the constant that turns Pᵀ into P's pseudo-inverse (see the essay).
template <class G>
const Eigen::Matrix<double, G::kTangentDim, G::kTangentDim>& tangentMetricInverse() {
  static const Eigen::Matrix<double, G::kTangentDim, G::kTangentDim> kInverse = [] {
    const G e = G::identity();
    const PlusJacobian<G> E = plusJacobian<G>(e.coeffs().data());
    return Eigen::Matrix<double, G::kTangentDim, G::kTangentDim>((E.transpose() * E).inverse());
  }();
  return kInverse;
}

/// The diagonal of (EᵀE)⁻¹ for the groups with a closed-form P, where EᵀE is diagonal (orthogonal
/// blocks: 1 on vector and SO2 parts, ¼ on a quaternion's): no fixed-size matrix inverse (an LU per
/// tangent size, ~1.8 s of template instantiation each) is instantiated for them.
template <class G>
const Eigen::Matrix<double, G::kTangentDim, 1>& tangentMetricInverseDiagonal() {
  static const Eigen::Matrix<double, G::kTangentDim, 1> kInverse =
      plusJacobian<G>(G::identity().coeffs().data()).colwise().squaredNorm().cwiseInverse().transpose();
  return kInverse;
}

/// M(x) = d(π(y) ⊖ x)/dy at y = x = (EᵀE)⁻¹ P(x)ᵀ; M(x)·P(x) = I.
template <class G>
MinusJacobian<G> minusJacobian(const double* x) {
  static_assert(detail::CheckDoubleGroup<G>::value);
  if constexpr (detail::IsRn<G>::value) {
    (void)x;
    return MinusJacobian<G>::Identity();
  } else if constexpr (detail::kPlusForm<G> != detail::PlusForm::kNone) {
    return tangentMetricInverseDiagonal<G>().asDiagonal() * plusJacobian<G>(x).transpose();
  } else {
    return tangentMetricInverse<G>() * plusJacobian<G>(x).transpose();
  }
}

/// J_r_x = J_r_τ · M(x): the ambient Jacobian whose product with P(x) is J_r_τ again.
template <class G, class Derived>
Eigen::Matrix<double, Derived::RowsAtCompileTime, G::kAmbientDim> ambientJacobian(
    const double* x, const Eigen::MatrixBase<Derived>& J_r_tau) {
  static_assert(Derived::ColsAtCompileTime == G::kTangentDim,
                "wolfpack::ceres_backend::ambientJacobian<G>(x, J_r_tau): J_r_tau must have G::kTangentDim columns");
  static_assert(Derived::RowsAtCompileTime != Eigen::Dynamic,
                "wolfpack::ceres_backend::ambientJacobian<G>(x, J_r_tau): J_r_tau must be fixed-size");
  if constexpr (detail::IsRn<G>::value) {
    (void)x;
    return J_r_tau;
  } else {
    return J_r_tau.lazyProduct(minusJacobian<G>(x));
  }
}

/// ambientJacobian(x, J_r_tau), written into `out`: a row-major rows × kAmbientDim array (Ceres's
/// jacobians[k]).
template <class G, class Derived>
void writeAmbientJacobian(const double* x, const Eigen::MatrixBase<Derived>& J_r_tau, double* out) {
  constexpr int kRows = Derived::RowsAtCompileTime;
  Eigen::Map<detail::RowMajorMatrix<kRows, G::kAmbientDim>> J(out);
  J = ambientJacobian<G>(x, J_r_tau);
}

}  // namespace wolfpack::ceres_backend
