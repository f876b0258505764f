// wolfpack/problem/processors/landmark_tracker.hpp — the paper's feature-to-landmark tracker:
// observations of landmarks, matched against the map, new ones becoming landmarks.
//
// What: LandmarkTracker<"name", Policy> takes one capture of observations at a time
// (std::span<const Observation>). Each observation is matched to a map landmark by the policy's
// association (an id here: the data association of WOLF's hello-world; a descriptor matcher is a
// policy too). On a keyframe — one within tolerance, one it votes for, or one another processor
// broadcasts later within min(own, other) tolerance — it makes a capture, one feature and one
// factor per observation, creating and initializing (from the frame and sensor estimates) the
// landmarks not in the map yet.
// Keyframe vote (Params::keyframes = kJoin): when fewer than `min_tracked` observations match known
// landmarks, or the last keyframe is older than `max_time_span` (each 0 = off); with kOwn
// every capture without a keyframe within tolerance gets one at its stamp.
// The plugin's Policy provides:
//   using Observation; using Landmark; using Factor;
//   static int id(const Observation&);  static int id(const Landmark&);
//   static Landmark makeLandmark(const Observation&);
//   static std::optional<Factor> factor(const Observation&);   // nullopt: covariance not SPD
//   static auto vector(const Observation&); static auto covariance(const Observation&);  // fixed-size Eigen: checked per datum without allocating
//   template <class Frame, class SensorNode, class LandmarkNode>
//   static void initialize(const Frame&, const SensorNode&, const Observation&, LandmarkNode&);
//
// Minimal use: plugins/range_bearing (RangeBearingProcessor).
//
// WARNING
//  * Captures waiting for a keyframe are kept (up to 16); older ones are dropped and counted late.
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/motion/status.hpp>
#include <wolfpack/problem/join_queue.hpp>
#include <wolfpack/problem/processors/detail/placeholder_policies.hpp>
#include <wolfpack/problem/processor.hpp>
#include <wolfpack/state/time_stamp.hpp>
#include <wolfpack/tree/nodes.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

namespace wolfpack {

/// Where a tracker's capture goes (LandmarkTracker::Params::keyframes): the keyframe within
/// time_tolerance of it, or, when there is none, one it votes for by min_tracked / max_time_span, or
/// one it waits for (kJoin); or always a keyframe at its own stamp (kOwn: no observation moved in
/// time, whatever the other sensors' rates).
enum class TrackerKeyframes : std::uint8_t { kJoin, kOwn };

/// What LandmarkTracker needs of its Policy (the list at the top of this file, checked).
template <class P>
concept LandmarkTrackerPolicy =
    requires {
      typename P::Observation;
      typename P::Landmark;
      typename P::Factor;
    } && requires(const typename P::Observation& o, const typename P::Landmark& l) {
      { P::id(o) } -> std::convertible_to<int>;
      { P::id(l) } -> std::convertible_to<int>;
      { P::makeLandmark(o) } -> std::convertible_to<typename P::Landmark>;
      { P::factor(o) } -> std::convertible_to<std::optional<typename P::Factor>>;
    } && ChecksDatum<P, typename P::Observation>;

template <meta::FixedString Name, class UserPolicy>
class LandmarkTracker {
  static_assert(LandmarkTrackerPolicy<UserPolicy>,
                "wolfpack::LandmarkTracker<Name, Policy>: Policy must provide `using Observation; using Landmark; "
                "using Factor;`, `static int id(const Observation&)`, `static int id(const Landmark&)`, `static "
                "Landmark makeLandmark(const Observation&)`, `static std::optional<Factor> factor(const Observation&)`, "
                "`static auto vector(const Observation&)` and `static auto covariance(const Observation&)` (fixed-size "
                "Eigen), and `template <class F, class S, class L> static void initialize(const F&, const S&, const "
                "Observation&, L&)`");
  // A broken policy: the rest compiles on a placeholder, so the assertion above is the only error.
  using Policy = detail::CheckedPolicy<LandmarkTrackerPolicy<UserPolicy>, UserPolicy, detail::PlaceholderLandmarkPolicy>;

 public:
  static constexpr meta::FixedString kName = Name;
  using Observation = typename Policy::Observation;
  using Landmark = typename Policy::Landmark;
  using Factor = typename Policy::Factor;
  using FrameKeys = FactorFrameKeys<Factor>;
  using Factors = meta::TypeList<Factor>;
  using Landmarks = meta::TypeList<Landmark>;

  struct Params {
    double time_tolerance = 0.005;  // [s]
    TrackerKeyframes keyframes = TrackerKeyframes::kJoin;
    std::size_t min_tracked = 0;    // kJoin: vote when fewer observations match known landmarks (0: off)
    double max_time_span = 0.0;     // [s] kJoin: vote when the last keyframe is older (0: off)
    tree::Loss loss{};
  };
  static constexpr std::size_t kMaxPending = 16;

  LandmarkTracker() : LandmarkTracker(Params{}) {}
  explicit LandmarkTracker(const Params& p) : params_(p) {}
  const Params& params() const { return params_; }
  const ProcessorStats& stats() const { return stats_; }
  Duration timeTolerance() const { return Duration::fromSeconds(params_.time_tolerance); }
  std::size_t landmarksCreated() const { return created_; }

  template <class Ctx>
  motion::Status process(Ctx& ctx, TimeStamp t, std::span<const Observation> obs) {
    for (const Observation& o : obs) {
      if (!Policy::vector(o).allFinite() || !Policy::covariance(o).allFinite()) {
        ++stats_.refused;
        return motion::Status::kNonFinite;
      }
      if (!Policy::factor(o)) {
        ++stats_.refused;
        return motion::Status::kBadCovariance;
      }
    }
    ++stats_.processed;
    auto& tree = ctx.tree();
    auto kf = tree.frameNear(t, timeTolerance());
    if (!kf && wantsKeyframe(ctx, t, obs)) {
      ++stats_.keyframes_voted;
      kf = ctx.createKeyframe(t, timeTolerance());
    }
    if (kf) {
      join(ctx, kf, t, obs);
      return motion::Status::kOk;
    }
    if (waiting_.push(t, std::vector<Observation>(obs.begin(), obs.end()))) ++stats_.late;  // the oldest gave way
    return motion::Status::kOk;
  }

  template <class Ctx>
  void keyframeCreated(Ctx& ctx, tree::NodeRef frame, TimeStamp t, Duration other_tolerance) {
    const Duration tol = std::min(timeTolerance(), other_tolerance);
    stats_.keyframes_joined += waiting_.takeNear(t, tol, [&](const auto& e) {
      join(ctx, ctx.frameHandle(frame), e.t, std::span<const Observation>(e.value));
    });
    // Older than this keyframe and not joined: never will be.
    stats_.late += waiting_.dropIf([&](const auto& e) { return e.t + tol < t; });
  }

 private:

  template <class Ctx>
  tree::NodeRef find(Ctx& ctx, int id) {
    auto& tree = ctx.tree();
    if (auto it = ids_.find(id); it != ids_.end()) {
      if (tree.exists(it->second)) return it->second;
      ids_.erase(it);
    }
    tree::NodeRef found;  // a landmark of the initial map, or made by another tracker
    tree.template landmarks<Landmark>().forEach([&](auto h, const auto& n) {
      if (found.null() && Policy::id(n.data) == id) found = ctx.ref(h);
    });
    if (!found.null()) ids_[id] = found;
    return found;
  }

  template <class Ctx>
  bool wantsKeyframe(Ctx& ctx, TimeStamp t, std::span<const Observation> obs) {
    if (params_.keyframes == TrackerKeyframes::kOwn) return true;
    if (params_.max_time_span > 0) {
      const auto* last = ctx.tree().frame(ctx.tree().lastFrame());
      if (!last || (t - last->t).seconds() >= params_.max_time_span) return true;
    }
    if (params_.min_tracked == 0) return false;
    std::size_t tracked = 0;
    for (const Observation& o : obs) tracked += !find(ctx, Policy::id(o)).null();
    return tracked < params_.min_tracked;
  }

  template <class Ctx>
  void join(Ctx& ctx, tree::Handle<typename Ctx::FrameT> kf, TimeStamp t, std::span<const Observation> obs) {
    auto& tree = ctx.tree();
    const auto cap = ctx.addCaptureFromParams(kf, t);
    const tree::NodeRef cap_ref = ctx.ref(cap);
    for (const Observation& o : obs) {
      tree::NodeRef lm = find(ctx, Policy::id(o));
      if (lm.null()) {
        const auto h = tree.addLandmark(Policy::makeLandmark(o));
        Policy::initialize(*tree.frame(kf), ctx.sensor(), o, *tree.landmark(h));
        lm = ctx.ref(h);
        ids_[Policy::id(o)] = lm;
        ++created_;
      }
      const auto feat = tree.addFeature(cap_ref, Policy::vector(o), Policy::covariance(o));
      if (!ctx.addFactor(feat, *Policy::factor(o), {.frames = {kf}, .captures = {cap_ref}, .landmark = lm}, params_.loss))
        ++stats_.invalid_factors;
    }
  }

  Params params_;
  JoinQueue<std::vector<Observation>, kMaxPending> waiting_;  // observations with no keyframe near them yet
  std::unordered_map<int, tree::NodeRef> ids_;
  std::size_t created_ = 0;
  ProcessorStats stats_;
};

}  // namespace wolfpack
