// expect: wolfpack::FeatureTracker<Name, Policy>: Policy must provide `using Observation
// expect: nothing else
#include <wolfpack/problem/processors/feature_tracker.hpp>
#include <Eigen/Core>
#include <optional>
using namespace wolfpack;
struct Feature {
  Eigen::Vector2d z;
  Eigen::Matrix2d cov;
};
// A policy whose matches() takes one feature, not the pair (last, incoming).
struct BrokenPolicy {
  using Observation = Feature;
  using Factor = int;
  static motion::Status check(const Feature&) { return motion::Status::kOk; }
  static bool matches(const Feature&) { return true; }
  static std::optional<Factor> factor(const Feature&, const Feature&) { return 0; }
  static Eigen::Vector2d vector(const Feature& f) { return f.z; }
  static Eigen::Matrix2d covariance(const Feature& f) { return f.cov; }
};
static_assert(sizeof(FeatureTracker<"broken", BrokenPolicy>) > 0);
