// wolfpack/plugins/odometry/odometry.hpp — wheel/visual odometry sensors: the core's
// MotionProcessor with the odometry motion models of motion/models/.
//
// What:
//   Odom2dSensor + Odom2dProcessor        increments (dx, dy, dθ) in the body frame (motion::Odom2d)
//   Odom2dSensor + Odom2dTwistProcessor   velocities (v, ω) (motion::Odom2dTwist)
//   Odom3dSensor + Odom3dProcessor        increments (dp, dθ) in 3D (motion::Odom3d)
//   Odom2dSensor + Odom2dCovProcessor,    increments with their covariance (a front end's, a pose
//   Odom3dSensor + Odom3dCovProcessor     graph's odometry edges: motion/models/reported_covariance.hpp)
//   DiffDriveSensor + DiffDriveProcessor  wheel angle increments, with the static calibration
//                                         (r_L, r_R, b) as sensor parameter "I" (self-calibration)
//
// Minimal use:
//   using Odom = Sensor<"odom", Odom2dSensor, Odom2dProcessor>;
//   est.process<"odom">(t, Eigen::Vector3d(dx, dy, dtheta));
#pragma once

#include <wolfpack/motion/models/diffdrive.hpp>
#include <wolfpack/motion/models/odom2d.hpp>
#include <wolfpack/motion/models/odom3d.hpp>
#include <wolfpack/motion/models/reported_covariance.hpp>
#include <wolfpack/problem/processors/motion_processor.hpp>

namespace wolfpack {

struct Odom2dSensor {
  using StaticKeys = meta::TypeList<>;
  using DynamicKeys = meta::TypeList<>;
};
using Odom3dSensor = Odom2dSensor;
struct DiffDriveSensor {
  using StaticKeys = meta::TypeList<key::Intrinsics<3>>;  // (r_L, r_R, b)
  using DynamicKeys = meta::TypeList<>;
};

using Odom2dProcessor = MotionProcessor<"odom2d", motion::Odom2d>;
using Odom2dTwistProcessor = MotionProcessor<"odom2d_twist", motion::Odom2dTwist>;
using Odom3dProcessor = MotionProcessor<"odom3d", motion::Odom3d>;
using Odom2dCovProcessor = MotionProcessor<"odom2d_cov", motion::Odom2dWithCovariance>;
using Odom3dCovProcessor = MotionProcessor<"odom3d_cov", motion::Odom3dWithCovariance>;
using DiffDriveProcessor = MotionProcessor<"diff_drive", motion::DiffDrive>;

}  // namespace wolfpack
