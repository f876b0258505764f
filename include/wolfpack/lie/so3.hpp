// wolfpack/lie/so3.hpp — SO(3), 3D rotations, stored as a unit quaternion.
//
// What: lie::SO3<S> (aliases SO3d, SO3f) with exp/log, compose, inverse, act on points, ⊕/⊖,
// between, adjoint, right/left Jacobians and their inverses, and the Jacobians of every operation
// (right convention, see docs/conventions.md). lie::Map<SO3<S>> views 4 scalars in place.
//
// Minimal use:
//   using wolfpack::lie::SO3d;
//   Eigen::Matrix3d J_R_w;
//   SO3d R = SO3d::exp(Eigen::Vector3d(0, 0, 0.3), &J_R_w);   // J_R_w = Jr(w)
//   Eigen::Vector3d p_w = R.act(p_b);                        // R · p
//   Eigen::Vector3d w = R.log();                              // back to the tangent
//
// Invariants: coeffs() = (x, y, z, w), Eigen's Quaternion::coeffs() order, of unit norm. Constructors
// from user input (quaternion, coefficients, matrix) normalize; exp, compose and inverse keep the norm
// (compose applies a sqrt-free first-order renormalization). Tangent: the rotation vector θ (3).
// log() returns |θ| ≤ π (the quaternion is flipped to w ≥ 0), accurate up to and at π.
//
// WARNING:
//   * Coefficient order is x y z w, while Eigen::Quaternion's 4-scalar constructor takes w x y z.
//   * rjacInv/ljacInv are singular at |θ| = 2π; log() never returns such a θ.
//   * J_out_self of act() is 3×3 w.r.t. the rotation's right perturbation: −R [p]×.
//   * Default construction gives the identity.
#pragma once

#include <wolfpack/lie/detail/lie_group_base.hpp>
#include <wolfpack/lie/detail/so3_math.hpp>
#include <wolfpack/lie/map.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wolfpack::lie {

template <class S>
class SO3;

namespace detail {

template <class D>
class SO3Base;

template <class S>
struct Traits<SO3<S>> {
  using Scalar = S;
  using Group = SO3<S>;
  static constexpr int kDim = 3;
  static constexpr int kTangentDim = 3;
  static constexpr int kAmbientDim = 4;
  template <class D>
  using Base = SO3Base<D>;
  template <class T>
  using Rebind = SO3<T>;
};

template <class Derived>
class SO3Base : public LieGroupBase<Derived> {
  using Base = LieGroupBase<Derived>;
  template <class>
  friend class LieGroupBase;

 public:
  using typename Base::Coeffs;
  using typename Base::Group;
  using typename Base::Jacobian;
  using typename Base::Point;
  using typename Base::Scalar;
  using typename Base::Tangent;
  using Rotation = Eigen::Matrix<Scalar, 3, 3>;
  using LieAlgebra = Eigen::Matrix<Scalar, 3, 3>;
  using Quaternion = Eigen::Quaternion<Scalar>;

  static Group identity() { return Group(Coeffs::UnitW(), kUnchecked); }

  /// Exp(θ);  J_out_tau = Jr(θ).
  static Group exp(const Tangent& theta, Jacobian* J_out_tau = nullptr) {
    Angle<Scalar> ang;
    const Coeffs q = so3::expQuat(theta, ang);
    if (J_out_tau) *J_out_tau = so3::rjac(theta, ang);
    return Group(q, kUnchecked);
  }

  /// Log(R) = θ, |θ| ≤ π;  J_tau_self = Jr⁻¹(θ).
  Tangent log(Jacobian* J_tau_self = nullptr) const {
    Angle<Scalar> ang;
    const Tangent theta = so3::logQuat(coeffs(), ang);
    if (J_tau_self) *J_tau_self = so3::rjacInv(theta, ang);
    return theta;
  }

  /// R·p;  J_out_self = −R [p]×,  J_out_p = R.
  Point act(const Point& p, Eigen::Matrix<Scalar, 3, 3>* J_out_self = nullptr,
            Eigen::Matrix<Scalar, 3, 3>* J_out_p = nullptr) const {
    if (J_out_self || J_out_p) {
      const Rotation R = rotation();
      if (J_out_self) *J_out_self = -R * skew(p);
      if (J_out_p) *J_out_p = R;
      return R * p;
    }
    return quat() * p;
  }

  /// Ad(R) = R.
  Jacobian adjoint() const { return rotation(); }

  static Jacobian rjac(const Tangent& theta) { return so3::rjac(theta, Angle<Scalar>::fromSq(theta.squaredNorm())); }
  static Jacobian rjacInv(const Tangent& theta) {
    return so3::rjacInv(theta, Angle<Scalar>::fromSq(theta.squaredNorm()));
  }
  static Jacobian ljac(const Tangent& theta) { return rjac(-theta); }
  static Jacobian ljacInv(const Tangent& theta) { return rjacInv(-theta); }

  /// θ∧ = [θ]×, and its inverse.
  static LieAlgebra hat(const Tangent& theta) { return skew(theta); }
  static Tangent vee(const LieAlgebra& m) { return Tangent(m(2, 1), m(0, 2), m(1, 0)); }

  Rotation rotation() const { return quat().toRotationMatrix(); }
  Rotation matrix() const { return rotation(); }
  Quaternion quaternion() const { return Quaternion(quat()); }
  const auto& coeffs() const { return this->derived().coeffs(); }

 protected:
  Eigen::Map<const Quaternion> quat() const { return Eigen::Map<const Quaternion>(coeffs().data()); }

  Group composeImpl(const Group& other) const {
    Coeffs q = (quat() * Eigen::Map<const Quaternion>(other.coeffs().data())).coeffs();
    renormalize(q);
    return Group(q, kUnchecked);
  }
  Group invertImpl() const {
    Coeffs q = coeffs();
    q.template head<3>() = -q.template head<3>();
    return Group(q, kUnchecked);
  }
};

}  // namespace detail

template <class S>
class SO3 : public detail::SO3Base<SO3<S>> {
  using Base = detail::SO3Base<SO3<S>>;

 public:
  using typename Base::Coeffs;
  using typename Base::Quaternion;
  using typename Base::Rotation;
  using typename Base::Scalar;

  /// The identity.
  SO3() : coeffs_(Coeffs::UnitW()) {}
  /// From quaternion coefficients (x, y, z, w); normalized.
  explicit SO3(const Coeffs& q_xyzw) : coeffs_(q_xyzw.normalized()) {}
  /// From a quaternion; normalized.
  explicit SO3(const Quaternion& q) : coeffs_(q.coeffs().normalized()) {}
  /// From a rotation matrix (assumed orthonormal up to round-off); the quaternion is normalized.
  explicit SO3(const Rotation& R) : coeffs_(Quaternion(R).coeffs().normalized()) {}
  /// Coefficients known to be a unit quaternion (no normalization).
  SO3(const Coeffs& q_xyzw, detail::Unchecked) : coeffs_(q_xyzw) {}

  const Coeffs& coeffs() const { return coeffs_; }
  Scalar* data() { return coeffs_.data(); }

 private:
  Coeffs coeffs_;
};

using SO3d = SO3<double>;
using SO3f = SO3<float>;

/// What a user-given rotation matrix must satisfy (the readers' error messages quote it).
inline constexpr const char* kRotationMatrixRule = "R^T R = I to 1e-6, det R > 0";
/// Whether R is a rotation matrix: ‖RᵀR − I‖ < 1e-6 and det R > 0 (false for NaN entries). SO3(R)
/// assumes it; a reflection or a scaled matrix would otherwise give an unrelated quaternion.
template <class S>
bool isRotationMatrix(const Eigen::Matrix<S, 3, 3>& R) {
  return (R.transpose() * R - Eigen::Matrix<S, 3, 3>::Identity()).norm() < S(1e-6) && R.determinant() > S(0);
}

}  // namespace wolfpack::lie
