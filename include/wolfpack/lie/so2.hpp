// wolfpack/lie/so2.hpp — SO(2), planar rotations, stored as a unit complex number (cos θ, sin θ).
//
// What: lie::SO2<S> (aliases SO2d, SO2f) with the full group API of docs/conventions.md. SO(2) is
// commutative: Ad = 1 and every right/left Jacobian is 1.
//
// Minimal use:
//   using wolfpack::lie::SO2d;
//   SO2d R(0.3);                                   // from an angle
//   Eigen::Vector2d p_w = R.act(Eigen::Vector2d(1, 0));
//   double th = R.angle();                         // in (−π, π]
//
// Invariants: coeffs() = (cos θ, sin θ), unit norm. Constructors from coefficients normalize;
// compose keeps the norm with a sqrt-free renormalization. Tangent: θ (1).
//
// WARNING:
//   * Tangent is a 1-vector (Eigen::Matrix<S,1,1>), not a scalar; use angle() for the scalar.
//   * log() wraps to (−π, π]: exp(log(R)) = R but log(exp(θ)) = θ only for |θ| < π.
#pragma once

#include <wolfpack/lie/detail/lie_group_base.hpp>
#include <wolfpack/lie/map.hpp>

#include <Eigen/Core>

#include <cmath>

namespace wolfpack::lie {

template <class S>
class SO2;

namespace detail {

template <class D>
class SO2Base;

template <class S>
struct Traits<SO2<S>> {
  using Scalar = S;
  using Group = SO2<S>;
  static constexpr int kDim = 2;
  static constexpr int kTangentDim = 1;
  static constexpr int kAmbientDim = 2;
  template <class D>
  using Base = SO2Base<D>;
  template <class T>
  using Rebind = SO2<T>;
};

template <class Derived>
class SO2Base : public LieGroupBase<Derived> {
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
  using LieAlgebra = Eigen::Matrix<Scalar, 2, 2>;

  static Group identity() { return Group(Coeffs::UnitX(), kUnchecked); }

  /// Exp(θ) = (cos θ, sin θ);  J_out_tau = 1.
  static Group exp(const Tangent& theta, Jacobian* J_out_tau = nullptr) {
    using std::cos;
    using std::sin;
    if (J_out_tau) J_out_tau->setIdentity();
    Coeffs c;
    c << cos(theta[0]), sin(theta[0]);
    return Group(c, kUnchecked);
  }
  /// Log(R) = atan2(sin, cos) ∈ (−π, π];  J_tau_self = 1.
  Tangent log(Jacobian* J_tau_self = nullptr) const {
    if (J_tau_self) J_tau_self->setIdentity();
    return Tangent(angle());
  }

  /// R·p;  J_out_self = R [−p_y, p_x]ᵀ (2×1),  J_out_p = R.
  Point act(const Point& p, Eigen::Matrix<Scalar, 2, 1>* J_out_self = nullptr,
            Eigen::Matrix<Scalar, 2, 2>* J_out_p = nullptr) const {
    const Rotation R = rotation();
    if (J_out_self) *J_out_self = R * Point(-p[1], p[0]);
    if (J_out_p) *J_out_p = R;
    return R * p;
  }

  Jacobian adjoint() const { return Jacobian::Identity(); }
  static Jacobian rjac(const Tangent&) { return Jacobian::Identity(); }
  static Jacobian rjacInv(const Tangent&) { return Jacobian::Identity(); }
  static Jacobian ljac(const Tangent&) { return Jacobian::Identity(); }
  static Jacobian ljacInv(const Tangent&) { return Jacobian::Identity(); }

  /// θ∧ = [[0, −θ], [θ, 0]], and its inverse.
  static LieAlgebra hat(const Tangent& theta) {
    LieAlgebra m;
    m << Scalar(0), -theta[0], theta[0], Scalar(0);
    return m;
  }
  static Tangent vee(const LieAlgebra& m) { return Tangent(m(1, 0)); }

  Scalar angle() const {
    using std::atan2;
    return atan2(coeffs()[1], coeffs()[0]);
  }
  Rotation rotation() const {
    const Scalar c = coeffs()[0], s = coeffs()[1];
    Rotation R;
    R << c, -s, s, c;
    return R;
  }
  Rotation matrix() const { return rotation(); }
  const auto& coeffs() const { return this->derived().coeffs(); }

 protected:
  Group composeImpl(const Group& other) const {
    const Scalar c1 = coeffs()[0], s1 = coeffs()[1], c2 = other.coeffs()[0], s2 = other.coeffs()[1];
    Coeffs c;
    c << c1 * c2 - s1 * s2, s1 * c2 + c1 * s2;
    renormalize(c);
    return Group(c, kUnchecked);
  }
  Group invertImpl() const {
    Coeffs c;
    c << coeffs()[0], -coeffs()[1];
    return Group(c, kUnchecked);
  }
};

}  // namespace detail

template <class S>
class SO2 : public detail::SO2Base<SO2<S>> {
  using Base = detail::SO2Base<SO2<S>>;

 public:
  using typename Base::Coeffs;
  using typename Base::Scalar;

  /// The identity.
  SO2() : coeffs_(Coeffs::UnitX()) {}
  /// From an angle θ (rad).
  explicit SO2(const Scalar& theta) : SO2(Base::exp(typename Base::Tangent(theta))) {}
  /// From (cos θ, sin θ); normalized.
  explicit SO2(const Coeffs& cos_sin) : coeffs_(cos_sin.normalized()) {}
  SO2(const Coeffs& cos_sin, detail::Unchecked) : coeffs_(cos_sin) {}

  const Coeffs& coeffs() const { return coeffs_; }
  Scalar* data() { return coeffs_.data(); }

 private:
  Coeffs coeffs_;
};

using SO2d = SO2<double>;
using SO2f = SO2<float>;

}  // namespace wolfpack::lie
