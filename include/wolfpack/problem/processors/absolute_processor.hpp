// wolfpack/problem/processors/absolute_processor.hpp — the simple processor of absolute
// measurements (a pose or position fix, a GNSS fix): one factor on the keyframe of each datum.
//
// What: AbsoluteProcessor<"name", Policy> joins each measurement to the keyframe within its time
// tolerance. With no keyframe there: if it votes (Params::vote: on every datum, or when the last
// keyframe is older than max_time_span) it asks for one; otherwise the datum waits (up to
// kPending of them) for another processor's keyframe within min(own, other) tolerance, and one
// that can no longer be joined (older than the newest keyframe by more than the tolerance) is
// dropped and counted as late.
// The plugin's Policy provides:
//   using Measurement; using Factor;               // the datum; its factor (factor/factor.hpp)
//   static std::optional<Factor> factor(const Measurement&);   // nullopt: covariance not SPD
//   static auto vector(const Measurement&); static auto covariance(const Measurement&);  // fixed-size Eigen: checked per datum without allocating
//
// A finite datum whose vector is longer than max_norm (1e7: 10 000 km for a position fix) is refused
// (kBeyondRange): no sensor reads it, and one fix at 1e300 m, joined, corrupted the run for good.
// A datum stamped before the last accepted one is refused (kOutOfOrder), one at the same stamp too
// (kDuplicate): a second factor from the same reading would count it twice. One that would wait
// while stamped more than max_lead after the newest keyframe is refused (kTooFarAhead) and does not
// count as accepted: a single fix an hour ahead made every later fix "out of order".
//
// Minimal use: plugins/absolute (AbsolutePoseProcessor), plugins/gnss.
//
// Invariants: one capture, one feature and one factor per joined datum; nothing is joined twice.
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

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <optional>

namespace wolfpack {

/// What AbsoluteProcessor needs of its Policy (the list at the top of this file, checked).
template <class P>
concept AbsoluteProcessorPolicy =
    requires {
      typename P::Measurement;
      typename P::Factor;
    } && requires(const typename P::Measurement& m) {
      { P::factor(m) } -> std::convertible_to<std::optional<typename P::Factor>>;
    } && ChecksDatum<P, typename P::Measurement>;

template <meta::FixedString Name, class UserPolicy, std::size_t kPending = 16>
class AbsoluteProcessor {
  static_assert(AbsoluteProcessorPolicy<UserPolicy>,
                "wolfpack::AbsoluteProcessor<Name, Policy>: Policy must provide `using Measurement; using Factor;`, "
                "`static std::optional<Factor> factor(const Measurement&)`, and `static auto vector(const "
                "Measurement&)` and `static auto covariance(const Measurement&)` (fixed-size Eigen)");
  // A broken policy: the rest compiles on a placeholder, so the assertion above is the only error.
  using Policy = detail::CheckedPolicy<AbsoluteProcessorPolicy<UserPolicy>, UserPolicy, detail::PlaceholderAbsolutePolicy>;

 public:
  static constexpr meta::FixedString kName = Name;
  using Measurement = typename Policy::Measurement;
  using Factor = typename Policy::Factor;
  using FrameKeys = FactorFrameKeys<Factor>;
  using Factors = meta::TypeList<Factor>;
  using Landmarks = meta::TypeList<>;

  struct Params {
    double time_tolerance = 0.005;  // [s]
    KeyframeVote vote{.enabled = false, .max_time_span = 0.0};
    tree::Loss loss{};
    double max_lead = 60.0;  // [s] a waiting datum may be this far after the newest keyframe; 0: no limit
    double max_norm = 1e7;   // [the vector's units: m for a fix] longer is refused (kBeyondRange); 0: no limit
  };
  AbsoluteProcessor() : AbsoluteProcessor(Params{}) {}
  explicit AbsoluteProcessor(const Params& p) : params_(p) {}
  const Params& params() const { return params_; }
  const ProcessorStats& stats() const { return stats_; }
  Duration timeTolerance() const { return Duration::fromSeconds(params_.time_tolerance); }

  template <class Ctx>
  motion::Status process(Ctx& ctx, TimeStamp t, const Measurement& m) {
    if (!Policy::vector(m).allFinite() || !Policy::covariance(m).allFinite()) {
      ++stats_.refused;
      return motion::Status::kNonFinite;
    }
    if (params_.max_norm > 0 && !(Policy::vector(m).norm() <= params_.max_norm)) {
      ++stats_.refused;
      return motion::Status::kBeyondRange;
    }
    if (!Policy::factor(m)) {
      ++stats_.refused;
      return motion::Status::kBadCovariance;
    }
    if (stats_.processed > 0 && t <= last_) {
      ++stats_.refused;
      return t < last_ ? motion::Status::kOutOfOrder : motion::Status::kDuplicate;
    }
    auto& tree = ctx.tree();
    auto kf = tree.frameNear(t, timeTolerance());
    const bool votes = !kf && wantsKeyframe(ctx, t);
    if (!kf && !votes && tooFarAhead(ctx, t)) {
      ++stats_.refused;
      return motion::Status::kTooFarAhead;
    }
    last_ = t;
    ++stats_.processed;
    if (votes) {
      ++stats_.keyframes_voted;
      kf = ctx.createKeyframe(t, timeTolerance());
    }
    if (kf) {
      join(ctx, kf, t, m);
      return motion::Status::kOk;
    }
    stats_.late += waiting_.dropUnjoinable(tree, timeTolerance());
    if (waiting_.push(t, m)) ++stats_.late;  // the oldest waiting datum gave way
    return motion::Status::kOk;
  }

  template <class Ctx>
  void keyframeCreated(Ctx& ctx, tree::NodeRef frame, TimeStamp t, Duration other_tolerance) {
    stats_.keyframes_joined += waiting_.takeNear(t, std::min(timeTolerance(), other_tolerance), [&](const auto& e) {
      join(ctx, ctx.frameHandle(frame), e.t, e.value);
    });
  }

 private:
  template <class Ctx>
  bool wantsKeyframe(Ctx& ctx, TimeStamp t) const {
    if (!params_.vote.enabled) return false;
    if (params_.vote.max_time_span <= 0) return true;
    const auto* last = ctx.tree().frame(ctx.tree().lastFrame());
    return !last || (t - last->t).seconds() >= params_.vote.max_time_span;
  }

  template <class Ctx>
  bool tooFarAhead(Ctx& ctx, TimeStamp t) const {
    const auto* newest = ctx.tree().frame(ctx.tree().lastFrame());
    return params_.max_lead > 0 && newest && t - newest->t > Duration::fromSeconds(params_.max_lead);
  }

  template <class Ctx>
  void join(Ctx& ctx, tree::Handle<typename Ctx::FrameT> kf, TimeStamp t, const Measurement& m) {
    auto& tree = ctx.tree();
    const auto cap = ctx.addCaptureFromParams(kf, t);
    const auto feat = tree.addFeature(ctx.ref(cap), Policy::vector(m), Policy::covariance(m));
    if (!ctx.addFactor(feat, *Policy::factor(m), {.frames = {kf}, .captures = {ctx.ref(cap)}}, params_.loss))
      ++stats_.invalid_factors;
  }

  Params params_;
  JoinQueue<Measurement, kPending> waiting_;  // data with no keyframe near them yet
  TimeStamp last_{};  // the newest accepted datum's stamp
  ProcessorStats stats_;
};

}  // namespace wolfpack
