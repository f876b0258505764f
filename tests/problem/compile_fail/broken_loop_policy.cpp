// expect: wolfpack::LoopCloser<Name, Policy>: Policy must provide `using Datum
// expect: nothing else
#include "problem/compile_fail/loop_data.hpp"
#include <wolfpack/problem/processors/loop_closer.hpp>
#include <Eigen/Core>
#include <optional>
using namespace wolfpack;
// A policy without `similarity(const Datum&, const Datum&)`.
struct BrokenPolicy {
  using Datum = Place;
  using Measurement = Match;
  using Factor = int;
  static bool valid(const Place& p) { return p.descriptor.allFinite(); }
  static std::optional<Match> confirm(const Place&, const Place&) { return std::nullopt; }
  static std::optional<Factor> factor(const Match&) { return 0; }
  static Eigen::Vector3d vector(const Match& m) { return m.z; }
  static Eigen::Matrix3d covariance(const Match& m) { return m.cov; }
};
static_assert(sizeof(LoopCloser<"broken", BrokenPolicy>) > 0);
