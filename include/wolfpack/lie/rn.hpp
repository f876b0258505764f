// wolfpack/lie/rn.hpp — ℝⁿ as a Lie group under addition (positions, velocities, biases …).
//
// What: lie::Rn<S, N> (aliases R1d … R6d, R1f … R6f, and Rnd<N>/Rnf<N>) with the full group API, so
// that vectors and rotations can be handled by the same generic code (state blocks, Bundle, the
// Jacobian checker). Exp and Log are the identity map, compose is +, every Jacobian is ±I.
//
// Minimal use:
//   using wolfpack::lie::R3d;
//   R3d p(Eigen::Vector3d(1, 2, 3));
//   R3d q = p.plus(Eigen::Vector3d(0.1, 0, 0));   // (1.1, 2, 3)
//   Eigen::Vector3d d = q.minus(p);                // (0.1, 0, 0)
//   Eigen::Vector3d x = p.act(Eigen::Vector3d::Zero());   // translation: x + p
//
// Invariants: none; coeffs() is the vector itself (kAmbientDim = kTangentDim = kDim = N).
//
// WARNING:
//   * act() translates a point (x ↦ x + t), as the homogeneous matrix [[I, t], [0, 1]] does.
//   * Rn's ⊕ is +, so a Map<Rn> over a solver block needs no manifold.
#pragma once

#include <wolfpack/lie/detail/lie_group_base.hpp>
#include <wolfpack/lie/map.hpp>

#include <Eigen/Core>

namespace wolfpack::lie {

template <class S, int N>
class Rn;

namespace detail {

template <class D>
class RnBase;

template <class S, int N>
struct Traits<Rn<S, N>> {
  static_assert(N > 0, "wolfpack::lie::Rn<S, N>: N must be positive");
  using Scalar = S;
  using Group = Rn<S, N>;
  static constexpr int kDim = N;
  static constexpr int kTangentDim = N;
  static constexpr int kAmbientDim = N;
  template <class D>
  using Base = RnBase<D>;
  template <class T>
  using Rebind = Rn<T, N>;
};

template <class Derived>
class RnBase : public LieGroupBase<Derived> {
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
  using Base::kDim;
  using LieAlgebra = Eigen::Matrix<Scalar, kDim + 1, kDim + 1>;
  using Vector = Eigen::Matrix<Scalar, kDim, 1>;

  static Group identity() { return Group(Coeffs::Zero(), kUnchecked); }

  /// Exp(τ) = τ;  J_out_tau = I.
  static Group exp(const Tangent& tau, Jacobian* J_out_tau = nullptr) {
    if (J_out_tau) J_out_tau->setIdentity();
    return Group(tau, kUnchecked);
  }
  /// Log(t) = t;  J_tau_self = I.
  Tangent log(Jacobian* J_tau_self = nullptr) const {
    if (J_tau_self) J_tau_self->setIdentity();
    return coeffs();
  }

  /// x + t;  J_out_self = I,  J_out_p = I.
  Point act(const Point& p, Eigen::Matrix<Scalar, kDim, kDim>* J_out_self = nullptr,
            Eigen::Matrix<Scalar, kDim, kDim>* J_out_p = nullptr) const {
    if (J_out_self) J_out_self->setIdentity();
    if (J_out_p) J_out_p->setIdentity();
    return p + coeffs();
  }

  Jacobian adjoint() const { return Jacobian::Identity(); }
  static Jacobian rjac(const Tangent&) { return Jacobian::Identity(); }
  static Jacobian rjacInv(const Tangent&) { return Jacobian::Identity(); }
  static Jacobian ljac(const Tangent&) { return Jacobian::Identity(); }
  static Jacobian ljacInv(const Tangent&) { return Jacobian::Identity(); }

  /// τ∧ = [[0, τ], [0, 0]] ((N+1)×(N+1)), and its inverse.
  static LieAlgebra hat(const Tangent& tau) {
    LieAlgebra m = LieAlgebra::Zero();
    m.template topRightCorner<kDim, 1>() = tau;
    return m;
  }
  static Tangent vee(const LieAlgebra& m) { return m.template topRightCorner<kDim, 1>(); }

  /// The homogeneous matrix [[I, t], [0, 1]].
  LieAlgebra matrix() const {
    LieAlgebra m = LieAlgebra::Identity();
    m.template topRightCorner<kDim, 1>() = coeffs();
    return m;
  }
  Vector translation() const { return coeffs(); }
  const auto& coeffs() const { return this->derived().coeffs(); }

 protected:
  Group composeImpl(const Group& other) const { return Group(coeffs() + other.coeffs(), kUnchecked); }
  Group invertImpl() const { return Group(-coeffs(), kUnchecked); }
};

}  // namespace detail

template <class S, int N>
class Rn : public detail::RnBase<Rn<S, N>> {
  using Base = detail::RnBase<Rn<S, N>>;

 public:
  using typename Base::Coeffs;
  using typename Base::Scalar;

  /// The identity (zero).
  Rn() : coeffs_(Coeffs::Zero()) {}
  /// From the vector.
  explicit Rn(const Coeffs& t) : coeffs_(t) {}
  Rn(const Coeffs& t, detail::Unchecked) : coeffs_(t) {}

  const Coeffs& coeffs() const { return coeffs_; }
  Scalar* data() { return coeffs_.data(); }

 private:
  Coeffs coeffs_;
};

template <int N>
using Rnd = Rn<double, N>;
template <int N>
using Rnf = Rn<float, N>;
using R1d = Rn<double, 1>;
using R2d = Rn<double, 2>;
using R3d = Rn<double, 3>;
using R4d = Rn<double, 4>;
using R5d = Rn<double, 5>;
using R6d = Rn<double, 6>;
using R1f = Rn<float, 1>;
using R2f = Rn<float, 2>;
using R3f = Rn<float, 3>;
using R4f = Rn<float, 4>;
using R5f = Rn<float, 5>;
using R6f = Rn<float, 6>;

}  // namespace wolfpack::lie
