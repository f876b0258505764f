// expect: wolfpack::LandmarkTracker<Name, Policy>: Policy must provide `using Observation
// expect: nothing else
#include <wolfpack/problem/processors/landmark_tracker.hpp>
#include <Eigen/Core>
using namespace wolfpack;
struct Obs {
  int id;
  Eigen::Vector2d z;
  Eigen::Matrix2d cov;
};
// A policy without `factor(const Observation&)`.
struct BrokenPolicy {
  using Observation = Obs;
  using Landmark = int;
  using Factor = int;
  static int id(const Obs& o) { return o.id; }
  static Landmark makeLandmark(const Obs& o) { return o.id; }
  static Eigen::Vector2d vector(const Obs& o) { return o.z; }
  static Eigen::Matrix2d covariance(const Obs& o) { return o.cov; }
};
static_assert(sizeof(LandmarkTracker<"broken", BrokenPolicy>) > 0);
