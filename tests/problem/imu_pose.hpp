// tests/problem/imu_pose.hpp — a 3D Problem with an IMU (bias tracking) and an absolute pose
// sensor, and a simulated IMU at rest with a known bias: shared by the tests and benchmarks.
#pragma once

#include <wolfpack/plugins/absolute/pose_processor.hpp>
#include <wolfpack/plugins/imu/imu.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/solver/ceres/backend.hpp>
#include <wolfpack/io/noise.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace wolfpack::test::imupose {

template <class Manager = KeepAll, class Processor = ImuProcessor>
using Estimator = Problem<Space3d, Sensor<"imu", ImuSensor, Processor>,
                          Sensor<"pose", AbsoluteSensor, AbsolutePoseProcessor<Space3d>>, Manager, CeresBackend>;

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// An IMU at rest, level, with bias b = (b_a, b_g) and white noise at the model's densities.
struct AtRest {
  Vector6d bias = (Vector6d() << 0.05, -0.03, 0.02, 0.002, -0.001, 0.003).finished();
  double rate = 200.0;  // Hz
  motion::ImuParams<double> noise{};
  std::mt19937 rng{42};

  Vector6d sample() {
    std::normal_distribution<double> n(0.0, 1.0);
    const double sa = noise.acc_noise * std::sqrt(rate), sg = noise.gyro_noise * std::sqrt(rate);
    Vector6d u;
    u.head<3>() = -noise.gravity + bias.head<3>() + sa * wolfpack::io::drawVector<3>(n, rng);
    u.tail<3>() = bias.tail<3>() + sg * wolfpack::io::drawVector<3>(n, rng);
    return u;
  }
  /// n samples drawn ahead (benchmarks and allocation counts keep the RNG out of the measured loop).
  std::vector<Vector6d> samples(std::size_t n) {
    std::vector<Vector6d> out(n);
    for (auto& u : out) u = sample();
    return out;
  }
  /// The stamp of sample k (k = 0 is the first keyframe's).
  TimeStamp stamp(std::int64_t k) const { return TimeStamp::fromNanoseconds(k * std::llround(1e9 / rate)); }
};

/// The truth of the pose sensor: at the origin, level; 1 cm and 2 mrad standard deviations.
inline PoseMeasurement<Space3d> fixAtOrigin() {
  PoseMeasurement<Space3d> fix;
  fix.covariance.diagonal() << 0.01 * 0.01, 0.01 * 0.01, 0.01 * 0.01, 0.002 * 0.002, 0.002 * 0.002, 0.002 * 0.002;
  return fix;
}

/// Keyframes every `span` seconds by the IMU; the pose sensor joins them; first frame at rest with a prior.
template <class E>
typename E::Params params(double span = 0.5) {
  typename E::Params p;
  p.first_frame.mode = PriorMode::kFactor;
  p.first_frame.blocks[0].value = Eigen::Vector3d::Zero();
  p.first_frame.blocks[0].sigma = Eigen::Vector3d::Constant(0.01);
  p.first_frame.blocks[1].value = Eigen::Vector3d::Zero();
  p.first_frame.blocks[1].sigma = Eigen::Vector3d::Constant(0.01);
  p.first_frame.blocks[2].value = Eigen::Vector3d::Zero();  // a rotation vector
  p.first_frame.blocks[2].sigma = Eigen::Vector3d::Constant(0.01);
  auto& imu = std::get<0>(p.sensors);
  imu.dynamic_params[0].value = Vector6d::Zero();  // the bias starts unknown
  imu.dynamic_params[0].sigma = (Vector6d() << 0.5, 0.5, 0.5, 0.05, 0.05, 0.05).finished();
  auto& pre = std::get<0>(p.processors);
  pre.vote.max_time_span = span - 1e-6;  // the sample at the span's end votes
  pre.time_tolerance = 0.0025;
  auto& pose = std::get<1>(p.processors);
  pose.time_tolerance = 0.0025;
  p.backend.max_iterations = 30;
  return p;
}

}  // namespace wolfpack::test::imupose
