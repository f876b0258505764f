// wolfpack/lie/se2.hpp — SE(2), planar poses, stored as (x, y, cos θ, sin θ).
//
// What: lie::SE2<S> (aliases SE2d, SE2f): rigid motions of the plane with the full group API of
// docs/conventions.md — exp/log, compose, inverse, act, ⊕/⊖, between, adjoint, Jr/Jl and inverses,
// and every operation's Jacobians (right convention). Map<SE2<S>> views 4 scalars in place.
//
// Minimal use:
//   using wolfpack::lie::SE2d;
//   SE2d T_w_b(1.0, 2.0, 0.5);                        // x, y, θ
//   Eigen::Vector2d p_w = T_w_b.act(p_b);             // R p + t
//   Eigen::Vector3d d = T_w_b.minus(T_w_a);           // (ρx, ρy, θ)
//
// Invariants: (cos θ, sin θ) has unit norm (normalized on construction from coefficients, kept by
// compose). Tangent order (ρx, ρy, θ); Exp(ρ, θ) = (V(θ) ρ, R(θ)) with V = [[a, −θb], [θb, a]],
// a = sin θ/θ, b = (1 − cos θ)/θ², each with a series near θ = 0.
//
// WARNING:
//   * ρ is not the translation: translation() = V(θ) ρ.
//   * log() returns θ ∈ (−π, π].
#pragma once

#include <wolfpack/lie/detail/lie_group_base.hpp>
#include <wolfpack/lie/detail/math.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/lie/so2.hpp>

#include <Eigen/Core>

#include <cmath>

namespace wolfpack::lie {

template <class S>
class SE2;

namespace detail {

template <class D>
class SE2Base;

template <class S>
struct Traits<SE2<S>> {
  using Scalar = S;
  using Group = SE2<S>;
  static constexpr int kDim = 2;
  static constexpr int kTangentDim = 3;
  static constexpr int kAmbientDim = 4;
  template <class D>
  using Base = SE2Base<D>;
  template <class T>
  using Rebind = SE2<T>;
};

template <class Derived>
class SE2Base : public LieGroupBase<Derived> {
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
  using Rotation = Eigen::Matrix<Scalar, 2, 2>;
  using LieAlgebra = Eigen::Matrix<Scalar, 3, 3>;
  using Translation = Eigen::Matrix<Scalar, 2, 1>;

  static Group identity() {
    Coeffs c;
    c << Scalar(0), Scalar(0), Scalar(1), Scalar(0);
    return Group(c, kUnchecked);
  }

  /// Exp(ρ, θ) = (V(θ)ρ, R(θ));  J_out_tau = Jr(τ).
  static Group exp(const Tangent& tau, Jacobian* J_out_tau = nullptr) {
    const Angle<Scalar> ang = Angle<Scalar>::fromSigned(tau[2]);
    const Scalar a = ang.a(), tb = tau[2] * ang.b();  // sin θ/θ, (1 − cos θ)/θ
    Coeffs c;
    c << a * tau[0] - tb * tau[1], tb * tau[0] + a * tau[1], Scalar(1) - tau[2] * tb, tau[2] * a;
    if (J_out_tau) *J_out_tau = rjacFrom(tau, ang);
    return Group(c, kUnchecked);
  }

  /// Log(T) = (V(θ)⁻¹ t, θ);  J_tau_self = Jr⁻¹(τ).
  Tangent log(Jacobian* J_tau_self = nullptr) const {
    const Scalar th = angle();
    const Scalar h = halfCot(th, coeffs()[2], coeffs()[3]);
    const Scalar x = coeffs()[0], y = coeffs()[1], ht = Scalar(0.5) * th;
    const Tangent tau(h * x + ht * y, -ht * x + h * y, th);
    if (J_tau_self) *J_tau_self = rjacInvFrom(tau, h);
    return tau;
  }

  /// R p + t;  J_out_self = [R, R [−p_y, p_x]ᵀ] (2×3),  J_out_p = R.
  Point act(const Point& p, Eigen::Matrix<Scalar, 2, 3>* J_out_self = nullptr,
            Eigen::Matrix<Scalar, 2, 2>* J_out_p = nullptr) const {
    const Rotation R = rotation();
    if (J_out_self) {
      J_out_self->template leftCols<2>() = R;
      J_out_self->col(2) = R * Point(-p[1], p[0]);
    }
    if (J_out_p) *J_out_p = R;
    return R * p + translation();
  }

  /// Ad = [[R, (y, −x)ᵀ], [0, 1]].
  Jacobian adjoint() const {
    Jacobian A;
    A << coeffs()[2], -coeffs()[3], coeffs()[1],  //
        coeffs()[3], coeffs()[2], -coeffs()[0],   //
        Scalar(0), Scalar(0), Scalar(1);
    return A;
  }

  static Jacobian rjac(const Tangent& tau) { return rjacFrom(tau, Angle<Scalar>::fromSigned(tau[2])); }
  static Jacobian rjacInv(const Tangent& tau) {
    using std::cos;
    using std::sin;
    const Scalar th = tau[2];
    return rjacInvFrom(tau, halfCot(th, cos(th), sin(th)));
  }

  /// τ∧ = [[0, −θ, ρx], [θ, 0, ρy], [0, 0, 0]], and its inverse.
  static LieAlgebra hat(const Tangent& tau) {
    LieAlgebra m;
    m << Scalar(0), -tau[2], tau[0], tau[2], Scalar(0), tau[1], Scalar(0), Scalar(0), Scalar(0);
    return m;
  }
  static Tangent vee(const LieAlgebra& m) { return Tangent(m(0, 2), m(1, 2), m(1, 0)); }

  Scalar x() const { return coeffs()[0]; }
  Scalar y() const { return coeffs()[1]; }
  Scalar angle() const {
    using std::atan2;
    return atan2(coeffs()[3], coeffs()[2]);
  }
  Translation translation() const { return coeffs().template head<2>(); }
  Rotation rotation() const {
    Rotation R;
    R << coeffs()[2], -coeffs()[3], coeffs()[3], coeffs()[2];
    return R;
  }
  SO2<Scalar> so2() const { return SO2<Scalar>(coeffs().template tail<2>(), kUnchecked); }
  /// The homogeneous matrix [[R, t], [0, 1]].
  LieAlgebra matrix() const {
    LieAlgebra m = LieAlgebra::Identity();
    m.template topLeftCorner<2, 2>() = rotation();
    m.template topRightCorner<2, 1>() = translation();
    return m;
  }
  const auto& coeffs() const { return this->derived().coeffs(); }

 protected:
  /// (θ/2)·cot(θ/2) = θ sin θ / (2(1 − cos θ)) = 1 − θ² d(θ²): the diagonal of V(θ)⁻¹.
  static Scalar halfCot(const Scalar& th, const Scalar& c, const Scalar& s) {
    const Scalar th2 = th * th;
    if (th2 < seriesThresholdSq<Scalar>()) return Scalar(1) - th2 * Angle<Scalar>::fromSq(th2).d();
    return th * s / (Scalar(2) * (Scalar(1) - c));
  }
  /// Jr = [[a, θb, θcρx − bρy], [−θb, a, bρx + θcρy], [0, 0, 1]].
  static Jacobian rjacFrom(const Tangent& tau, const Angle<Scalar>& ang) {
    const Scalar th = tau[2], a = ang.a(), b = ang.b(), tc = th * ang.c();
    Jacobian J;
    J << a, th * b, tc * tau[0] - b * tau[1],  //
        -th * b, a, b * tau[0] + tc * tau[1],  //
        Scalar(0), Scalar(0), Scalar(1);
    return J;
  }
  /// Jr⁻¹ = [[M⁻¹, −M⁻¹ v], [0, 1]] with M⁻¹ = [[h, −θ/2], [θ/2, h]] and v the last column of Jr.
  static Jacobian rjacInvFrom(const Tangent& tau, const Scalar& h) {
    const Angle<Scalar> ang = Angle<Scalar>::fromSigned(tau[2]);
    const Scalar th = tau[2], b = ang.b(), tc = th * ang.c(), ht = Scalar(0.5) * th;
    const Scalar v0 = tc * tau[0] - b * tau[1], v1 = b * tau[0] + tc * tau[1];
    Jacobian J;
    J << h, -ht, -(h * v0 - ht * v1),  //
        ht, h, -(ht * v0 + h * v1),    //
        Scalar(0), Scalar(0), Scalar(1);
    return J;
  }

  Group composeImpl(const Group& other) const {
    const Scalar c1 = coeffs()[2], s1 = coeffs()[3];
    const auto& o = other.coeffs();
    Coeffs c;
    c << coeffs()[0] + c1 * o[0] - s1 * o[1], coeffs()[1] + s1 * o[0] + c1 * o[1],  //
        c1 * o[2] - s1 * o[3], s1 * o[2] + c1 * o[3];
    auto cs = c.template tail<2>();
    renormalize(cs);
    return Group(c, kUnchecked);
  }
  Group invertImpl() const {
    const Scalar x = coeffs()[0], y = coeffs()[1], c = coeffs()[2], s = coeffs()[3];
    Coeffs r;
    r << -c * x - s * y, s * x - c * y, c, -s;
    return Group(r, kUnchecked);
  }
};

}  // namespace detail

template <class S>
class SE2 : public detail::SE2Base<SE2<S>> {
  using Base = detail::SE2Base<SE2<S>>;

 public:
  using typename Base::Coeffs;
  using typename Base::Scalar;
  using typename Base::Translation;

  /// The identity.
  SE2() : SE2(Base::identity()) {}
  /// From x, y and the angle θ (rad).
  SE2(const Scalar& x, const Scalar& y, const Scalar& theta) {
    using std::cos;
    using std::sin;
    coeffs_ << x, y, cos(theta), sin(theta);
  }
  /// From a translation and a rotation.
  SE2(const Translation& t, const SO2<Scalar>& R) {
    coeffs_.template head<2>() = t;
    coeffs_.template tail<2>() = R.coeffs();
  }
  /// From (x, y, cos θ, sin θ); the rotation part is normalized.
  explicit SE2(const Coeffs& c) : coeffs_(c) { coeffs_.template tail<2>().normalize(); }
  SE2(const Coeffs& c, detail::Unchecked) : coeffs_(c) {}

  const Coeffs& coeffs() const { return coeffs_; }
  Scalar* data() { return coeffs_.data(); }

 private:
  Coeffs coeffs_;
};

using SE2d = SE2<double>;
using SE2f = SE2<float>;

}  // namespace wolfpack::lie
