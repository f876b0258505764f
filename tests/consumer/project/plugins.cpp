// A tree-only Problem from two installed plugins (odometry, absolute pose): their imported targets
// carry their include folders.
#include <wolfpack/plugins/absolute/pose_processor.hpp>
#include <wolfpack/plugins/odometry/odometry.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/problem/tree_manager.hpp>

#include <Eigen/Core>

#include <cstddef>

using namespace wolfpack;

std::size_t driveWithPlugins() {
  using Estimator = Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>,
                            Sensor<"fix", AbsoluteSensor, AbsolutePoseProcessor<Space2d>>, SlidingWindow>;
  Estimator::Params p;
  p.first_frame.mode = PriorMode::kFactor;
  p.first_frame.blocks[0].sigma = Eigen::Vector2d::Constant(0.01);
  p.first_frame.blocks[1].sigma = Eigen::Matrix<double, 1, 1>::Constant(0.01);
  std::get<0>(p.processors).vote.max_time_span = 0.999;
  Estimator est(p);
  for (int k = 1; k <= 30; ++k)
    static_cast<void>(est.process<"odom">(TimeStamp::fromSeconds(0.1 * k), Eigen::Vector3d(0.05, 0.0, 0.01)));
  return est.keyframesMade();
}
