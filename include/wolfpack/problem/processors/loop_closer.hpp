// wolfpack/problem/processors/loop_closer.hpp — the paper's loop closer: find a past keyframe whose
// capture is similar to the current one, confirm it geometrically, add one factor between the two.
//
// What: LoopCloser<"name", Policy> takes one "place" datum at a time (a descriptor plus whatever
// geometry the policy needs). A datum joins the keyframe within its time tolerance, or waits (up to
// kPending) for one that another processor broadcasts later within min(own, other) tolerance; it
// never votes for a keyframe itself. At that keyframe K it
//   1. searches its database of (frame, datum) for candidates: frames that still exist, at least
//      `min_keyframes_apart` keyframes older than K in the trajectory, whose datum's
//      Policy::similarity(current, stored) ≥ `min_similarity` and, when `max_distance` > 0, whose
//      current position estimate is within max_distance of K's (a spatial gate);
//   2. confirms the best candidate (highest similarity; the oldest among equals) with
//      Policy::confirm(current, candidate) → std::optional<Measurement> (nullopt: rejected by
//      geometry) and Policy::factor(measurement) → std::optional<Factor> (nullopt: Σ not SPD);
//   3. adds ONE factor between the candidate's frame (frame 0) and K (frame 1): its capture and
//      feature (the measurement and its covariance) hang from K; then stores (K, datum).
// The plugin's Policy provides:
//   using Datum; using Measurement; using Factor;      // Factor links two frames (kFactorFrames == 2)
//   static bool valid(const Datum&);                   // finite values (false: refused, kNonFinite)
//   static double similarity(const Datum& current, const Datum& stored);
//   static std::optional<Measurement> confirm(const Datum& current, const Datum& candidate);
//   static std::optional<Factor> factor(const Measurement&);
//   static auto vector(const Measurement&); static auto covariance(const Measurement&);  // fixed-size Eigen: checked per datum without allocating
//
// Minimal use: plugins/relative_pose (PlaceLoopCloser):
//   using Places = Sensor<"place", PlaceSensor, PlaceLoopCloser>;
//   est.process<"place">(t, PlaceObservation{.place = 3, .p = Eigen::Vector2d(0.2, 0.0), .theta = 0.01});
//   std::size_t closures = est.processorOf<"place">().closureStats().closures;
//
// Invariants: at most one closure per joined datum; a capture (and its feature and factor) is made
// only for a closure; every joined datum enters the database once, with its keyframe.
//
// WARNING
//  * The gate counts keyframes in the current trajectory: with a sliding window, frames the manager
//    removed are not counted and their database entries are dropped.
//  * The spatial gate uses the current estimates, which drift before the closure: make max_distance
//    larger than the drift you expect, or leave it off.
//  * Data waiting for a keyframe are kept (up to kPending); older ones are dropped and counted late.
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/motion/status.hpp>
#include <wolfpack/problem/join_queue.hpp>
#include <wolfpack/problem/processors/detail/placeholder_policies.hpp>
#include <wolfpack/problem/processor.hpp>
#include <wolfpack/state/state_key.hpp>
#include <wolfpack/state/time_stamp.hpp>
#include <wolfpack/tree/nodes.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <optional>
#include <vector>

namespace wolfpack {

/// What a loop closer counts, beyond ProcessorStats.
struct LoopClosureStats {
  std::size_t searches = 0;              // joined data searched against the database
  std::size_t candidates = 0;            // database entries that passed every gate
  std::size_t closures = 0;              // factors made
  std::size_t rejected_by_geometry = 0;  // best candidates that Policy::confirm refused
};

/// LoopCloser's parameters (one type for every policy, so that it has one JSON reader).
struct LoopCloserParams {
  double time_tolerance = 0.005;        // [s]
  std::size_t min_keyframes_apart = 5;  // skip the most recent keyframes (K itself always)
  double min_similarity = 0.5;          // Policy::similarity at or above it: a candidate
  double max_distance = 0.0;            // [m] spatial gate on the current estimates (0: off)
  tree::Loss loss{};
};

/// What LoopCloser needs of its Policy (the list at the top of this file, checked).
template <class P>
concept LoopCloserPolicy =
    requires {
      typename P::Datum;
      typename P::Measurement;
      typename P::Factor;
    } && requires(const typename P::Datum& d, const typename P::Measurement& m) {
      { P::valid(d) } -> std::convertible_to<bool>;
      { P::similarity(d, d) } -> std::convertible_to<double>;
      { P::confirm(d, d) } -> std::convertible_to<std::optional<typename P::Measurement>>;
      { P::factor(m) } -> std::convertible_to<std::optional<typename P::Factor>>;
    } && ChecksDatum<P, typename P::Measurement>;

template <meta::FixedString Name, class UserPolicy, std::size_t kPending = 16>
class LoopCloser {
  static_assert(LoopCloserPolicy<UserPolicy>,
                "wolfpack::LoopCloser<Name, Policy>: Policy must provide `using Datum; using Measurement; using "
                "Factor;`, `static bool valid(const Datum&)`, `static double similarity(const Datum& current, const "
                "Datum& stored)`, `static std::optional<Measurement> confirm(const Datum& current, const Datum& "
                "candidate)`, `static std::optional<Factor> factor(const Measurement&)`, and `static auto "
                "vector(const Measurement&)` and `static auto covariance(const Measurement&)` (fixed-size Eigen)");
  // A broken policy: the rest compiles on a placeholder, so the assertion above is the only error.
  using Policy = detail::CheckedPolicy<LoopCloserPolicy<UserPolicy>, UserPolicy, detail::PlaceholderLoopPolicy>;

 public:
  static constexpr meta::FixedString kName = Name;
  using Datum = typename Policy::Datum;
  using Measurement = typename Policy::Measurement;
  using Factor = typename Policy::Factor;
  static_assert(!kHasCaptureBlockAt<Factor, 0>,
                "wolfpack::LoopCloser<Name, Policy>: Policy::Factor has a CaptureBlock<Key, 0> place, a block of the capture "
                "at the candidate keyframe, which this processor does not own; dynamic parameters are blocks of this "
                "capture: CaptureBlock<Key, 1>");
  using FrameKeys = FactorFrameKeys<Factor>;
  using Factors = meta::TypeList<Factor>;
  using Landmarks = meta::TypeList<>;
  static_assert(kFactorFrames<Factor> == 2,
                "wolfpack::LoopCloser<Name, Policy>: Policy::Factor must link two frames (FrameBlock<K, 0> and FrameBlock<K, 1>)");

  using Params = LoopCloserParams;

  LoopCloser() : LoopCloser(Params{}) {}
  explicit LoopCloser(const Params& p) : params_(p) {}
  const Params& params() const { return params_; }
  const ProcessorStats& stats() const { return stats_; }
  const LoopClosureStats& closureStats() const { return closure_stats_; }
  std::size_t databaseSize() const { return database_.size(); }
  Duration timeTolerance() const { return Duration::fromSeconds(params_.time_tolerance); }

  template <class Ctx>
  motion::Status process(Ctx& ctx, TimeStamp t, const Datum& d) {
    if (!Policy::valid(d)) {
      ++stats_.refused;
      return motion::Status::kNonFinite;
    }
    ++stats_.processed;
    if (const auto kf = ctx.tree().frameNear(t, timeTolerance())) {
      join(ctx, kf, t, d);
      return motion::Status::kOk;
    }
    stats_.late += waiting_.dropUnjoinable(ctx.tree(), timeTolerance());
    if (waiting_.push(t, d)) ++stats_.late;  // the oldest waiting datum gave way
    return motion::Status::kOk;
  }

  template <class Ctx>
  void keyframeCreated(Ctx& ctx, tree::NodeRef frame, TimeStamp t, Duration other_tolerance) {
    stats_.keyframes_joined += waiting_.takeNear(t, std::min(timeTolerance(), other_tolerance), [&](const auto& e) {
      join(ctx, ctx.frameHandle(frame), e.t, e.value);
    });
  }

 private:
  struct Entry {
    tree::NodeRef frame;
    Datum d;
  };

  // Whether at least n keyframes of the trajectory lie after `older` up to and including `newer`
  // (both exist, older first): a walk of at most n steps, not the whole gap.
  template <class Tree, class FrameT>
  static bool atLeastApart(const Tree& tree, const FrameT& older, const FrameT& newer, std::size_t n) {
    const auto& traj = tree.trajectory();
    auto it = traj.find(older.t.ns());
    for (std::size_t k = 0; k < n; ++k) {
      if (it == traj.end() || ++it == traj.end() || it->first > newer.t.ns()) return false;
    }
    return true;
  }

  template <class Ctx>
  void join(Ctx& ctx, tree::Handle<typename Ctx::FrameT> kf, TimeStamp t, const Datum& d) {
    auto& tree = ctx.tree();
    const auto* current = tree.frame(kf);
    if (!current) return;
    // Frames the manager removed take their entries with them.
    std::erase_if(database_, [&](const Entry& e) { return !tree.exists(e.frame); });
    ++closure_stats_.searches;
    const Entry* best = nullptr;
    double best_similarity = 0.0;
    TimeStamp best_t;
    for (const Entry& e : database_) {
      const auto* past = tree.frame(ctx.frameHandle(e.frame));
      if (past->t >= current->t) continue;
      const double s = Policy::similarity(d, e.d);
      if (!(s >= params_.min_similarity) || !atLeastApart(tree, *past, *current, params_.min_keyframes_apart)) continue;
      if (params_.max_distance > 0 &&
          (past->blocks.state.template get<key::P>().coeffs() - current->blocks.state.template get<key::P>().coeffs()).norm() >
              params_.max_distance)
        continue;
      ++closure_stats_.candidates;
      if (!best || s > best_similarity || (s == best_similarity && past->t < best_t)) {  // the oldest wins ties
        best = &e;
        best_similarity = s;
        best_t = past->t;
      }
    }
    if (best) close(ctx, kf, t, d, *best);
    database_.push_back(Entry{ctx.ref(kf), d});
  }

  template <class Ctx>
  void close(Ctx& ctx, tree::Handle<typename Ctx::FrameT> kf, TimeStamp t, const Datum& d, const Entry& candidate) {
    const std::optional<Measurement> m = Policy::confirm(d, candidate.d);
    if (!m) {
      ++closure_stats_.rejected_by_geometry;
      return;
    }
    const std::optional<Factor> f = Policy::factor(*m);
    if (!f) {
      ++stats_.invalid_factors;
      return;
    }
    auto& tree = ctx.tree();
    const auto cap = ctx.addCaptureFromParams(kf, t);
    const auto feat = tree.addFeature(ctx.ref(cap), Policy::vector(*m), Policy::covariance(*m));
    if (!ctx.addFactor(feat, *f, {.frames = {ctx.frameHandle(candidate.frame), kf}, .captures = {tree::NodeRef{}, ctx.ref(cap)}},
                       params_.loss)) {
      ++stats_.invalid_factors;
      return;
    }
    ++closure_stats_.closures;
  }

  Params params_;
  JoinQueue<Datum, kPending> waiting_;  // data with no keyframe near them yet
  std::vector<Entry> database_;  // in the order data joined their keyframes
  ProcessorStats stats_;
  LoopClosureStats closure_stats_;
};

}  // namespace wolfpack
