// compile_time_bench: a tree-only Problem (no back-end) — 2D odometry and absolute pose fixes in a
// sliding window, the shape of a front-end that hands its graph to a solver of its own.
#include <wolfpack/plugins/absolute/pose_processor.hpp>
#include <wolfpack/plugins/odometry/odometry.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/problem/tree_manager.hpp>

#include <Eigen/Core>

using namespace wolfpack;

using Estimator = Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>,
                          Sensor<"fix", AbsoluteSensor, AbsolutePoseProcessor<Space2d>>, SlidingWindow>;

std::size_t drive(int steps) {
  Estimator::Params p;
  p.first_frame.mode = PriorMode::kFactor;
  p.first_frame.blocks[0].sigma = Eigen::Vector2d::Constant(0.01);
  p.first_frame.blocks[1].sigma = Eigen::Matrix<double, 1, 1>::Constant(0.01);
  Estimator est(p);
  for (int k = 1; k <= steps; ++k) {
    const TimeStamp t = TimeStamp::fromSeconds(0.1 * k);
    static_cast<void>(est.process<"odom">(t, Eigen::Vector3d(0.05, 0.0, 0.01)));
    if (k % 10 == 0)
      static_cast<void>(est.process<"fix">(t, PoseMeasurement<Space2d>{Eigen::Vector2d(0.05 * k, 0.0), lie::SO2d(0.01 * k),
                                                                       Eigen::Matrix3d::Identity() * 0.01}));
  }
  return est.keyframesMade();
}
