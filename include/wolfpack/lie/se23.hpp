// wolfpack/lie/se23.hpp — SE₂(3), extended poses (R, v, p) for inertial navigation and IMU
// pre-integration, stored as (p, v, q) = (x y z, vx vy vz, qx qy qz qw).
//
// What: lie::SE23<S> (aliases SE23d, SE23f) with the full group API of docs/conventions.md. As a
// matrix it is [[R, v, p], [0, 1, 0], [0, 0, 1]] (5×5); composition is (R₁R₂, v₁ + R₁v₂, p₁ + R₁p₂).
// Tangent order (ρ, ν, θ): position, velocity, rotation parts, 3 each.
//
// Minimal use:
//   using wolfpack::lie::SE23d;
//   SE23d X(p_w_b, v_w_b, q_w_b);                      // position, velocity, Eigen::Quaterniond
//   Eigen::Matrix<double, 9, 9> J_Y_X, J_Y_d;
//   SE23d Y = X.plus(delta, &J_Y_X, &J_Y_d);           // X · Exp(δ)
//
// Invariants: the quaternion has unit norm (normalized on construction from user input, kept by
// compose). Exp(ρ, ν, θ) = (Jl(θ)ρ, Jl(θ)ν, Exp(θ)); Ad = [[R, 0, [p]×R], [0, R, [v]×R], [0, 0, R]];
// Jr = [[Jr(θ), 0, Q(−ρ,−θ)], [0, Jr(θ), Q(−ν,−θ)], [0, 0, Jr(θ)]].
//
// WARNING:
//   * The constructor takes (p, v, q) — position first — matching the storage and tangent order.
//   * This is the group of the "extended pose"; the IMU's gravity and Δt terms are not in it (they
//     belong to the motion model).
//   * act() maps a point as the pose (R, p) does: R x + p; the velocity does not act on points.
#pragma once

#include <wolfpack/lie/detail/lie_group_base.hpp>
#include <wolfpack/lie/detail/so3_math.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/lie/so3.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wolfpack::lie {

template <class S>
class SE23;

namespace detail {

template <class D>
class SE23Base;

template <class S>
struct Traits<SE23<S>> {
  using Scalar = S;
  using Group = SE23<S>;
  static constexpr int kDim = 3;
  static constexpr int kTangentDim = 9;
  static constexpr int kAmbientDim = 10;
  template <class D>
  using Base = SE23Base<D>;
  template <class T>
  using Rebind = SE23<T>;
};

template <class Derived>
class SE23Base : public LieGroupBase<Derived> {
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
  using Velocity = Vec3;
  using Quaternion = Eigen::Quaternion<Scalar>;
  using LieAlgebra = Eigen::Matrix<Scalar, 5, 5>;

  static Group identity() {
    Coeffs c = Coeffs::Zero();
    c[9] = Scalar(1);
    return Group(c, kUnchecked);
  }

  /// Exp(ρ, ν, θ) = (Jl(θ)ρ, Jl(θ)ν, Exp(θ));  J_out_tau = Jr(τ).
  static Group exp(const Tangent& tau, Jacobian* J_out_tau = nullptr) {
    const Vec3 rho = tau.template segment<3>(0), nu = tau.template segment<3>(3), theta = tau.template tail<3>();
    Angle<Scalar> ang;
    Coeffs c;
    c.template tail<4>() = so3::expQuat(theta, ang);
    c.template segment<3>(0) = so3::ljacTimes(theta, ang, rho);
    c.template segment<3>(3) = so3::ljacTimes(theta, ang, nu);
    if (J_out_tau) *J_out_tau = rjacFrom(tau, ang);
    return Group(c, kUnchecked);
  }

  /// Log(X) = (Jl(θ)⁻¹p, Jl(θ)⁻¹v, Log(R));  J_tau_self = Jr⁻¹(τ).
  Tangent log(Jacobian* J_tau_self = nullptr) const {
    Angle<Scalar> ang;
    const Vec3 theta = so3::logQuat(coeffs().template tail<4>(), ang);
    Tangent tau;
    tau.template segment<3>(0) = so3::ljacInvTimes(theta, ang, translation());
    tau.template segment<3>(3) = so3::ljacInvTimes(theta, ang, velocity());
    tau.template tail<3>() = theta;
    if (J_tau_self) *J_tau_self = rjacInvFrom(tau, ang);
    return tau;
  }

  /// R x + p;  J_out_self = [R, 0, −R [x]×] (3×9),  J_out_p = R.
  Point act(const Point& x, Eigen::Matrix<Scalar, 3, 9>* J_out_self = nullptr,
            Eigen::Matrix<Scalar, 3, 3>* J_out_p = nullptr) const {
    const Mat3 R = rotation();
    if (J_out_self) {
      J_out_self->template leftCols<3>() = R;
      J_out_self->template middleCols<3>(3).setZero();
      J_out_self->template rightCols<3>() = -R * skew(x);
    }
    if (J_out_p) *J_out_p = R;
    return R * x + translation();
  }

  /// Ad = [[R, 0, [p]×R], [0, R, [v]×R], [0, 0, R]].
  Jacobian adjoint() const {
    const Mat3 R = rotation();
    return blocks(R, skew(translation()) * R, skew(velocity()) * R);
  }

  static Jacobian rjac(const Tangent& tau) {
    return rjacFrom(tau, Angle<Scalar>::fromSq(tau.template tail<3>().squaredNorm()));
  }
  static Jacobian rjacInv(const Tangent& tau) {
    return rjacInvFrom(tau, Angle<Scalar>::fromSq(tau.template tail<3>().squaredNorm()));
  }

  /// τ∧ = [[[θ]×, ν, ρ], [0, 0, 0], [0, 0, 0]] (5×5), and its inverse.
  static LieAlgebra hat(const Tangent& tau) {
    LieAlgebra m = LieAlgebra::Zero();
    m.template topLeftCorner<3, 3>() = skew(tau.template tail<3>());
    m.template block<3, 1>(0, 3) = tau.template segment<3>(3);
    m.template block<3, 1>(0, 4) = tau.template segment<3>(0);
    return m;
  }
  static Tangent vee(const LieAlgebra& m) {
    Tangent t;
    t.template segment<3>(0) = m.template block<3, 1>(0, 4);
    t.template segment<3>(3) = m.template block<3, 1>(0, 3);
    t.template tail<3>() = Vec3(m(2, 1), m(0, 2), m(1, 0));
    return t;
  }

  Translation translation() const { return coeffs().template segment<3>(0); }
  Velocity velocity() const { return coeffs().template segment<3>(3); }
  Rotation rotation() const { return quat().toRotationMatrix(); }
  Quaternion quaternion() const { return Quaternion(quat()); }
  SO3<Scalar> so3() const { return SO3<Scalar>(coeffs().template tail<4>(), kUnchecked); }
  /// The 5×5 matrix [[R, v, p], [0, 1, 0], [0, 0, 1]].
  LieAlgebra matrix() const {
    LieAlgebra m = LieAlgebra::Identity();
    m.template topLeftCorner<3, 3>() = rotation();
    m.template block<3, 1>(0, 3) = velocity();
    m.template block<3, 1>(0, 4) = translation();
    return m;
  }
  const auto& coeffs() const { return this->derived().coeffs(); }

 protected:
  Eigen::Map<const Quaternion> quat() const { return Eigen::Map<const Quaternion>(coeffs().data() + 6); }

  static Jacobian rjacFrom(const Tangent& tau, const Angle<Scalar>& ang) {
    const Vec3 rho = tau.template segment<3>(0), nu = tau.template segment<3>(3), theta = tau.template tail<3>();
    const Mat3 Jr = so3::rjac(theta, ang);
    return blocks(Jr, so3::qBlock<Scalar>(-rho, -theta, ang), so3::qBlock<Scalar>(-nu, -theta, ang));
  }
  static Jacobian rjacInvFrom(const Tangent& tau, const Angle<Scalar>& ang) {
    const Vec3 rho = tau.template segment<3>(0), nu = tau.template segment<3>(3), theta = tau.template tail<3>();
    const Mat3 Ji = so3::rjacInv(theta, ang);
    return blocks(Ji, -Ji * so3::qBlock<Scalar>(-rho, -theta, ang) * Ji,
                  -Ji * so3::qBlock<Scalar>(-nu, -theta, ang) * Ji);
  }
  /// [[D, 0, Up], [0, D, Uv], [0, 0, D]]: the shape of Ad, Jr and Jr⁻¹.
  static Jacobian blocks(const Mat3& D, const Mat3& Up, const Mat3& Uv) {
    Jacobian J = Jacobian::Zero();
    J.template block<3, 3>(0, 0) = D;
    J.template block<3, 3>(3, 3) = D;
    J.template block<3, 3>(6, 6) = D;
    J.template block<3, 3>(0, 6) = Up;
    J.template block<3, 3>(3, 6) = Uv;
    return J;
  }

  Group composeImpl(const Group& other) const {
    const auto q1 = quat();
    const auto& o = other.coeffs();
    Coeffs c;
    c.template segment<3>(0) = translation() + q1 * Vec3(o.template segment<3>(0));
    c.template segment<3>(3) = velocity() + q1 * Vec3(o.template segment<3>(3));
    c.template tail<4>() = (q1 * Eigen::Map<const Quaternion>(o.data() + 6)).coeffs();
    auto q = c.template tail<4>();
    renormalize(q);
    return Group(c, kUnchecked);
  }
  Group invertImpl() const {
    const Quaternion qi = quat().conjugate();
    Coeffs c;
    c.template segment<3>(0) = -(qi * translation());
    c.template segment<3>(3) = -(qi * velocity());
    c.template tail<4>() = qi.coeffs();
    return Group(c, kUnchecked);
  }
};

}  // namespace detail

template <class S>
class SE23 : public detail::SE23Base<SE23<S>> {
  using Base = detail::SE23Base<SE23<S>>;

 public:
  using typename Base::Coeffs;
  using typename Base::Quaternion;
  using typename Base::Rotation;
  using typename Base::Scalar;
  using typename Base::Translation;
  using typename Base::Velocity;

  /// The identity.
  SE23() : SE23(Base::identity()) {}
  /// From position, velocity and orientation (normalized).
  SE23(const Translation& p, const Velocity& v, const Quaternion& q) { set(p, v, q.coeffs().normalized()); }
  /// From position, velocity and orientation.
  SE23(const Translation& p, const Velocity& v, const SO3<Scalar>& R) { set(p, v, R.coeffs()); }
  /// From (p, v, qx qy qz qw); the quaternion is normalized.
  explicit SE23(const Coeffs& c) : coeffs_(c) { coeffs_.template tail<4>().normalize(); }
  SE23(const Coeffs& c, detail::Unchecked) : coeffs_(c) {}

  const Coeffs& coeffs() const { return coeffs_; }
  Scalar* data() { return coeffs_.data(); }

 private:
  void set(const Translation& p, const Velocity& v, const Eigen::Matrix<Scalar, 4, 1>& q) {
    coeffs_.template segment<3>(0) = p;
    coeffs_.template segment<3>(3) = v;
    coeffs_.template tail<4>() = q;
  }
  Coeffs coeffs_;
};

using SE23d = SE23<double>;
using SE23f = SE23<float>;

}  // namespace wolfpack::lie
