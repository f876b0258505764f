// wolfpack/motion/models/odometry_noise.hpp — WOLF's displacement-proportional odometry noise.
//
// What: the variances of one odometry increment, growing with the distance and the angle travelled
// (WOLF's ProcessorOdom2d/3d): σ²_disp = max(min_disp_var, k_disp_to_disp·d),
// σ²_rot = max(min_rot_var, k_disp_to_rot·d + k_rot_to_rot·α), d = |Δp| [m], α = |Δθ| [rad].
// The minima keep the covariance invertible when the robot stands still.
//
// WARNING
//  * The k's are variances per unit travelled (m²/m, rad²/m, rad²/rad), not standard deviations.
#pragma once

#include <Eigen/Core>

namespace wolfpack::motion {

template <class S>
struct OdometryNoise {
  S k_disp_to_disp = S(0.02);  // [m²/m]
  S k_disp_to_rot = S(0.02);   // [rad²/m]
  S k_rot_to_rot = S(0.01);    // [rad²/rad]
  S min_disp_var = S(1e-6);    // [m²]
  S min_rot_var = S(1e-6);     // [rad²]

  S dispVar(S disp) const {
    const S v = k_disp_to_disp * disp;
    return v > min_disp_var ? v : min_disp_var;
  }
  S rotVar(S disp, S rot) const {
    const S v = k_disp_to_rot * disp + k_rot_to_rot * rot;
    return v > min_rot_var ? v : min_rot_var;
  }

  template <class T>
  OdometryNoise<T> cast() const {
    return {T(k_disp_to_disp), T(k_disp_to_rot), T(k_rot_to_rot), T(min_disp_var), T(min_rot_var)};
  }
};

}  // namespace wolfpack::motion
