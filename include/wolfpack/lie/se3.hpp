// wolfpack/lie/se3.hpp — SE(3), 3D poses, stored as (p, q) = (x y z, qx qy qz qw).
//
// What: lie::SE3<S> (aliases SE3d, SE3f) with the full group API of docs/conventions.md — exp/log,
// compose, inverse, act, ⊕/⊖, between, adjoint, Jr/Jl and inverses, and the Jacobians of every
// operation (right convention). Map<SE3<S>> views 7 scalars in place (a ceres pose block).
//
// Minimal use:
//   using wolfpack::lie::SE3d;
//   SE3d T_w_b(p_w_b, q_w_b);                         // translation, Eigen::Quaterniond
//   Eigen::Vector3d p_w = T_w_b.act(p_b);             // R p + t
//   Eigen::Matrix<double, 6, 6> J_d_a, J_d_b;
//   Eigen::Matrix<double, 6, 1> d = T_w_b.minus(T_w_a, &J_d_b, &J_d_a);   // (ρ, θ)
//
// Invariants: the quaternion has unit norm (normalized on construction from user input, kept by
// compose). Tangent order (ρ, θ); Exp(ρ, θ) = (Jl(θ) ρ, Exp(θ)), Ad = [[R, [p]×R], [0, R]],
// Jr(ρ, θ) = [[Jr(θ), Q(−ρ, −θ)], [0, Jr(θ)]] with Barfoot's Q (detail/so3_math.hpp).
//
// WARNING:
//   * ρ is not the translation: translation() = Jl(θ) ρ.
//   * Storage is translation first, then quaternion x y z w (manif's order, not Sophus').
//   * J_out_self of act() is 3×6: [R, −R [p]×].
#pragma once

#include <wolfpack/lie/detail/lie_group_base.hpp>
#include <wolfpack/lie/detail/so3_math.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/lie/so3.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wolfpack::lie {

template <class S>
class SE3;

namespace detail {

template <class D>
class SE3Base;

template <class S>
struct Traits<SE3<S>> {
  using Scalar = S;
  using Group = SE3<S>;
  static constexpr int kDim = 3;
  static constexpr int kTangentDim = 6;
  static constexpr int kAmbientDim = 7;
  template <class D>
  using Base = SE3Base<D>;
  template <class T>
  using Rebind = SE3<T>;
};

template <class Derived>
class SE3Base : public LieGroupBase<Derived> {
  using Base = LieGroupBase<Derived>;
  template <class>
  friend class LieGroupBase;
  using Vec3 = Eigen::Matrix<typename Base::Scalar, 3, 1>;
  using Mat3 = Eigen::Matrix<typename Base::Scalar, 3, 3>;

 public:
  using typename Base::Coeffs;
  using typename Base::Group;
  using typename Base::Jacobian;
  using typename Base::Point;
  using typename Base::Scalar;
  using typename Base::Tangent;
  using Rotation = Mat3;
  using Translation = Vec3;
  using Quaternion = Eigen::Quaternion<Scalar>;
  using LieAlgebra = Eigen::Matrix<Scalar, 4, 4>;

  static Group identity() {
    Coeffs c = Coeffs::Zero();
    c[6] = Scalar(1);
    return Group(c, kUnchecked);
  }

  /// Exp(ρ, θ) = (Jl(θ) ρ, Exp(θ));  J_out_tau = Jr(τ).
  static Group exp(const Tangent& tau, Jacobian* J_out_tau = nullptr) {
    const Vec3 rho = tau.template head<3>(), theta = tau.template tail<3>();
    Angle<Scalar> ang;
    Coeffs c;
    c.template tail<4>() = so3::expQuat(theta, ang);
    c.template head<3>() = so3::ljacTimes(theta, ang, rho);
    if (J_out_tau) *J_out_tau = rjacFrom(rho, theta, ang);
    return Group(c, kUnchecked);
  }

  /// Log(T) = (Jl(θ)⁻¹ p, Log(R));  J_tau_self = Jr⁻¹(τ).
  Tangent log(Jacobian* J_tau_self = nullptr) const {
    Angle<Scalar> ang;
    const Vec3 theta = so3::logQuat(coeffs().template tail<4>(), ang);
    const Vec3 rho = so3::ljacInvTimes(theta, ang, Vec3(coeffs().template head<3>()));
    if (J_tau_self) *J_tau_self = rjacInvFrom(rho, theta, ang);
    Tangent tau;
    tau.template head<3>() = rho;
    tau.template tail<3>() = theta;
    return tau;
  }

  /// R x + p;  J_out_self = [R, −R [x]×] (3×6),  J_out_p = R.
  Point act(const Point& x, Eigen::Matrix<Scalar, 3, 6>* J_out_self = nullptr,
            Eigen::Matrix<Scalar, 3, 3>* J_out_p = nullptr) const {
    if (J_out_self || J_out_p) {
      const Mat3 R = rotation();
      if (J_out_self) {
        J_out_self->template leftCols<3>() = R;
        J_out_self->template rightCols<3>() = -R * skew(x);
      }
      if (J_out_p) *J_out_p = R;
      return R * x + translation();
    }
    return quat() * x + translation();
  }

  /// Ad = [[R, [p]× R], [0, R]].
  Jacobian adjoint() const {
    const Mat3 R = rotation();
    Jacobian A;
    A.template topLeftCorner<3, 3>() = R;
    A.template topRightCorner<3, 3>() = skew(translation()) * R;
    A.template bottomLeftCorner<3, 3>().setZero();
    A.template bottomRightCorner<3, 3>() = R;
    return A;
  }

  static Jacobian rjac(const Tangent& tau) {
    const Vec3 theta = tau.template tail<3>();
    return rjacFrom(tau.template head<3>(), theta, Angle<Scalar>::fromSq(theta.squaredNorm()));
  }
  static Jacobian rjacInv(const Tangent& tau) {
    const Vec3 theta = tau.template tail<3>();
    return rjacInvFrom(tau.template head<3>(), theta, Angle<Scalar>::fromSq(theta.squaredNorm()));
  }

  /// τ∧ = [[[θ]×, ρ], [0, 0]], and its inverse.
  static LieAlgebra hat(const Tangent& tau) {
    LieAlgebra m = LieAlgebra::Zero();
    m.template topLeftCorner<3, 3>() = skew(tau.template tail<3>());
    m.template topRightCorner<3, 1>() = tau.template head<3>();
    return m;
  }
  static Tangent vee(const LieAlgebra& m) {
    Tangent t;
    t.template head<3>() = m.template topRightCorner<3, 1>();
    t.template tail<3>() = Vec3(m(2, 1), m(0, 2), m(1, 0));
    return t;
  }

  Translation translation() const { return coeffs().template head<3>(); }
  Rotation rotation() const { return quat().toRotationMatrix(); }
  Quaternion quaternion() const { return Quaternion(quat()); }
  SO3<Scalar> so3() const { return SO3<Scalar>(coeffs().template tail<4>(), kUnchecked); }
  /// The homogeneous matrix [[R, p], [0, 1]].
  LieAlgebra matrix() const {
    LieAlgebra m = LieAlgebra::Identity();
    m.template topLeftCorner<3, 3>() = rotation();
    m.template topRightCorner<3, 1>() = translation();
    return m;
  }
  const auto& coeffs() const { return this->derived().coeffs(); }

 protected:
  Eigen::Map<const Quaternion> quat() const { return Eigen::Map<const Quaternion>(coeffs().data() + 3); }

  static Jacobian rjacFrom(const Vec3& rho, const Vec3& theta, const Angle<Scalar>& ang) {
    const Mat3 Jr = so3::rjac(theta, ang);
    return upperTriangular(Jr, so3::qBlock<Scalar>(-rho, -theta, ang));
  }
  static Jacobian rjacInvFrom(const Vec3& rho, const Vec3& theta, const Angle<Scalar>& ang) {
    const Mat3 Ji = so3::rjacInv(theta, ang);
    return upperTriangular(Ji, -Ji * so3::qBlock<Scalar>(-rho, -theta, ang) * Ji);
  }
  /// [[D, U], [0, D]]
  static Jacobian upperTriangular(const Mat3& D, const Mat3& U) {
    Jacobian J;
    J.template topLeftCorner<3, 3>() = D;
    J.template topRightCorner<3, 3>() = U;
    J.template bottomLeftCorner<3, 3>().setZero();
    J.template bottomRightCorner<3, 3>() = D;
    return J;
  }

  Group composeImpl(const Group& other) const {
    const auto q1 = quat();
    const Eigen::Map<const Quaternion> q2(other.coeffs().data() + 3);
    Coeffs c;
    c.template head<3>() = translation() + q1 * Vec3(other.coeffs().template head<3>());
    c.template tail<4>() = (q1 * q2).coeffs();
    auto q = c.template tail<4>();
    renormalize(q);
    return Group(c, kUnchecked);
  }
  Group invertImpl() const {
    const Quaternion qi = quat().conjugate();
    Coeffs c;
    c.template head<3>() = -(qi * translation());
    c.template tail<4>() = qi.coeffs();
    return Group(c, kUnchecked);
  }
};

}  // namespace detail

template <class S>
class SE3 : public detail::SE3Base<SE3<S>> {
  using Base = detail::SE3Base<SE3<S>>;

 public:
  using typename Base::Coeffs;
  using typename Base::Quaternion;
  using typename Base::Rotation;
  using typename Base::Scalar;
  using typename Base::Translation;

  /// The identity.
  SE3() : SE3(Base::identity()) {}
  /// From a translation and a quaternion (normalized).
  SE3(const Translation& p, const Quaternion& q) { set(p, q.coeffs().normalized()); }
  /// From a translation and a rotation matrix (the quaternion is normalized).
  SE3(const Translation& p, const Rotation& R) { set(p, Quaternion(R).coeffs().normalized()); }
  /// From a translation and a rotation.
  SE3(const Translation& p, const SO3<Scalar>& R) { set(p, R.coeffs()); }
  /// From (x y z, qx qy qz qw); the quaternion is normalized.
  explicit SE3(const Coeffs& c) : coeffs_(c) { coeffs_.template tail<4>().normalize(); }
  SE3(const Coeffs& c, detail::Unchecked) : coeffs_(c) {}

  const Coeffs& coeffs() const { return coeffs_; }
  Scalar* data() { return coeffs_.data(); }

 private:
  void set(const Translation& p, const Eigen::Matrix<Scalar, 4, 1>& q) {
    coeffs_.template head<3>() = p;
    coeffs_.template tail<4>() = q;
  }
  Coeffs coeffs_;
};

using SE3d = SE3<double>;
using SE3f = SE3<float>;

}  // namespace wolfpack::lie
