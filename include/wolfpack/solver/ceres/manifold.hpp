// wolfpack/solver/ceres/manifold.hpp — LieManifold<G>: any lie group of lie/ as a ceres::Manifold.
//
// What: the Ceres view of a parameter block that stores a G<double> (its kAmbientDim coefficients,
// e.g. a quaternion x y z w for SO3): AmbientSize = kAmbientDim, TangentSize = kTangentDim, and
//   Plus(x, δ)        = x ⊕ δ = x·Exp(δ)              (right convention, docs/conventions.md)
//   PlusJacobian(x)   = d coeffs(x ⊕ δ)/dδ at δ = 0    (ambient × tangent, row-major)
//   Minus(y, x)       = π(y) ⊖ x = Log(x⁻¹·π(y))       (π: G's normalizing constructor)
//   MinusJacobian(x)  = d(π(y) ⊖ x)/dy at y = x        (tangent × ambient, row-major)
// derived once for every group in ambient.hpp (forward-mode differentiation of G's own plus, and the
// pseudo-inverse that follows from left translations acting orthogonally on the coefficients).
// The tangent at x is G's right tangent, so the δ Ceres solves for is the same τ that wolfpack
// factors differentiate against.
//
// Minimal use:
//   double q[4] = {0, 0, 0, 1};                                     // SO3: x y z w
//   problem.AddParameterBlock(q, 4, new ceres_backend::LieManifold<lie::SO3d>);  // the Problem owns it
//
// Invariants: x holds a valid element; Plus keeps it valid (G's compose renormalizes); Minus accepts
// any y near the manifold (it projects first). Minus(Plus(x, δ), x) = δ for |δ_θ| < π, and
// MinusJacobian(x)·PlusJacobian(x) = I (tests/solver/manifold_test.cpp).
//
// WARNING
//  * Ceres's Problem owns the manifolds it is given unless Problem::Options::manifold_ownership is
//    DO_NOT_TAKE_OWNERSHIP: a shared static instance needs that option, or one `new` per block.
//  * ceres::EigenQuaternionManifold has the same xyzw layout but NOT the same tangent: its
//    Plus(x, δ) = [sin|δ| δ/|δ|, cos|δ|] ⊗ x = Exp(2δ)·x is a left, half-angle perturbation
//    (τ = 2 R(x)ᵀ δ). Our cost functions stay right with it (ambient.hpp), but the steps, tangent
//    covariances and Minus it reports are in its tangent, not wolfpack's. ceres::QuaternionManifold
//    is w x y z: never put it on a wolfpack block.
//  * For SE2/SE3/SE23 the perturbation couples translation and rotation (x·Exp(δ)), as lie/ does;
//    motion factors use separate P and O blocks instead (motion/pose_types.hpp).
//  * Rn works but ceres::EuclideanManifold<N> (or no manifold at all) is the same and cheaper.
#pragma once

#include <wolfpack/solver/ceres/ambient.hpp>

#include <wolfpack/lie/map.hpp>

#include <ceres/manifold.h>

#include <Eigen/Core>

namespace wolfpack::ceres_backend {

template <class G>
class LieManifold final : public ::ceres::Manifold {
  static_assert(detail::CheckDoubleGroup<G>::value);

 public:
  using Group = G;
  static constexpr int kAmbientDim = G::kAmbientDim;
  static constexpr int kTangentDim = G::kTangentDim;

  int AmbientSize() const override { return kAmbientDim; }
  int TangentSize() const override { return kTangentDim; }

  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    const G y = lie::Map<const G>(x).plus(Eigen::Map<const typename G::Tangent>(delta));
    lie::Map<G> out(x_plus_delta);
    out = y;  // through a value: x and x_plus_delta may alias
    return true;
  }

  bool PlusJacobian(const double* x, double* jacobian) const override {
    Eigen::Map<detail::RowMajorMatrix<kAmbientDim, kTangentDim>> J(jacobian);
    J = plusJacobian<G>(x);
    return true;
  }

  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    const G y_projected{typename G::Coeffs(Eigen::Map<const typename G::Coeffs>(y))};  // π(y): normalizes
    Eigen::Map<typename G::Tangent> out(y_minus_x);
    out = y_projected.minus(lie::Map<const G>(x));
    return true;
  }

  bool MinusJacobian(const double* x, double* jacobian) const override {
    Eigen::Map<detail::RowMajorMatrix<kTangentDim, kAmbientDim>> J(jacobian);
    J = minusJacobian<G>(x);
    return true;
  }
};

}  // namespace wolfpack::ceres_backend
