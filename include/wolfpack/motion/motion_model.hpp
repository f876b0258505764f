// wolfpack/motion/motion_model.hpp — what a motion model must provide to the generic pre-integrator.
//
// The paper's pipeline (Sec. IV-C1), per sample u with calibration guess c̄ and time step dt:
//   v = f(u, c̄)          calibrate()   J_v_u, J_v_c
//   δ = g(v, dt)         delta()       J_δ_v
//   Δ̄ ← Δ̄ ∘ δ            compose()     J_Δ_Δ, J_Δ_δ      (dt: the duration of δ)
//   Q_Δ ← J_Δ_Δ Q_Δ J_Δ_Δᵀ + (J_Δ_δ J_δ_v J_v_u) Q_u (…)ᵀ       — done by the pre-integrator
//   J_Δ_c ← J_Δ_Δ J_Δ_c + J_Δ_δ J_δ_v J_v_c                    — done by the pre-integrator
// and, to use the delta: x_j = x_i ⊞ Δ (plus()) and the expected delta x_j ⊟ x_i (between()).
//
// A model M<S> is a small class template on the scalar with:
//   kDataDim, kCalibratedDim, kCalibDim, kDeltaDim (tangent of Δ), kStateDim (tangent of x),
//   kDynamicCalib (true: c drifts as a random walk between keyframes, e.g. IMU biases),
//   Data, Calibrated, Calib (Eigen vectors), Delta and State (manifolds with plus/minus/identity),
//   calibrate, delta, compose, dataCovariance(u, dt), plus, between,
//   fraction(u, α): the part of sample u that falls in the fraction α of its interval, used to split a
//     buffer inside a sample interval (a rate returns u; an increment its constant-twist share),
//   calibDriftCovariance(T) when kDynamicCalib.
// Optionally `step(Δ̄, Q*, J*, u, c̄, dt)`, a fused update that exploits the model's sparsity; the
// pre-integrator uses it when present, and tests compare it with the generic referenceStep().
// Optionally `stepCombined(Δ̄, Q, J, C, Σ_c, u, c̄, dt)`, the fused step of the model's combined form
// (Combined<M> below: the calibration's walk inside the buffer); referenceStep's combined form otherwise.
// Optionally `bool inRange(u)`: whether a finite sample is within the sensor's measurement range;
// the pre-integrator refuses one that is not (Status::kBeyondRange) before integrating it.
// Optionally `bool covarianceValid(u)`: for a sample that carries its own covariance
// (models/reported_covariance.hpp), whether it is positive definite (else Status::kBadCovariance).
// Optionally `DeltaCov covarianceFloor(dt) const`: a covariance added to each sample's δ (one more
// noise term of the step, so split and join stay exact), for a model whose input noise cannot span
// the delta's tangent (a twist or two wheels drive a 3-dim planar delta through 2 inputs: at
// standstill the lateral direction gets no variance and the motion factor would be singular,
// cutting the chain). The generic step adds it; a fused step() must too (the tests compare them).
// A member of that name with another signature is a compile error, not ignored.
// Optionally `betweenJacobiansTimes(x_i, x_j, T, D, G, G_J_i*, G_J_j*)`: G·J_i and G·J_j for the
// Jacobians of D = between(x_i, x_j, T), written to exploit their sparsity; the motion factor uses it
// when present (a dense kDeltaDim × kStateDim product otherwise), and tests compare the two.
//
// WARNING
//  * Jacobians are with respect to the decoupled right tangents of pose_types.hpp.
//  * Every function must be written for any scalar S (double, float, ceres::Jet) and never allocate.
#pragma once

#include <Eigen/Core>

#include <concepts>

namespace wolfpack::motion {

template <class M>
concept MotionModel = requires(const M& m, const typename M::Data& u, const typename M::Calib& c,
                               const typename M::Calibrated& v, const typename M::Delta& d,
                               const typename M::State& x, typename M::Scalar dt) {
  typename M::Scalar;
  requires M::kDataDim > 0 && M::kCalibDim >= 0 && M::kDeltaDim > 0 && M::kStateDim > 0;
  { M::kDynamicCalib } -> std::convertible_to<bool>;
  { m.calibrate(u, c) } -> std::same_as<typename M::Calibrated>;
  { m.delta(v, dt) } -> std::same_as<typename M::Delta>;
  { m.compose(d, d, dt) } -> std::same_as<typename M::Delta>;
  { m.dataCovariance(u, dt) } -> std::same_as<Eigen::Matrix<typename M::Scalar, M::kDataDim, M::kDataDim>>;
  { m.plus(x, d, dt) } -> std::same_as<typename M::State>;
  { m.between(x, x, dt) } -> std::same_as<typename M::Delta>;
  { m.fraction(u, dt) } -> std::same_as<typename M::Data>;
  { M::Delta::identity() } -> std::same_as<typename M::Delta>;
};

/// The fixed-size matrices every model and the pre-integrator share, named once.
template <class M>
struct ModelTypes {
  using S = typename M::Scalar;
  using DeltaCov = Eigen::Matrix<S, M::kDeltaDim, M::kDeltaDim>;
  using CalibJac = Eigen::Matrix<S, M::kDeltaDim, M::kCalibDim>;
  using DataCov = Eigen::Matrix<S, M::kDataDim, M::kDataDim>;
  using CalibCov = Eigen::Matrix<S, M::kCalibDim, M::kCalibDim>;
  using J_v_u = Eigen::Matrix<S, M::kCalibratedDim, M::kDataDim>;
  using J_v_c = Eigen::Matrix<S, M::kCalibratedDim, M::kCalibDim>;
  using J_delta_v = Eigen::Matrix<S, M::kDeltaDim, M::kCalibratedDim>;
  using J_delta_delta = Eigen::Matrix<S, M::kDeltaDim, M::kDeltaDim>;
  using J_state_state = Eigen::Matrix<S, M::kStateDim, M::kStateDim>;
  using J_state_delta = Eigen::Matrix<S, M::kStateDim, M::kDeltaDim>;
  using J_delta_state = Eigen::Matrix<S, M::kDeltaDim, M::kStateDim>;
};

/// The combined form of a model with a dynamic calibration (GTSAM's CombinedImuFactor for the IMU):
/// the same model, whose pre-integration also integrates the calibration's random walk inside the
/// buffer (preintegrator.hpp) and whose motion factor whitens by the joint covariance of
/// (Δ, c_j − c_i) (motion_factor.hpp). A type of its own, so that every other model pays nothing.
template <class M>
struct Combined : M {
  static_assert(M::kDynamicCalib, "wolfpack::motion::Combined<M>: the combined form integrates the calibration's "
                                  "random walk; M::kDynamicCalib is false");
  static constexpr bool kCombined = true;
  using M::M;
  Combined() = default;
  Combined(const M& m) : M(m) {}  // NOLINT: a model converts to its combined form
};

template <class M>
concept IsCombined = requires { requires M::kCombined; };

/// The optional covariance floor (see above).
template <class M>
concept HasCovarianceFloor = requires(const M& m, typename M::Scalar T) {
  { m.covarianceFloor(T) } -> std::same_as<typename ModelTypes<M>::DeltaCov>;
};
/// A model that names covarianceFloor at all (then it must satisfy HasCovarianceFloor).
template <class M>
concept NamesCovarianceFloor = requires { &M::covarianceFloor; };

/// The optional fused Jacobian product of between() (see above).
template <class M>
concept HasFusedBetweenJacobians =
    requires(const M& m, const typename M::State& x, typename M::Scalar T, const typename M::Delta& D,
             const typename ModelTypes<M>::J_delta_delta& G, typename ModelTypes<M>::J_delta_state* G_J) {
      m.betweenJacobiansTimes(x, x, T, D, G, G_J, G_J);
    };

}  // namespace wolfpack::motion
