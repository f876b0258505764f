// wolfpack/problem/processors/feature_tracker.hpp — the paper's feature-to-feature tracker: features
// tracked from capture to capture in a track matrix, one factor per match between two keyframes.
//
// What: FeatureTracker<"name", Policy> takes one capture of features at a time
// (std::span<const Observation>) and, as WOLF's ProcessorTrackerFeature, keeps three captures:
//   origin    the capture at the last keyframe (its features start or continue the tracks);
//   last      the newest processed capture, not at a keyframe yet (origin itself right after a keyframe);
//   incoming  the capture being processed.
// Per incoming capture:
//   1. the first capture ever joins the keyframe within tolerance, or makes one ("if nobody gave
//      one"); all its features (up to max_new_features) start tracks; origin = last = it;
//   2. track: every track alive in last is searched in incoming (Policy::matches(feature in last,
//      feature in incoming), each incoming feature used once): a match extends the track;
//   3. keyframe: (a) if a keyframe lies within tolerance of incoming (another processor made it),
//      incoming is closed there; otherwise (b) if the tracks alive in incoming drop below
//      `min_tracks`, or origin is older than `max_time_span`, the tracker votes for a keyframe at
//      LAST (which still sees enough tracks; WOLF's rule) and closes last there — when last is
//      origin already, at incoming instead; otherwise (c) incoming replaces last (the replaced last
//      leaves the track matrix);
//   closing capture C at keyframe K: a capture at K with one feature (C's) and one factor
//   Policy::factor(feature in origin, feature in C) per track present in both origin and C, between
//   origin's keyframe (frame 0) and K (frame 1); new features of C (not tracked, up to
//   max_new_features) start tracks (WOLF's processNew), those of last are tracked into incoming;
//   the old origin leaves the track matrix; origin = C.
//   A keyframe broadcast by another processor (keyframeCreated) within min(own, other) tolerance of
//   last closes last there; one between origin and last cannot be joined (its capture is gone) and
//   is counted late.
// The track matrix (FeatureTrackMatrix): track id → the feature of each capture on that track, and
// per capture its features by track id; it holds origin, last and incoming only.
// The plugin's Policy provides:
//   using Observation; using Factor;                   // Factor links two frames (kFactorFrames == 2)
//   static motion::Status check(const Observation&);   // kOk, kNonFinite, kBadCovariance
//   static bool matches(const Observation& in_last, const Observation& in_incoming);
//   static std::optional<Factor> factor(const Observation& in_origin, const Observation& in_last);
//   static auto vector(const Observation&); static auto covariance(const Observation&);  // fixed-size Eigen: checked per datum without allocating
//
// Minimal use: plugins/point_features (PointFeatureTracker):
//   using Cam = Sensor<"points", PointFeatureSensor, PointFeatureTracker>;
//   est.process<"points">(t, std::span<const PointObservation2d>(features));
//
// Invariants: a factor links two consecutive keyframes of this tracker; one factor per track
// present in both; a track id is never reused; the track matrix holds at most three captures.
//
// WARNING
//  * A keyframe voted at last lies in the past of incoming: a motion processor splits its buffer
//    there (MotionProcessor does).
//  * Captures are refused whole when one feature is bad (the status of the first bad one).
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/motion/status.hpp>
#include <wolfpack/problem/processor.hpp>
#include <wolfpack/problem/processors/detail/placeholder_policies.hpp>
#include <wolfpack/state/time_stamp.hpp>
#include <wolfpack/tree/nodes.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <vector>

namespace wolfpack {

/// Track id → the feature of each capture on that track; capture id → its features by track id.
template <class Observation>
class FeatureTrackMatrix {
 public:
  using TrackId = std::uint64_t;
  using CaptureId = std::uint64_t;
  using Snapshot = std::map<TrackId, Observation>;

  TrackId newTrack(CaptureId c, const Observation& o) {
    const TrackId id = next_track_++;
    add(id, c, o);
    return id;
  }
  void add(TrackId track, CaptureId c, const Observation& o) {
    tracks_[track][c] = o;
    captures_[c][track] = o;
  }
  /// Removes capture c from both views; tracks left without features go.
  void removeCapture(CaptureId c) {
    const auto it = captures_.find(c);
    if (it == captures_.end()) return;
    for (const auto& [track, o] : it->second) {
      auto t = tracks_.find(track);
      t->second.erase(c);
      if (t->second.empty()) tracks_.erase(t);
    }
    captures_.erase(it);
  }
  /// The features of capture c by track id (empty when c has none).
  const Snapshot& snapshot(CaptureId c) const {
    const auto it = captures_.find(c);
    return it == captures_.end() ? empty_ : it->second;
  }
  /// The features of one track by capture id (empty when it does not exist).
  const std::map<CaptureId, Observation>& track(TrackId t) const {
    const auto it = tracks_.find(t);
    return it == tracks_.end() ? empty_track_ : it->second;
  }
  std::size_t numTracks() const { return tracks_.size(); }
  std::size_t numCaptures() const { return captures_.size(); }
  TrackId tracksCreated() const { return next_track_; }

 private:
  std::map<TrackId, std::map<CaptureId, Observation>> tracks_;
  std::map<CaptureId, Snapshot> captures_;
  Snapshot empty_;
  std::map<CaptureId, Observation> empty_track_;
  TrackId next_track_ = 0;
};

/// What a feature tracker counts, beyond ProcessorStats.
struct FeatureTrackerStats {
  std::size_t tracks_alive = 0;  // tracks in the newest capture, after tracking
  std::size_t factors = 0;       // factors made (one per origin↔keyframe match)
};

/// FeatureTracker's parameters (one type for every policy, so that it has one JSON reader).
struct FeatureTrackerParams {
  double time_tolerance = 0.005;     // [s]
  std::size_t min_tracks = 0;        // vote when fewer tracks survive into incoming (0: off; WOLF's min_features_for_keyframe)
  double max_time_span = 0.0;        // [s] vote when origin is older (0: off)
  std::size_t max_new_features = 0;  // tracks started per keyframe (0: every untracked feature)
  tree::Loss loss{};
};

/// What FeatureTracker needs of its Policy (the list at the top of this file, checked).
template <class P>
concept FeatureTrackerPolicy =
    requires {
      typename P::Observation;
      typename P::Factor;
    } && requires(const typename P::Observation& a, const typename P::Observation& b) {
      { P::check(a) } -> std::convertible_to<motion::Status>;
      { P::matches(a, b) } -> std::convertible_to<bool>;
      { P::factor(a, b) } -> std::convertible_to<std::optional<typename P::Factor>>;
    } && ChecksDatum<P, typename P::Observation>;

template <meta::FixedString Name, class UserPolicy>
class FeatureTracker {
  static_assert(FeatureTrackerPolicy<UserPolicy>,
                "wolfpack::FeatureTracker<Name, Policy>: Policy must provide `using Observation; using Factor;`, "
                "`static motion::Status check(const Observation&)`, `static bool matches(const Observation& in_last, "
                "const Observation& in_incoming)`, `static std::optional<Factor> factor(const Observation& in_origin, "
                "const Observation& in_last)`, and `static auto vector(const Observation&)` and `static auto "
                "covariance(const Observation&)` (fixed-size Eigen)");
  // A broken policy: the rest compiles on a placeholder, so the assertion above is the only error.
  using Policy = detail::CheckedPolicy<FeatureTrackerPolicy<UserPolicy>, UserPolicy, detail::PlaceholderFeaturePolicy>;

 public:
  static constexpr meta::FixedString kName = Name;
  using Observation = typename Policy::Observation;
  using Factor = typename Policy::Factor;
  static_assert(!kHasCaptureBlockAt<Factor, 0>,
                "wolfpack::FeatureTracker<Name, Policy>: Policy::Factor has a CaptureBlock<Key, 0> place, a block of the capture "
                "at the origin keyframe, which this processor does not own; dynamic parameters are blocks of this "
                "capture: CaptureBlock<Key, 1>");
  using FrameKeys = FactorFrameKeys<Factor>;
  using Factors = meta::TypeList<Factor>;
  using Landmarks = meta::TypeList<>;
  using TrackMatrix = FeatureTrackMatrix<Observation>;
  static_assert(kFactorFrames<Factor> == 2,
                "wolfpack::FeatureTracker<Name, Policy>: Policy::Factor must link two frames (FrameBlock<K, 0> and FrameBlock<K, 1>)");

  using Params = FeatureTrackerParams;

  FeatureTracker() : FeatureTracker(Params{}) {}
  explicit FeatureTracker(const Params& p) : params_(p) {}
  const Params& params() const { return params_; }
  const ProcessorStats& stats() const { return stats_; }
  const FeatureTrackerStats& trackerStats() const { return tracker_stats_; }
  const TrackMatrix& trackMatrix() const { return matrix_; }
  Duration timeTolerance() const { return Duration::fromSeconds(params_.time_tolerance); }

  template <class Ctx>
  motion::Status process(Ctx& ctx, TimeStamp t, std::span<const Observation> obs) {
    for (const Observation& o : obs) {
      if (const motion::Status s = Policy::check(o); s != motion::Status::kOk) {
        ++stats_.refused;
        return s;
      }
    }
    ++stats_.processed;
    auto& tree = ctx.tree();
    Capture in{next_capture_++, t, std::vector<Observation>(obs.begin(), obs.end()), std::vector<bool>(obs.size(), false)};
    if (!origin_) {  // 1. the first capture
      auto kf = tree.frameNear(t, timeTolerance());
      if (!kf) {
        ++stats_.keyframes_voted;
        kf = ctx.createKeyframe(t, timeTolerance());
        if (!kf) return motion::Status::kOk;
      }
      origin_kf_ = ctx.ref(kf);
      detect(in);
      tracker_stats_.tracks_alive = matrix_.snapshot(in.id).size();
      origin_ = in;
      last_ = in;
      return motion::Status::kOk;
    }
    trackInto(*last_, in);  // 2.
    tracker_stats_.tracks_alive = matrix_.snapshot(in.id).size();
    // 3. (a) a keyframe is already there.
    if (const auto kf = tree.frameNear(t, timeTolerance())) {
      ++stats_.keyframes_joined;
      dropLast();
      close(ctx, in, ctx.ref(kf));
      return motion::Status::kOk;
    }
    // (b) the vote: at last, or at incoming when last is the origin.
    if (wantsKeyframe(tracker_stats_.tracks_alive, t)) {
      const bool at_last = last_->id != origin_->id;
      const TimeStamp t_kf = at_last ? last_->t : t;
      ++stats_.keyframes_voted;
      const auto kf = ctx.createKeyframe(t_kf, timeTolerance());
      if (kf) {
        if (at_last) {
          Capture last = *last_;
          close(ctx, last, ctx.ref(kf));
          trackInto(*origin_, in);  // the tracks just started in last (now the origin)
          tracker_stats_.tracks_alive = matrix_.snapshot(in.id).size();
          last_ = in;
        } else {
          close(ctx, in, ctx.ref(kf));
        }
        return motion::Status::kOk;
      }
    }
    // (c) incoming replaces last.
    dropLast();
    last_ = in;
    return motion::Status::kOk;
  }

  template <class Ctx>
  void keyframeCreated(Ctx& ctx, tree::NodeRef frame, TimeStamp t, Duration other_tolerance) {
    if (!origin_) return;  // the first capture will find it
    const Duration tol = std::min(timeTolerance(), other_tolerance);
    if (abs(t - origin_->t) <= tol) return;  // our origin
    if (last_->id != origin_->id && abs(t - last_->t) <= tol) {
      ++stats_.keyframes_joined;
      Capture last = *last_;
      close(ctx, last, frame);
      return;
    }
    if (t < last_->t) ++stats_.late;  // between origin and last: the captures there are gone
  }

 private:
  struct Capture {
    typename TrackMatrix::CaptureId id = 0;
    TimeStamp t;
    std::vector<Observation> raw;
    std::vector<bool> tracked;  // per raw feature: on a track
  };

  bool wantsKeyframe(std::size_t alive, TimeStamp t) const {
    if (params_.min_tracks > 0 && alive < params_.min_tracks) return true;
    return params_.max_time_span > 0 && (t - origin_->t).seconds() >= params_.max_time_span;
  }

  // Extends the tracks of `from` into `in`, each incoming feature used once; tracks `in` already
  // has are skipped (so it runs again after new tracks start in `from`).
  void trackInto(const Capture& from, Capture& in) {
    const auto& known = matrix_.snapshot(in.id);
    for (const auto& [track, o_from] : matrix_.snapshot(from.id)) {
      if (known.count(track)) continue;
      for (std::size_t k = 0; k < in.raw.size(); ++k) {
        if (in.tracked[k] || !Policy::matches(o_from, in.raw[k])) continue;
        in.tracked[k] = true;
        matrix_.add(track, in.id, in.raw[k]);
        break;
      }
    }
  }

  // New tracks from the untracked features of c (WOLF's processNew).
  void detect(Capture& c) {
    std::size_t made = 0;
    for (std::size_t k = 0; k < c.raw.size(); ++k) {
      if (c.tracked[k]) continue;
      if (params_.max_new_features > 0 && made == params_.max_new_features) break;
      c.tracked[k] = true;
      matrix_.newTrack(c.id, c.raw[k]);
      ++made;
    }
  }

  void dropLast() {
    if (last_ && last_->id != origin_->id) matrix_.removeCapture(last_->id);
  }

  // Closes capture c at keyframe kf: the factors origin↔c, new tracks in c, c becomes the origin.
  template <class Ctx>
  void close(Ctx& ctx, Capture& c, tree::NodeRef kf_ref) {
    auto& tree = ctx.tree();
    const auto kf = ctx.frameHandle(kf_ref);
    if (tree.exists(origin_kf_) && origin_kf_ != kf_ref) {
      const auto& at_origin = matrix_.snapshot(origin_->id);
      tree::NodeRef cap;
      for (const auto& [track, o_c] : matrix_.snapshot(c.id)) {
        const auto it = at_origin.find(track);
        if (it == at_origin.end()) continue;
        const std::optional<Factor> f = Policy::factor(it->second, o_c);
        if (!f) {
          ++stats_.invalid_factors;
          continue;
        }
        if (cap.null()) cap = ctx.ref(ctx.addCaptureFromParams(kf, c.t));
        const auto feat = tree.addFeature(cap, Policy::vector(o_c), Policy::covariance(o_c));
        if (!ctx.addFactor(feat, *f, {.frames = {ctx.frameHandle(origin_kf_), kf}, .captures = {tree::NodeRef{}, cap}},
                           params_.loss)) {
          ++stats_.invalid_factors;
          continue;
        }
        ++tracker_stats_.factors;
      }
    }
    detect(c);
    matrix_.removeCapture(origin_->id);
    origin_ = c;
    origin_kf_ = kf_ref;
    last_ = c;
  }

  Params params_;
  TrackMatrix matrix_;
  std::optional<Capture> origin_, last_;
  tree::NodeRef origin_kf_;
  typename TrackMatrix::CaptureId next_capture_ = 0;
  ProcessorStats stats_;
  FeatureTrackerStats tracker_stats_;
};

}  // namespace wolfpack
