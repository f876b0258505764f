// wolfpack/plugins/imu/imu.hpp — the IMU sensor and its pre-integrating processor.
//
// What: ImuSensor has the bias (key::ImuBias, acc then gyro) as a dynamic parameter: one block
// per keyframe, held by the IMU capture there and linked by the random-walk rows of the motion
// factor (bias tracking). ImuProcessor is the core's MotionProcessor over motion::Imu: frames get
// P, V, O. ImuCombinedProcessor the same over motion::ImuCombined (the combined form).
//
// Minimal use:
//   using Imu = Sensor<"imu", ImuSensor, ImuProcessor>;
//   est.process<"imu">(t, (Eigen::Matrix<double, 6, 1>() << acc, gyro).finished());
#pragma once

#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/problem/processors/motion_processor.hpp>

namespace wolfpack {

struct ImuSensor {
  using StaticKeys = meta::TypeList<>;
  using DynamicKeys = meta::TypeList<key::ImuBias>;
};

using ImuProcessor = MotionProcessor<"imu_preintegrator", motion::Imu, 2048>;
/// The combined form: each factor whitens by the 15×15 covariance of (Δ, b_j − b_i), which holds the
/// biases' walk inside the interval (as GTSAM's CombinedImuFactor; motion/preintegrator.hpp).
using ImuCombinedProcessor = MotionProcessor<"imu_preintegrator", motion::ImuCombined, 2048>;

}  // namespace wolfpack
