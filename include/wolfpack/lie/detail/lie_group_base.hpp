// wolfpack/lie/detail/lie_group_base.hpp — the CRTP base shared by every group and its Map (not API).
//
// Layering (three small pieces, no macros):
//   LieGroupBase<D>   everything that follows from the group laws alone: inverse/compose Jacobians via
//                     the adjoint, between, plus, minus, ljac/ljacInv, cast, isApprox, operators;
//   XxxBase<D>        (in each group header) the group's own math on D's coefficients: exp, log, act,
//                     adjoint, rjac, rjacInv, hat/vee, accessors, and the two hooks
//                     `composeImpl(const Group&)` and `invertImpl()`;
//   Xxx<S> / Map<Xxx<S>> / Map<const Xxx<S>>
//                     storage only: owned `Coeffs coeffs_` or an Eigen::Map over a Scalar*.
// D (the derived type) provides `coeffs()`; detail::Traits<value type> provides the sizes, the scalar,
// the group base template and the scalar rebinding used by cast().
//
// Jacobians follow the right convention: X ⊕ τ = X·Exp(τ), Y ⊖ X = Log(X⁻¹·Y), and
// J_out_in = d(out ⊖ out₀)/dτ_in; each is computed only when its pointer is non-null.
#pragma once

#include <wolfpack/lie/detail/math.hpp>

#include <Eigen/Core>

#include <type_traits>

namespace wolfpack::lie {

template <class G>
class Map;

namespace detail {

/// Specialized by every group value type G<S>:
///   Scalar, Group (= G<S>), kDim, kTangentDim, kAmbientDim,
///   template <class D> using Base = the group's CRTP base,
///   template <class T> using Rebind = G<T>.
template <class T>
struct Traits;  // an error here means: T is not a wolfpack::lie group (nor a Map of one)

template <class G>
struct Traits<Map<G>> : Traits<std::remove_const_t<G>> {};

/// Whether D's coefficients may be written (false only for Map<const G>).
template <class D>
inline constexpr bool kIsMutable = true;
template <class G>
inline constexpr bool kIsMutable<Map<const G>> = false;

template <class Derived>
class LieGroupBase {
  using Tr = Traits<Derived>;

 public:
  using Scalar = typename Tr::Scalar;
  using Group = typename Tr::Group;  ///< the value type (what operations return)
  static constexpr int kDim = Tr::kDim;
  static constexpr int kTangentDim = Tr::kTangentDim;
  static constexpr int kAmbientDim = Tr::kAmbientDim;
  using Tangent = Eigen::Matrix<Scalar, kTangentDim, 1>;
  using Coeffs = Eigen::Matrix<Scalar, kAmbientDim, 1>;
  using Jacobian = Eigen::Matrix<Scalar, kTangentDim, kTangentDim>;
  using Point = Eigen::Matrix<Scalar, kDim, 1>;

  const Derived& derived() const { return static_cast<const Derived&>(*this); }
  Derived& derived() { return static_cast<Derived&>(*this); }

  /// X⁻¹;  J_out_self = −Ad(X).
  Group inverse(Jacobian* J_out_self = nullptr) const {
    if (J_out_self) *J_out_self = -derived().adjoint();
    return derived().invertImpl();
  }

  /// X·Y;  J_out_self = Ad(Y)⁻¹ = Ad(Y⁻¹),  J_out_other = I.
  Group compose(const Group& other, Jacobian* J_out_self = nullptr, Jacobian* J_out_other = nullptr) const {
    if (J_out_self) *J_out_self = other.invertImpl().adjoint();
    if (J_out_other) J_out_other->setIdentity();
    return derived().composeImpl(other);
  }

  /// X⁻¹·Y;  J_out_self = −Ad((X⁻¹Y)⁻¹),  J_out_other = I.
  Group between(const Group& other, Jacobian* J_out_self = nullptr, Jacobian* J_out_other = nullptr) const {
    const Group d = derived().invertImpl().composeImpl(other);
    if (J_out_self) *J_out_self = -d.invertImpl().adjoint();
    if (J_out_other) J_out_other->setIdentity();
    return d;
  }

  /// X ⊕ τ = X·Exp(τ);  J_out_self = Ad(Exp(τ))⁻¹,  J_out_tau = Jr(τ).
  Group plus(const Tangent& tau, Jacobian* J_out_self = nullptr, Jacobian* J_out_tau = nullptr) const {
    const Group e = Group::exp(tau, J_out_tau);
    if (J_out_self) *J_out_self = e.invertImpl().adjoint();
    return derived().composeImpl(e);
  }

  /// X ⊖ Y = Log(Y⁻¹·X) = τ;  J_out_self = Jr⁻¹(τ),  J_out_other = −Jl⁻¹(τ).
  Tangent minus(const Group& other, Jacobian* J_out_self = nullptr, Jacobian* J_out_other = nullptr) const {
    const Tangent tau = other.invertImpl().composeImpl(derived()).log();
    if (J_out_self) *J_out_self = Group::rjacInv(tau);
    if (J_out_other) *J_out_other = -Group::ljacInv(tau);
    return tau;
  }

  /// Left Jacobian Jl(τ) = Jr(−τ), and its inverse.
  static Jacobian ljac(const Tangent& tau) { return Group::rjac(-tau); }
  static Jacobian ljacInv(const Tangent& tau) { return Group::rjacInv(-tau); }

  /// The same element with another scalar (double → float, double → ceres::Jet …).
  template <class T>
  typename Tr::template Rebind<T> cast() const {
    return typename Tr::template Rebind<T>(derived().coeffs().template cast<T>(), kUnchecked);
  }

  /// |X ⊖ Y|² ≤ prec²: an absolute tangent-space distance (a quaternion and its negative are equal).
  bool isApprox(const Group& other, const Scalar& prec = Eigen::NumTraits<Scalar>::dummy_precision()) const {
    return minus(other).squaredNorm() <= prec * prec;
  }

  /// X ← X ⊕ τ, in place (through a Map: updates the mapped storage).
  Derived& operator+=(const Tangent& tau) requires kIsMutable<Derived> {
    return derived() = plus(tau);
  }

  Group operator*(const Group& other) const { return compose(other); }
  Group operator+(const Tangent& tau) const { return plus(tau); }
  Tangent operator-(const Group& other) const { return minus(other); }

 protected:
  LieGroupBase() = default;
  LieGroupBase(const LieGroupBase&) = default;
  LieGroupBase& operator=(const LieGroupBase&) = default;
  ~LieGroupBase() = default;
};

}  // namespace detail
}  // namespace wolfpack::lie
