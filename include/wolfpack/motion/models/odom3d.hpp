// wolfpack/motion/models/odom3d.hpp — 3D odometry from displacement increments (WOLF's odom3d).
//
// What: Odom3d<S>, a motion model (motion_model.hpp) on Pose3 deltas (tangent (p 3, θ 3)), no
// calibration: u = (dp, dθ), the translation and rotation vector since the last sample in the robot
// frame; δ = (dp, Exp(dθ)); noise from OdometryNoise, WOLF's displacement-proportional model
// (minimum variances plus factors on distance and angle).
//   (p, R) ∘ (δp, δR) = (p + R δp, R δR);  ⊞ is the same; ⊟ its inverse.
// A fused step() propagates the covariance on 3×3 blocks (the tests compare it with the generic one).
//
// WARNING
//  * Increments, not rates: dt is not used.
#pragma once

#include <wolfpack/lie/se3.hpp>
#include <wolfpack/lie/so3.hpp>
#include <wolfpack/motion/motion_model.hpp>
#include <wolfpack/motion/models/odometry_noise.hpp>
#include <wolfpack/motion/pose_types.hpp>

#include <Eigen/Core>

namespace wolfpack::motion {

template <class S>
class Odom3d {
 public:
  using Scalar = S;
  static constexpr int kDataDim = 6;
  static constexpr int kCalibratedDim = 6;
  static constexpr int kCalibDim = 0;
  static constexpr int kDeltaDim = 6;
  static constexpr int kStateDim = 6;
  static constexpr bool kDynamicCalib = false;
  using Data = Eigen::Matrix<S, 6, 1>;
  using Calibrated = Data;
  using Calib = Eigen::Matrix<S, 0, 1>;
  using Delta = Pose3<S>;
  using State = Pose3<S>;
  using T_ = ModelTypes<Odom3d>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  using Mat6 = Eigen::Matrix<S, 6, 6>;

  explicit Odom3d(const OdometryNoise<S>& noise = {}) : noise_(noise) {}
  const OdometryNoise<S>& noise() const { return noise_; }

  /// The share of the increment over a fraction α of its interval at constant twist:
  /// Exp(α·Log(δ)) in SE(3), so that the two shares of a split compose back to δ exactly.
  Data fraction(const Data& u, S alpha) const {
    const lie::SE3<S> delta(u.template head<3>(), lie::SO3<S>::exp(u.template tail<3>()));
    const lie::SE3<S> part = lie::SE3<S>::exp(alpha * delta.log());
    Data out;
    out << part.translation(), part.so3().log();
    return out;
  }

  Calibrated calibrate(const Data& u, const Calib&, typename T_::J_v_u* J_v_u = nullptr,
                       typename T_::J_v_c* = nullptr) const {
    if (J_v_u) J_v_u->setIdentity();
    return u;
  }
  /// δ = (dp, Exp(dθ));  J_δ_v = diag(I, Jr(dθ)).
  Delta delta(const Calibrated& v, S, typename T_::J_delta_v* J_delta_v = nullptr) const {
    Mat3 Jr;
    const Delta d(v.template head<3>(), lie::SO3<S>::exp(v.template tail<3>(), J_delta_v ? &Jr : nullptr));
    if (J_delta_v) {
      J_delta_v->setIdentity();
      J_delta_v->template block<3, 3>(3, 3) = Jr;
    }
    return d;
  }
  /// ∘ = ⊞;  J_A = [I, −R[δp]×; 0, δRᵀ],  J_B = diag(R, I).
  Delta compose(const Delta& A, const Delta& B, S, Mat6* J_A = nullptr, Mat6* J_B = nullptr) const {
    const Mat3 R = A.R.rotation();
    if (J_A) {
      J_A->setIdentity();
      J_A->template block<3, 3>(0, 3) = -R * lie::detail::skew(B.p);
      J_A->template block<3, 3>(3, 3) = B.R.rotation().transpose();
    }
    if (J_B) {
      J_B->setIdentity();
      J_B->template block<3, 3>(0, 0) = R;
    }
    return Delta(A.p + R * B.p, A.R.compose(B.R));
  }
  State plus(const State& x, const Delta& D, S T, Mat6* J_x = nullptr, Mat6* J_D = nullptr) const {
    return compose(x, D, T, J_x, J_D);
  }
  /// (R_iᵀ(p_j − p_i), R_iᵀR_j);  J_i = [−R_iᵀ, [Δp]×; 0, −ΔRᵀ],  J_j = diag(R_iᵀ, I).
  Delta between(const State& x_i, const State& x_j, S, Mat6* J_i = nullptr, Mat6* J_j = nullptr) const {
    const Mat3 Rt = x_i.R.rotation().transpose();
    const Delta D(Rt * (x_j.p - x_i.p), x_i.R.between(x_j.R));
    if (J_i) {
      J_i->setZero();
      J_i->template block<3, 3>(0, 0) = -Rt;
      J_i->template block<3, 3>(0, 3) = lie::detail::skew(D.p);
      J_i->template block<3, 3>(3, 3) = -D.R.rotation().transpose();
    }
    if (J_j) {
      J_j->setIdentity();
      J_j->template block<3, 3>(0, 0) = Rt;
    }
    return D;
  }
  /// The fused step, on 3×3 blocks: with B = J_Δδ J_δv = diag(R, Jr) and Q_u = diag(σ_d² I, σ_r² I),
  /// Q ← J_A Q J_Aᵀ + diag(σ_d² I, σ_r² Jr Jrᵀ), J_A = [I, M; 0, E], M = −R[δp]×, E = δRᵀ:
  ///   Q_pp ← Q_pp + M Q_rp + (Q_pr + M Q_rr) Mᵀ,  Q_pr ← (Q_pr + M Q_rr) Eᵀ,  Q_rr ← E Q_rr Eᵀ.
  /// The generic step forms the dense 6 × 6 products (2.7 kflop against these 0.8).
  void step(Delta& D, typename T_::DeltaCov* Q, typename T_::CalibJac*, const Data& u, const Calib&, S) const {
    using Vec3 = Eigen::Matrix<S, 3, 1>;
    const Vec3 dp = u.template head<3>();
    Mat3 Jr;
    const lie::SO3<S> dR = lie::SO3<S>::exp(u.template tail<3>(), Q ? &Jr : nullptr);
    const Mat3 R = D.R.rotation();
    if (Q) {
      const Mat3 M = -R * lie::detail::skew(dp);
      const Mat3 Et = dR.rotation();  // E = δRᵀ
      const Mat3 Q_pr = Q->template block<3, 3>(0, 3), Q_rr = Q->template block<3, 3>(3, 3);
      const Mat3 T = Q_pr + M * Q_rr;
      const S d = dp.norm(), a = u.template tail<3>().norm();
      Mat3 pp = Q->template block<3, 3>(0, 0) + M * Q_pr.transpose() + T * M.transpose();
      pp.diagonal().array() += noise_.dispVar(d);
      const Mat3 pr = T * Et;
      const Mat3 rr = Et.transpose() * Q_rr * Et + noise_.rotVar(d, a) * (Jr * Jr.transpose());
      Q->template block<3, 3>(0, 0) = pp;
      Q->template block<3, 3>(0, 3) = pr;
      Q->template block<3, 3>(3, 0) = pr.transpose();
      Q->template block<3, 3>(3, 3) = rr;
    }
    D = Delta(D.p + R * dp, D.R.compose(dR));
  }
  typename T_::DataCov dataCovariance(const Data& u, S) const {
    const S d = u.template head<3>().norm(), a = u.template tail<3>().norm();
    typename T_::DataCov Q = T_::DataCov::Zero();
    Q.diagonal() << Eigen::Matrix<S, 3, 1>::Constant(noise_.dispVar(d)),
        Eigen::Matrix<S, 3, 1>::Constant(noise_.rotVar(d, a));
    return Q;
  }

 private:
  OdometryNoise<S> noise_;
};

}  // namespace wolfpack::motion
