// wolfpack/problem/processors/detail/placeholder_policies.hpp — what a processor compiles against
// after its policy check failed, so that the check's message is the only error.
//
// Why: a processor class names its Policy's types in its own declarations (FrameKeys =
// FactorFrameKeys<Policy::Factor>, its queues of Policy::Datum, …). With a broken Policy each of
// those failed again after the static_assert that names the fix, burying it (a policy whose
// Factor is `int`: 2–4 errors). CheckedPolicy<ok, Policy, Placeholder> is Policy when the check
// passed and a complete, inert policy of the same shape when it did not.
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/lie/rn.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/motion/status.hpp>
#include <wolfpack/state/space.hpp>
#include <wolfpack/state/state_key.hpp>

#include <Eigen/Core>

#include <optional>
#include <type_traits>

namespace wolfpack::detail {

template <bool kValid, class Policy, class Placeholder>
using CheckedPolicy = std::conditional_t<kValid, Policy, Placeholder>;

namespace placeholder {
// One datum: a scalar and its variance.
struct Datum {
  Eigen::Matrix<double, 1, 1> z = Eigen::Matrix<double, 1, 1>::Zero();
  Eigen::Matrix<double, 1, 1> cov = Eigen::Matrix<double, 1, 1>::Identity();
  int id = 0;
};
struct Landmark {
  using Keys = meta::TypeList<key::P>;
  static constexpr meta::FixedString kName{"PlaceholderLandmark"};
  int id = 0;
};
// Factors that are never made: evaluating one fails.
struct OneFrame : FactorOn<Space2d, 1, FrameBlock<key::P>> {
  static constexpr meta::FixedString kName{"PlaceholderOneFrame"};
  bool operator()(const lie::Map<const lie::R2d>&, Residual&, Jacobian<lie::R2d>*) const { return false; }
};
struct TwoFrames : FactorOn<Space2d, 1, FrameBlock<key::P, 0>, FrameBlock<key::P, 1>> {
  static constexpr meta::FixedString kName{"PlaceholderTwoFrames"};
  bool operator()(const lie::Map<const lie::R2d>&, const lie::Map<const lie::R2d>&, Residual&, Jacobian<lie::R2d>*,
                  Jacobian<lie::R2d>*) const {
    return false;
  }
};
struct Observed : FactorOn<Space2d, 1, FrameBlock<key::P>, LandmarkBlock<Landmark, key::P>> {
  static constexpr meta::FixedString kName{"PlaceholderObserved"};
  bool operator()(const lie::Map<const lie::R2d>&, const lie::Map<const lie::R2d>&, Residual&, Jacobian<lie::R2d>*,
                  Jacobian<lie::R2d>*) const {
    return false;
  }
};
struct ChecksDatum {
  static const auto& vector(const Datum& d) { return d.z; }
  static const auto& covariance(const Datum& d) { return d.cov; }
};
}  // namespace placeholder

struct PlaceholderAbsolutePolicy : placeholder::ChecksDatum {
  using Measurement = placeholder::Datum;
  using Factor = placeholder::OneFrame;
  static std::optional<Factor> factor(const Measurement&) { return std::nullopt; }
};

struct PlaceholderLandmarkPolicy : placeholder::ChecksDatum {
  using Observation = placeholder::Datum;
  using Landmark = placeholder::Landmark;
  using Factor = placeholder::Observed;
  static int id(const Observation& o) { return o.id; }
  static int id(const Landmark& l) { return l.id; }
  static Landmark makeLandmark(const Observation& o) { return Landmark{.id = o.id}; }
  static std::optional<Factor> factor(const Observation&) { return std::nullopt; }
  template <class F, class S, class L>
  static void initialize(const F&, const S&, const Observation&, L&) {}
};

struct PlaceholderLoopPolicy : placeholder::ChecksDatum {
  using Datum = placeholder::Datum;
  using Measurement = placeholder::Datum;
  using Factor = placeholder::TwoFrames;
  static bool valid(const Datum&) { return false; }
  static double similarity(const Datum&, const Datum&) { return 0.0; }
  static std::optional<Measurement> confirm(const Datum&, const Datum&) { return std::nullopt; }
  static std::optional<Factor> factor(const Measurement&) { return std::nullopt; }
};

struct PlaceholderFeaturePolicy : placeholder::ChecksDatum {
  using Observation = placeholder::Datum;
  using Factor = placeholder::TwoFrames;
  static motion::Status check(const Observation&) { return motion::Status::kNonFinite; }
  static bool matches(const Observation&, const Observation&) { return false; }
  static std::optional<Factor> factor(const Observation&, const Observation&) { return std::nullopt; }
};

}  // namespace wolfpack::detail
