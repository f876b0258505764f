// wolfpack/motion/models/reported_covariance.hpp — odometry increments that carry their own
// covariance (a visual-odometry front end, a scan matcher, a pose graph's odometry edges).
//
// What: ReportedCovariance<Base> turns an increment model (Odom2d, Odom3d) into one whose sample is
//   u = [ increment (Base's Data, n) ; the lower triangle of Σ_δ, column by column (n(n+1)/2) ]
// where Σ_δ is the covariance of the increment δ on its right tangent — the covariance the motion
// factor of one sample then has. The model's own noise parameters are not used. Kinematics (δ, ∘, ⊞,
// ⊟) are Base's; J_v_u = [I 0] (the covariance entries are not noisy inputs); dataCovariance(u) =
// J_δ_v⁻¹ Σ_δ J_δ_v⁻ᵀ on the increment, so that J_δ_v Q J_δ_vᵀ = Σ_δ exactly; a fused step()
// propagates Σ_δ directly (no kDataDim-wide matrix), equal to the generic one.
//   Odom2dWithCovariance<S>: u = (dx, dy, dθ, 6 entries), 9 rows;
//   Odom3dWithCovariance<S>: u = (dp, dθ, 21 entries), 27 rows.
//
// Minimal use:
//   using Model = motion::Odom2dWithCovariance<double>;   // in a Problem: Odom2dCovProcessor
//   motion::Preintegrator<motion::Odom2dWithCovariance, double> pre;
//   pre.reset(t0);
//   motion::Status s = pre.integrate(t1, Model::sample(Eigen::Vector3d(0.5, 0.0, 0.1), Sigma));
//
// Invariants: covarianceValid(u) (symmetric positive definite Σ_δ) or the pre-integrator refuses the
// sample with Status::kBadCovariance; fraction(u, α) takes Base's share of the increment and α·Σ_δ
// (a random walk's share: the two parts of a split add back to Σ_δ).
//
// WARNING
//  * Σ_δ is on δ's tangent (pose_types.hpp: (p, θ), rotation on the right), not on u's rotation vector.
//  * Base's J_δ_v must be invertible (true for Odom2d, Odom3d: diag(I, Jr)).
#pragma once

#include <wolfpack/motion/motion_model.hpp>
#include <wolfpack/motion/models/odom2d.hpp>
#include <wolfpack/motion/models/odom3d.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

namespace wolfpack::motion {

template <class Base>
class ReportedCovariance {
 public:
  using Scalar = typename Base::Scalar;
  using S = Scalar;
  static constexpr int kIncrementDim = Base::kDataDim;
  static constexpr int kEntries = kIncrementDim * (kIncrementDim + 1) / 2;
  static constexpr int kDataDim = kIncrementDim + kEntries;
  static constexpr int kCalibratedDim = Base::kCalibratedDim;
  static constexpr int kCalibDim = 0;
  static constexpr int kDeltaDim = Base::kDeltaDim;
  static constexpr int kStateDim = Base::kStateDim;
  static constexpr bool kDynamicCalib = false;
  static_assert(Base::kCalibDim == 0 && kCalibratedDim == kIncrementDim && kDeltaDim == kIncrementDim,
                "ReportedCovariance<Base>: Base must be an uncalibrated increment model with J_δ_v square");
  using Data = Eigen::Matrix<S, kDataDim, 1>;
  using Increment = Eigen::Matrix<S, kIncrementDim, 1>;
  using Calibrated = typename Base::Calibrated;
  using Calib = Eigen::Matrix<S, 0, 1>;
  using Delta = typename Base::Delta;
  using State = typename Base::State;
  using Covariance = Eigen::Matrix<S, kDeltaDim, kDeltaDim>;
  using T_ = ModelTypes<ReportedCovariance>;

  ReportedCovariance() : base_(OdometryNoise<S>()) {}  // Base's noise is never used

  /// The sample of an increment and the covariance of its δ.
  static Data sample(const Increment& increment, const Covariance& sigma) {
    Data u;
    u.template head<kIncrementDim>() = increment;
    int k = kIncrementDim;
    for (int c = 0; c < kIncrementDim; ++c)
      for (int r = c; r < kIncrementDim; ++r) u(k++) = sigma(r, c);
    return u;
  }
  static Covariance covariance(const Data& u) {
    Covariance sigma;
    int k = kIncrementDim;
    for (int c = 0; c < kIncrementDim; ++c)
      for (int r = c; r < kIncrementDim; ++r) sigma(r, c) = sigma(c, r) = u(k++);
    return sigma;
  }
  /// Σ_δ positive definite (its Cholesky factor exists), checked before a sample is integrated.
  bool covarianceValid(const Data& u) const { return Eigen::LLT<Covariance>(covariance(u)).info() == Eigen::Success; }

  Data fraction(const Data& u, S alpha) const {
    Data part = u * alpha;
    part.template head<kIncrementDim>() = base_.fraction(u.template head<kIncrementDim>(), alpha);
    return part;
  }
  Calibrated calibrate(const Data& u, const Calib&, typename T_::J_v_u* J_v_u = nullptr,
                       typename T_::J_v_c* = nullptr) const {
    if (J_v_u) {
      J_v_u->setZero();
      J_v_u->template leftCols<kIncrementDim>().setIdentity();
    }
    return u.template head<kIncrementDim>();
  }
  Delta delta(const Calibrated& v, S dt, typename T_::J_delta_v* J_delta_v = nullptr) const {
    return base_.delta(v, dt, J_delta_v);
  }
  Delta compose(const Delta& A, const Delta& B, S dt, typename T_::J_delta_delta* J_A = nullptr,
                typename T_::J_delta_delta* J_B = nullptr) const {
    return base_.compose(A, B, dt, J_A, J_B);
  }
  State plus(const State& x, const Delta& D, S T, typename T_::J_state_state* J_x = nullptr,
             typename T_::J_state_delta* J_D = nullptr) const {
    return base_.plus(x, D, T, J_x, J_D);
  }
  Delta between(const State& x_i, const State& x_j, S T, typename T_::J_delta_state* J_i = nullptr,
                typename T_::J_delta_state* J_j = nullptr) const {
    return base_.between(x_i, x_j, T, J_i, J_j);
  }
  /// The fused step: Q_Δ ← J_ΔΔ Q_Δ J_ΔΔᵀ + J_Δδ Σ_δ J_Δδᵀ on n × n blocks. The generic step would
  /// form the kDataDim-wide data covariance (27 × 27 in 3D: a GEMM and a 5 KB frame on the MCU).
  void step(Delta& D, typename T_::DeltaCov* Q, typename T_::CalibJac*, const Data& u, const Calib&, S dt) const {
    const Delta d = base_.delta(u.template head<kIncrementDim>(), dt);
    typename T_::J_delta_delta J_D_D, J_D_d;
    D = base_.compose(D, d, dt, Q ? &J_D_D : nullptr, Q ? &J_D_d : nullptr);
    if (Q) *Q = J_D_D * *Q * J_D_D.transpose() + J_D_d * covariance(u) * J_D_d.transpose();
  }
  /// Q on the increment: J_δ_v⁻¹ Σ_δ J_δ_v⁻ᵀ (zero on the covariance entries); what the generic
  /// step would use, kept for it and for the tests that compare the two.
  typename T_::DataCov dataCovariance(const Data& u, S dt) const {
    typename T_::J_delta_v J;
    static_cast<void>(base_.delta(u.template head<kIncrementDim>(), dt, &J));
    const typename T_::J_delta_v J_inv = J.inverse();
    typename T_::DataCov Q = T_::DataCov::Zero();
    Q.template topLeftCorner<kIncrementDim, kIncrementDim>() = J_inv * covariance(u) * J_inv.transpose();
    return Q;
  }

 private:
  Base base_;
};

template <class S>
using Odom2dWithCovariance = ReportedCovariance<Odom2d<S>>;
template <class S>
using Odom3dWithCovariance = ReportedCovariance<Odom3d<S>>;

}  // namespace wolfpack::motion
