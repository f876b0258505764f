// expect: the datum's size is not its processor's Data size
#include <wolfpack/plugins/odometry/odometry.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/problem/tree_manager.hpp>
using namespace wolfpack;
using E = Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>, SlidingWindow>;
// Odom2d takes (dx, dy, dθ): a 2-vector is a mistake the Problem names, not Eigen.
void f(E& e) { static_cast<void>(e.process<"odom">(TimeStamp::fromSeconds(1), Eigen::Vector2d(0.1, 0.0))); }
