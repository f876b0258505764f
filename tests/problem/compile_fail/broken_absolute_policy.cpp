// expect: wolfpack::AbsoluteProcessor<Name, Policy>: Policy must provide `using Measurement
// expect: nothing else
#include <wolfpack/problem/processors/absolute_processor.hpp>
#include <Eigen/Core>
#include <optional>
using namespace wolfpack;
struct Fix {
  Eigen::Vector3d p;
  Eigen::Matrix3d cov;
};
// A policy whose covariance() is missing (vector() alone cannot be checked per datum).
struct BrokenPolicy {
  using Measurement = Fix;
  using Factor = int;
  static std::optional<Factor> factor(const Fix&) { return 0; }
  static Eigen::Vector3d vector(const Fix& f) { return f.p; }
};
static_assert(sizeof(AbsoluteProcessor<"broken", BrokenPolicy>) > 0);
