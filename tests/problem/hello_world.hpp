// tests/problem/hello_world.hpp — WOLF's 2D hello world as a Problem type, and a simulated run
// of it (odometry, range-bearing to point landmarks, an absolute pose fix): shared by the problem
// tests and the example's test.
#pragma once

#include <wolfpack/plugins/absolute/pose_processor.hpp>
#include <wolfpack/plugins/odometry/odometry.hpp>
#include <wolfpack/plugins/range_bearing/range_bearing_processor.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/solver/ceres/backend.hpp>

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <span>
#include <vector>

namespace wolfpack::test::hello {

template <class Manager, class Backend = CeresBackend>
using EstimatorWith = Problem<Space2d,
                              Sensor<"odom", Odom2dSensor, Odom2dProcessor>,
                              Sensor<"rb", RangeBearingSensor, RangeBearingProcessor>,
                              Sensor<"fix", AbsoluteSensor, AbsolutePoseProcessor<Space2d>>,
                              Manager, Backend>;
using Estimator = EstimatorWith<KeepAll>;

/// The simulated world: a robot driving a circle-ish path among point landmarks.
struct World {
  std::vector<Eigen::Vector2d> landmarks{{2.0, 1.0}, {4.0, -1.0}, {6.0, 2.0}, {3.0, 4.0}, {0.0, 3.0}};
  Eigen::Vector2d sensor_p{0.2, 0.0};  // extrinsics, body frame
  double sensor_o = 0.0;
  double range_max = 6.0;

  // Ground-truth pose at time t (v = 0.5 m/s, ω = 0.1 rad/s, from the origin).
  static motion::Pose2<double> pose(double t) {
    const double v = 0.5, w = 0.1;
    const double th = w * t;
    return motion::Pose2<double>(Eigen::Vector2d(v / w * std::sin(th), v / w * (1 - std::cos(th))), lie::SO2d(th));
  }
  // Body-frame increment between two times.
  static Eigen::Vector3d increment(double t0, double t1) {
    const auto a = pose(t0), b = pose(t1);
    const Eigen::Vector2d dp = a.R.inverse().act(b.p - a.p);
    return Eigen::Vector3d(dp.x(), dp.y(), (b.R.angle() - a.R.angle()));
  }
  std::vector<RangeBearingObservation> observe(double t, std::mt19937* rng = nullptr, double sr = 0, double sb = 0) const {
    std::vector<RangeBearingObservation> out;
    const auto x = pose(t);
    std::normal_distribution<double> n(0.0, 1.0);
    for (std::size_t i = 0; i < landmarks.size(); ++i) {
      const Eigen::Vector2d l_b = x.R.inverse().act(landmarks[i] - x.p);
      const Eigen::Vector2d l_s = lie::SO2d(sensor_o).inverse().act(l_b - sensor_p);
      const double r = l_s.norm();
      if (r > range_max) continue;
      RangeBearingObservation o;
      o.id = static_cast<int>(i);
      o.range = r + (rng ? sr * n(*rng) : 0.0);
      o.bearing = std::atan2(l_s.y(), l_s.x()) + (rng ? sb * n(*rng) : 0.0);
      o.covariance = Eigen::Vector2d(0.01 * 0.01, 0.002 * 0.002).asDiagonal();  // what the sensor claims
      out.push_back(o);
    }
    return out;
  }
};

/// The first frame of a 2D Problem at the origin, with a prior factor of σ 0.01 on P and O.
template <class Params>
void anchorAtOrigin(Params& p) {
  p.first_frame.mode = PriorMode::kFactor;
  p.first_frame.blocks[0].value = Eigen::Vector2d::Zero();
  p.first_frame.blocks[0].sigma = Eigen::Vector2d::Constant(0.01);
  p.first_frame.blocks[1].value = Eigen::Matrix<double, 1, 1>::Zero();
  p.first_frame.blocks[1].sigma = Eigen::Matrix<double, 1, 1>::Constant(0.01);
}

/// Parameters of the hello world: keyframe every second of odometry, the first frame at the
/// origin with a prior, the sensor extrinsics fixed or estimated.
template <class E = Estimator>
typename E::Params params(bool estimate_extrinsics) {
  typename E::Params p;
  anchorAtOrigin(p);
  auto& rb = std::get<1>(p.sensors);
  rb.static_params[0].value = Eigen::Vector2d(0.2, 0.0);
  rb.static_params[0].fixed = !estimate_extrinsics;
  rb.static_params[1].value = Eigen::Matrix<double, 1, 1>::Zero();
  rb.static_params[1].fixed = true;
  auto& odom = std::get<0>(p.processors);
  odom.vote.max_time_span = 0.999;
  odom.time_tolerance = 0.05;
  auto& tracker = std::get<1>(p.processors);
  tracker.time_tolerance = 0.05;
  auto& fix = std::get<2>(p.processors);
  fix.time_tolerance = 0.05;
  p.backend.max_iterations = 50;
  return p;
}

}  // namespace wolfpack::test::hello
