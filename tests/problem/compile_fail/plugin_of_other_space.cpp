// expect: a factor's block groups are not its keys' groups in this Space
#include <wolfpack/plugins/odometry/odometry.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/problem/tree_manager.hpp>
using namespace wolfpack;
// Planar odometry in a 3D Problem: refused by the composition, not deep inside the tree.
using E = Problem<Space3d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>, SlidingWindow>;
E e;
