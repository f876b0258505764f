// wolfpack/motion/models/diffdrive.hpp — differential drive from wheel angle increments, self-calibrated.
//
// What: DiffDrive<S>, a motion model (motion_model.hpp) on Pose2 deltas whose calibration is the
// drive geometry c = (r_L, r_R, b): left and right wheel radii and the wheel separation [m]. Static
// calibration: one c for the whole trajectory, estimated through J_Δ_c (Deray et al., "Joint on-manifold
// self-calibration of odometry model and sensor extrinsics using pre-integration", ECMR 2019).
//   u = (Δφ_L, Δφ_R) [rad] since the last sample;
//   v = f(u, c) = (s, θ) = ((r_R Δφ_R + r_L Δφ_L)/2, (r_R Δφ_R − r_L Δφ_L)/b);
//   δ = arc(s, θ) (PlanarKinematics);  noise per wheel σ² = max(min_wheel_var, k_wheel_var·|Δφ|), and a
//   floor of min_var_rate·dt on each axis of each sample's δ (standstill stays invertible).
//
// WARNING
//  * Increments, not rates: dt is not used by f or g.
//  * c must stay away from b = 0; the guess c̄ comes from the sensor's parameters.
#pragma once

#include <wolfpack/motion/models/odom2d.hpp>
#include <wolfpack/motion/models/planar.hpp>
#include <wolfpack/motion/motion_model.hpp>
#include <wolfpack/state/state_key.hpp>

#include <Eigen/Core>

#include <cmath>

namespace wolfpack::motion {

template <class S>
struct WheelNoise {
  S k_wheel_var = S(1e-4);    // [rad²/rad]
  S min_wheel_var = S(1e-8);  // [rad²]
  S min_var_rate = S(1e-6);   // covariance floor of each sample's δ per second, each axis [m²/s, rad²/s]
};

template <class S>
class DiffDrive : public PlanarModelBase<S> {
 public:
  static constexpr int kDataDim = 2;
  static constexpr int kCalibratedDim = 2;
  static constexpr int kCalibDim = 3;
  static constexpr bool kDynamicCalib = false;
  using CalibKey = key::Intrinsics<3>;  // (r_L, r_R, b), a static sensor block (factor/motion_factor_blocks.hpp)
  using Data = Eigen::Matrix<S, 2, 1>;
  using Calibrated = Eigen::Matrix<S, 2, 1>;
  using Calib = Eigen::Matrix<S, 3, 1>;
  using Delta = Pose2<S>;
  using T_ = ModelTypes<DiffDrive>;

  explicit DiffDrive(const WheelNoise<S>& noise = {}) : noise_(noise) {}
  const WheelNoise<S>& noise() const { return noise_; }

  /// Wheel angles at constant speeds: the part is proportional (and the arcs compose exactly).
  Data fraction(const Data& u, S alpha) const { return alpha * u; }

  /// v = (s, θ);  J_v_u = [r_L/2, r_R/2; −r_L/b, r_R/b],
  ///              J_v_c = [Δφ_L/2, Δφ_R/2, 0; −Δφ_L/b, Δφ_R/b, −θ/b].
  Calibrated calibrate(const Data& u, const Calib& c, typename T_::J_v_u* J_v_u = nullptr,
                       typename T_::J_v_c* J_v_c = nullptr) const {
    const S rl = c(0), rr = c(1), b = c(2);
    const S dl = rl * u(0), dr = rr * u(1);
    const Calibrated v(S(0.5) * (dr + dl), (dr - dl) / b);
    if (J_v_u) *J_v_u << S(0.5) * rl, S(0.5) * rr, -rl / b, rr / b;
    if (J_v_c) *J_v_c << S(0.5) * u(0), S(0.5) * u(1), S(0), -u(0) / b, u(1) / b, -v(1) / b;
    return v;
  }
  /// δ = arc(s, θ).
  Delta delta(const Calibrated& v, S, typename T_::J_delta_v* J_delta_v = nullptr) const {
    return PlanarKinematics<S>::arc(v(0), v(1), J_delta_v);
  }
  typename T_::DataCov dataCovariance(const Data& u, S) const {
    using std::abs;
    auto var = [&](S dphi) {
      const S k = noise_.k_wheel_var * abs(dphi);
      return k > noise_.min_wheel_var ? k : noise_.min_wheel_var;
    };
    typename T_::DataCov Q = T_::DataCov::Zero();
    Q.diagonal() << var(u(0)), var(u(1));
    return Q;
  }
  /// Two wheels drive 3 axes: without it a standstill leaves the lateral axis exact.
  typename T_::DeltaCov covarianceFloor(S dt) const {
    return typename T_::DeltaCov(T_::DeltaCov::Identity() * (noise_.min_var_rate * dt));
  }

 private:
  WheelNoise<S> noise_;
};

}  // namespace wolfpack::motion
