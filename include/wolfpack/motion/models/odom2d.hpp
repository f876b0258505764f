// wolfpack/motion/models/odom2d.hpp — planar odometry: displacement increments, or a twist (v, ω).
//
// What: two motion models (motion_model.hpp) on Pose2 deltas (tangent (p_x, p_y, θ)), no calibration:
//   * Odom2d<S>:      u = (dx, dy, dθ), the displacement since the last sample in the robot frame;
//                     δ = u; noise from OdometryNoise (WOLF's displacement-proportional model);
//   * Odom2dTwist<S>: u = (v, ω) [m/s, rad/s] held over the sample interval (MRCLAM logs these at
//                     ~70 Hz); δ = arc(v dt, ω dt), exact for constant (v, ω); noise densities
//                     σ_v [m/s/√Hz], σ_ω [rad/s/√Hz] (variance σ²/dt per sample), and a floor of
//                     min_var_rate·dt on each axis of each sample's δ (standstill stays invertible).
// Both use PlanarKinematics for ∘, ⊞ and ⊟.
//
// Minimal use:
//   motion::Preintegrator<motion::Odom2dTwist, double> pre(motion::Odom2dTwist<double>({0.05, 0.05}));
//
// WARNING
//  * Odom2d ignores dt: its samples are increments, not rates.
//  * The twist is applied over (t_{k−1}, t_k] with u_k, the pre-integrator's sample convention.
#pragma once

#include <wolfpack/lie/se2.hpp>
#include <wolfpack/motion/motion_model.hpp>
#include <wolfpack/motion/models/odometry_noise.hpp>
#include <wolfpack/motion/models/planar.hpp>
#include <wolfpack/motion/pose_types.hpp>

#include <Eigen/Core>

#include <cmath>

namespace wolfpack::motion {

/// ∘, ⊞ and ⊟ of the planar models, shared through inheritance (no calibration, no gravity).
template <class S>
struct PlanarModelBase {
  using Scalar = S;
  static constexpr int kDeltaDim = 3;
  static constexpr int kStateDim = 3;
  using Delta = Pose2<S>;
  using State = Pose2<S>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;

  Delta compose(const Delta& D, const Delta& d, S, Mat3* J_D = nullptr, Mat3* J_d = nullptr) const {
    return PlanarKinematics<S>::compose(D, d, J_D, J_d);
  }
  State plus(const State& x, const Delta& D, S, Mat3* J_x = nullptr, Mat3* J_D = nullptr) const {
    return PlanarKinematics<S>::compose(x, D, J_x, J_D);
  }
  Delta between(const State& x_i, const State& x_j, S, Mat3* J_i = nullptr, Mat3* J_j = nullptr) const {
    return PlanarKinematics<S>::between(x_i, x_j, J_i, J_j);
  }
};

template <class S>
class Odom2d : public PlanarModelBase<S> {
 public:
  static constexpr int kDataDim = 3;
  static constexpr int kCalibratedDim = 3;
  static constexpr int kCalibDim = 0;
  static constexpr bool kDynamicCalib = false;
  using Data = Eigen::Matrix<S, 3, 1>;
  using Calibrated = Data;
  using Calib = Eigen::Matrix<S, 0, 1>;
  using Delta = Pose2<S>;
  using T_ = ModelTypes<Odom2d>;

  explicit Odom2d(const OdometryNoise<S>& noise = {}) : noise_(noise) {}
  const OdometryNoise<S>& noise() const { return noise_; }

  /// The share of the increment over a fraction α of its interval at constant twist:
  /// Exp(α·Log(δ)) in SE(2), so that the two shares of a split compose back to δ exactly.
  Data fraction(const Data& u, S alpha) const {
    const lie::SE2<S> part = lie::SE2<S>::exp(alpha * lie::SE2<S>(u(0), u(1), u(2)).log());
    return Data(part.translation()(0), part.translation()(1), part.angle());
  }

  Calibrated calibrate(const Data& u, const Calib&, typename T_::J_v_u* J_v_u = nullptr,
                       typename T_::J_v_c* = nullptr) const {
    if (J_v_u) J_v_u->setIdentity();
    return u;
  }
  /// δ = ((dx, dy), SO2(dθ));  J_δ_v = I.
  Delta delta(const Calibrated& v, S, typename T_::J_delta_v* J_delta_v = nullptr) const {
    if (J_delta_v) J_delta_v->setIdentity();
    return Delta(v.template head<2>(), lie::SO2<S>(v(2)));
  }
  typename T_::DataCov dataCovariance(const Data& u, S) const {
    using std::abs;
    const S d = u.template head<2>().norm();
    const S dv = noise_.dispVar(d);
    typename T_::DataCov Q = T_::DataCov::Zero();
    Q.diagonal() << dv, dv, noise_.rotVar(d, abs(u(2)));
    return Q;
  }

 private:
  OdometryNoise<S> noise_;
};

template <class S>
struct TwistNoise {
  S lin_noise = S(0.05);     // σ_v [m/s/√Hz]
  S ang_noise = S(0.05);     // σ_ω [rad/s/√Hz]
  S min_var_rate = S(1e-6);  // covariance floor of each sample's δ per second, each axis [m²/s, rad²/s]
};

template <class S>
class Odom2dTwist : public PlanarModelBase<S> {
 public:
  static constexpr int kDataDim = 2;
  static constexpr int kCalibratedDim = 2;
  static constexpr int kCalibDim = 0;
  static constexpr bool kDynamicCalib = false;
  using Data = Eigen::Matrix<S, 2, 1>;
  using Calibrated = Data;
  using Calib = Eigen::Matrix<S, 0, 1>;
  using Delta = Pose2<S>;
  using T_ = ModelTypes<Odom2dTwist>;

  explicit Odom2dTwist(const TwistNoise<S>& noise = {}) : noise_(noise) {}
  const TwistNoise<S>& noise() const { return noise_; }

  /// A rate holds over any part of its interval.
  Data fraction(const Data& u, S) const { return u; }

  Calibrated calibrate(const Data& u, const Calib&, typename T_::J_v_u* J_v_u = nullptr,
                       typename T_::J_v_c* = nullptr) const {
    if (J_v_u) J_v_u->setIdentity();
    return u;
  }
  /// δ = arc(v dt, ω dt);  J_δ_v = J_arc · dt.
  Delta delta(const Calibrated& v, S dt, typename T_::J_delta_v* J_delta_v = nullptr) const {
    Eigen::Matrix<S, 3, 2> J_arc;
    const Delta d = PlanarKinematics<S>::arc(v(0) * dt, v(1) * dt, J_delta_v ? &J_arc : nullptr);
    if (J_delta_v) *J_delta_v = J_arc * dt;
    return d;
  }
  typename T_::DataCov dataCovariance(const Data&, S dt) const {
    typename T_::DataCov Q = T_::DataCov::Zero();
    Q.diagonal() << noise_.lin_noise * noise_.lin_noise / dt, noise_.ang_noise * noise_.ang_noise / dt;
    return Q;
  }
  /// (v, ω) drive 3 axes through 2 inputs: without it a standstill leaves the lateral axis exact.
  typename T_::DeltaCov covarianceFloor(S dt) const {
    return typename T_::DeltaCov(T_::DeltaCov::Identity() * (noise_.min_var_rate * dt));
  }

 private:
  TwistNoise<S> noise_;
};

}  // namespace wolfpack::motion

#ifdef WOLFPACK_MOTION_PRECOMPILED
// Compiled once in wolfpack::motion (src/motion/odom2d.cpp): Odom2d<double>'s step through the
// generic pipeline (it has no fused one) and its factor, as the IMU's (imu.hpp).
#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>

namespace wolfpack::motion {
extern template void referenceStep<Odom2d<double>>(const Odom2d<double>&, Odom2d<double>::Delta&,
                                                   ModelTypes<Odom2d<double>>::DeltaCov*,
                                                   ModelTypes<Odom2d<double>>::CalibJac*, const Odom2d<double>::Data&,
                                                   const Odom2d<double>::Calib&, double,
                                                   ModelTypes<Odom2d<double>>::CalibJac*,
                                                   ModelTypes<Odom2d<double>>::CalibCov*);
extern template class MotionFactor<Odom2d<double>>;
}  // namespace wolfpack::motion
#endif
