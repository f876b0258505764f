// wolfpack/motion/motion_factor.hpp — the generic motion factor of the paper, for any motion model.
//
// What: MotionFactor<Model> turns one pre-integrated buffer (PreintegratedMotion) into the residual
//   r(x_i, x_j, c) = Q_Δ^{-T/2} ( Δ(c) ⊖ (x_j ⊟ x_i) ),   Δ(c) = Δ̄ ⊕ J_Δ_c (c − c̄)
// with analytic Jacobians with respect to every block: the states at both ends (tangent order of the
// model's State) and the calibration. When the model's calibration is dynamic (IMU biases: one block
// per keyframe), the residual also holds the random-walk part W_c (c_j − c_i), W_c = Q_c(T)^{-T/2}.
//   Residual layout: [ delta error (kDeltaDim) ; calibration drift (kCalibDim, dynamic only) ].
// A combined model's motion (Combined<M>: Σ = [Q_Δ, C; Cᵀ, Σ_c] jointly over (Δ, c_j − c_i)) is whitened
// by Σ's own lower square root: with W = L⁻¹ (Q_Δ = L Lᵀ), V = W C, W_c = (Σ_c − Vᵀ V)^{-1/2} (lower)
// and K = −W_c Vᵀ, the drift rows become K r_Δ + W_c (c_j − c_i) (their Jacobians K J_Δ + …): a 15×15
// whitening for the IMU without forming it. A plain model's factor is its case C = 0 (no K is stored;
// Σ_c = Q_c(T)), tested equal.
//
// Minimal use:
//   motion::MotionFactor<motion::Imu<double>> f(pre.model(), pre.result());
//   auto r = f.residual(x_i, x_j, b_i, b_j, &J_r_xi, &J_r_xj, &J_r_bi, &J_r_bj);
//
// Invariants: W = L⁻¹ with Q_Δ = L Lᵀ (lower triangular), so Wᵀ W = Q_Δ⁻¹. valid() is false when Q_Δ
// (or Q_c) is not positive definite — such a factor must not reach a solver.
//
// WARNING
//  * Jacobians are tangent Jacobians (decoupled right perturbations, pose_types.hpp). A solver that
//    parametrizes a quaternion by its 4 coefficients needs the ambient conversion (solver/ceres/).
//  * For static calibration (kDynamicCalib false) c_j is ignored and J_r_cj is zero.
#pragma once

#include <wolfpack/motion/detail/fixed_size.hpp>
#include <wolfpack/motion/motion_model.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#include <Eigen/Core>

#include <utility>

namespace wolfpack::motion {

namespace detail {
struct NoSqrtInfo {};  // tag: construct without computing the square-root informations (cast())
}  // namespace detail

template <class Model>
class MotionFactor {
 public:
  using S = typename Model::Scalar;
  using T_ = ModelTypes<Model>;
  static constexpr int kDeltaDim = Model::kDeltaDim;
  static constexpr int kStateDim = Model::kStateDim;
  static constexpr int kCalibDim = Model::kCalibDim;
  static constexpr bool kDrift = Model::kDynamicCalib;
  static constexpr bool kCombined = IsCombined<Model>;
  static constexpr int kResidualDim = kDeltaDim + (kDrift ? kCalibDim : 0);
  using State = typename Model::State;
  using Calib = typename Model::Calib;
  using Residual = Eigen::Matrix<S, kResidualDim, 1>;
  using J_res_state = Eigen::Matrix<S, kResidualDim, kStateDim>;
  using J_res_calib = Eigen::Matrix<S, kResidualDim, kCalibDim>;
  using SqrtInfo = Eigen::Matrix<S, kDeltaDim, kDeltaDim>;
  using CalibSqrtInfo = Eigen::Matrix<S, kCalibDim, kCalibDim>;
  using CrossWeight = Eigen::Matrix<S, kCombined ? kCalibDim : 0, kDeltaDim>;  // K (a combined model's)

  /// An empty factor (valid() false): a placeholder in fixed-capacity storage (solver/tiny/).
  MotionFactor() = default;

  MotionFactor(const Model& model, const PreintegratedMotion<Model>& motion);

  /// The same factor on another scalar (e.g. ceres::Jet): the square-root informations are cast, not
  /// recomputed.
  template <class OtherModel>
  MotionFactor<OtherModel> cast(const OtherModel& model) const {
    using T = typename OtherModel::Scalar;
    MotionFactor<OtherModel> f(model, motion_.template cast<OtherModel>(), detail::NoSqrtInfo{});
    f.W_ = W_.template cast<T>();
    f.W_c_ = W_c_.template cast<T>();
    f.WJ_ = WJ_.template cast<T>();
    if constexpr (kCombined) f.K_ = K_.template cast<T>();
    f.valid_ = valid_;
    return f;
  }

  bool valid() const { return valid_; }
  const PreintegratedMotion<Model>& motion() const { return motion_; }
  const Model& model() const { return model_; }
  const SqrtInfo& sqrtInfo() const { return W_; }

  Residual residual(const State& x_i, const State& x_j, const Calib& c_i, const Calib& c_j,
                    J_res_state* J_r_xi = nullptr, J_res_state* J_r_xj = nullptr, J_res_calib* J_r_ci = nullptr,
                    J_res_calib* J_r_cj = nullptr) const;

  /// The static-calibration form: r(x_i, x_j, c).
  Residual residual(const State& x_i, const State& x_j, const Calib& c, J_res_state* J_r_xi = nullptr,
                    J_res_state* J_r_xj = nullptr, J_res_calib* J_r_c = nullptr) const
    requires(!kDrift)
  {
    return residual(x_i, x_j, c, c, J_r_xi, J_r_xj, J_r_c, nullptr);
  }

 private:
  template <class>
  friend class MotionFactor;
  MotionFactor(const Model& model, const PreintegratedMotion<Model>& motion, detail::NoSqrtInfo)
      : model_(model), motion_(motion) {}

  /// W·v for the lower-triangular W (its upper part is stored as zeros): one dense fixed-size product,
  /// vectorized (factor/imu: residual 210 against 203 ns, with Jacobians equal), one instantiation; the
  /// former per-row products (head<k + 1>, N of them) made the IMU factor's residual 5 s of template
  /// instantiation in every TU that used it (clang -ftime-trace).
  /// The drift rows of a Jacobian from its delta rows: K J_Δ (combined), 0 otherwise.
  template <int C>
  void driftRows(Eigen::Matrix<S, kResidualDim, C>& J) const {
    if constexpr (kCombined)
      J.template bottomRows<kCalibDim>() = K_.lazyProduct(J.template topRows<kDeltaDim>());
    else
      J.template bottomRows<kCalibDim>().setZero();
  }

  template <int N>
  static Eigen::Matrix<S, N, 1> lowerTimes(const Eigen::Matrix<S, N, N>& W, const Eigen::Matrix<S, N, 1>& v) {
    return W.lazyProduct(v);
  }

  /// W = L⁻¹ (lower triangular) with Q = L Lᵀ; false if Q is not positive definite.
  template <int N>
  static bool sqrtInformation(const Eigen::Matrix<S, N, N>& Q, Eigen::Matrix<S, N, N>& W) {
    if constexpr (N == 0) {
      return true;
    } else {
      return detail::lowerSqrtInformation(Q, W);  // not Eigen::LLT: see motion/detail/fixed_size.hpp
    }
  }

  Model model_;
  PreintegratedMotion<Model> motion_;
  SqrtInfo W_ = SqrtInfo::Zero();
  CalibSqrtInfo W_c_ = CalibSqrtInfo::Zero();
  typename T_::CalibJac WJ_ = T_::CalibJac::Zero();  // W·J_Δ_c, the constant part of J_r_c
  [[no_unique_address]] CrossWeight K_ = CrossWeight::Zero();  // −W_c Vᵀ: the drift rows' share of r_Δ
  bool valid_ = false;
};

// The two entry points, defined outside the class: not inline, so that a TU that sees a model's
// factor declared extern (the IMU's under WOLFPACK_MOTION_PRECOMPILED, models/imu.hpp) compiles neither.
template <class Model>
MotionFactor<Model>::MotionFactor(const Model& model, const PreintegratedMotion<Model>& motion)
    : model_(model), motion_(motion) {
  valid_ = sqrtInformation(motion.covariance, W_);
  WJ_ = detail::mul(W_, motion.J_delta_calib);  // not W_ * …: a 9×9·9×6 GEMM (detail/fixed_size.hpp)
  if constexpr (kCombined) {
    const typename T_::CalibJac V = detail::mul(W_, motion.cross_covariance);
    const CalibSqrtInfo schur = motion.calib_covariance - detail::mul(V.transpose(), V);
    valid_ = sqrtInformation(schur, W_c_) && valid_;
    K_ = -detail::mul(W_c_, V.transpose());
  } else if constexpr (kDrift) {
    valid_ = sqrtInformation(model.calibDriftCovariance(motion.duration()), W_c_) && valid_;
  }
}

template <class Model>
typename MotionFactor<Model>::Residual MotionFactor<Model>::residual(const State& x_i, const State& x_j,
                                                                     const Calib& c_i, const Calib& c_j,
                                                                     J_res_state* J_r_xi, J_res_state* J_r_xj,
                                                                     J_res_calib* J_r_ci, J_res_calib* J_r_cj) const {
  using Delta = typename Model::Delta;
  using Rot = typename Delta::Rotation;
  constexpr int kLin = Delta::kRotOffset, kRot = kDeltaDim - kLin;
  constexpr bool kFused = HasFusedBetweenJacobians<Model>;
  typename T_::J_delta_state J_e_xi, J_e_xj;  // expected delta w.r.t. the states (dense path only)
  const S T = motion_.duration();
  const Delta expected = model_.between(x_i, x_j, T, !kFused && J_r_xi ? &J_e_xi : nullptr,
                                        !kFused && J_r_xj ? &J_e_xj : nullptr);
  // A model without calibration (kCalibDim 0) skips every product with J_Δ_c: on a 0-column matrix
  // Eigen offsets and dereferences a null data pointer, undefined behaviour (clang's UBSan traps).
  Eigen::Matrix<S, kDeltaDim, 1> tau = Eigen::Matrix<S, kDeltaDim, 1>::Zero();
  if constexpr (kCalibDim > 0) tau = motion_.J_delta_calib * (c_i - motion_.calib);
  const Eigen::Matrix<S, kDeltaDim, 1> err = motion_.delta.plus(tau).minus(expected);

  // The decoupled ⊕/⊖ Jacobians are diag(±I, J_rot) (pose_types.hpp): only their rotation blocks
  // are formed, and W is lower triangular, so W·diag(±I, J_rot) = [±W_lin, (0; W_rr J_rot)].
  const auto W_rr = W_.template bottomRightCorner<kRot, kRot>();
  Residual r;
  r.template head<kDeltaDim>() = lowerTimes(W_, err);
  if (J_r_xi || J_r_xj) {
    // G = W·J_err_expected,  J_err_expected = diag(−I, −Jl⁻¹(err_θ)).
    typename T_::J_delta_delta G;
    G.template leftCols<kLin>() = -W_.template leftCols<kLin>();
    G.template topRightCorner<kLin, kRot>().setZero();
    G.template bottomRightCorner<kRot, kRot>() = -W_rr.lazyProduct(Rot::ljacInv(err.template tail<kRot>()));
    typename T_::J_delta_state G_J_i, G_J_j;
    if constexpr (kFused) {
      model_.betweenJacobiansTimes(x_i, x_j, T, expected, G, J_r_xi ? &G_J_i : nullptr, J_r_xj ? &G_J_j : nullptr);
    } else {
      if (J_r_xi) G_J_i = G.lazyProduct(J_e_xi);
      if (J_r_xj) G_J_j = G.lazyProduct(J_e_xj);
    }
    if (J_r_xi) {
      J_r_xi->template topRows<kDeltaDim>() = G_J_i;
      if constexpr (kDrift) driftRows(*J_r_xi);
    }
    if (J_r_xj) {
      J_r_xj->template topRows<kDeltaDim>() = G_J_j;
      if constexpr (kDrift) driftRows(*J_r_xj);
    }
  }
  if (kCalibDim > 0 && J_r_ci) {
    // W·J_err_corrected·J_corrected_tau·J_Δ_c with J_err_corrected·J_corrected_tau = diag(I, H),
    // H = Jr⁻¹(err_θ)·Jr(τ_θ):  = W J_Δ_c (precomputed) + (0; W_rr (H − I) J_Δ_c,θ).
    typename Rot::Jacobian H_I = Rot::rjacInv(err.template tail<kRot>()) * Rot::rjac(tau.template tail<kRot>());
    H_I.diagonal().array() -= S(1);
    J_r_ci->template topRows<kDeltaDim>() = WJ_;
    J_r_ci->template middleRows<kRot>(kLin) +=
        W_rr.lazyProduct(H_I.lazyProduct(motion_.J_delta_calib.template bottomRows<kRot>()));
  }
  if constexpr (kDrift) {
    r.template tail<kCalibDim>() = lowerTimes(W_c_, Calib(c_j - c_i));
    if constexpr (kCombined) r.template tail<kCalibDim>() += K_.lazyProduct(r.template head<kDeltaDim>());
    if (J_r_ci) {
      if constexpr (kCombined) {
        driftRows(*J_r_ci);
        J_r_ci->template bottomRows<kCalibDim>() -= W_c_;
      } else {
        J_r_ci->template bottomRows<kCalibDim>() = -W_c_;
      }
    }
    if (J_r_cj) {
      J_r_cj->template topRows<kDeltaDim>().setZero();
      J_r_cj->template bottomRows<kCalibDim>() = W_c_;
    }
  } else if (J_r_cj) {
    J_r_cj->setZero();
  }
  return r;
}

}  // namespace wolfpack::motion
