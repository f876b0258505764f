// expect: Policy::Factor has a CaptureBlock<Key, 0> place, a block of the capture at the candidate keyframe
// expect: nothing else
#include "problem/compile_fail/loop_data.hpp"
#include <wolfpack/factor/factor.hpp>
#include <wolfpack/problem/processors/loop_closer.hpp>
#include <wolfpack/state/space.hpp>
#include <wolfpack/state/state_key.hpp>
#include <Eigen/Core>
#include <optional>
using namespace wolfpack;
// A loop factor on a dynamic parameter of the candidate keyframe's capture, which the loop closer
// does not own (issue 11: such a factor was silently never made).
struct LoopWithOffset
    : FactorOn<Space2d, 3, FrameBlock<key::P, 0>, FrameBlock<key::P, 1>, CaptureBlock<key::Intrinsics<1>, 0>> {};
struct Policy {
  using Datum = Place;
  using Measurement = Match;
  using Factor = LoopWithOffset;
  static bool valid(const Place& p) { return p.descriptor.allFinite(); }
  static double similarity(const Place& a, const Place& b) { return -(a.descriptor - b.descriptor).norm(); }
  static std::optional<Match> confirm(const Place&, const Place&) { return std::nullopt; }
  static std::optional<Factor> factor(const Match&) { return Factor{}; }
  static Eigen::Vector3d vector(const Match& m) { return m.z; }
  static Eigen::Matrix3d covariance(const Match& m) { return m.cov; }
};
static_assert(sizeof(LoopCloser<"loop", Policy>) > 0);
