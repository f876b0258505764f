// wolfpack/problem/processors/motion_processor.hpp — the paper's motion processor: drives a
// motion::Preintegrator between keyframes and emits one motion factor per keyframe.
//
// What: MotionProcessor<"name", Model, Capacity> works for every motion model (IMU, odometry 2D/3D,
// differential drive): the model supplies f, g, ∘, ⊞ and the processor does the rest, as WOLF's
// ProcessorMotion does:
//   * origin — the keyframe its buffer starts at, with the origin capture that owns the dynamic
//     calibration block of that keyframe (IMU bias); last — the buffer's newest sample;
//   * keyframe vote (Params::vote): time span, buffer length, distance, angle (each 0 = off);
//     when it votes it asks the Problem for a keyframe at the newest sample, then closes the buffer
//     into a capture + feature + MotionFactorBlocks<Model> from origin to the new keyframe;
//   * another processor's keyframe (keyframeCreated) inside the buffer splits it there
//     (Preintegrator::split); one within tolerance of the newest sample closes the whole buffer;
//     one later than the newest sample waits until the data reaches it; one older than the origin
//     cannot be joined any more (the frames between are already linked) and is counted as late;
//   * initialGuess/state: x_t = x_origin ⊞ Δ̄_origin,t, with x_origin read from the tree (the latest
//     estimate), so state(t) answers at sensor rate; for t between two older keyframes of the
//     window, x_i ⊞ Δ̄_i(t) from that interval's kept samples, moved by the time share of the
//     interval's misfit to x_j, so that it meets both estimates (each closed interval keeps its
//     samples' stamps and deltas while both its keyframes are in the tree);
//   * Params::hold: a sample's rate covers (t_k−1, t_k] (kBackward, the pre-integrator's convention:
//     an IMU's sample) or (t_k, t_k+1] (kForward: a command held until the next one, MRCLAM's);
//   * after a solve, a calibration that moved by more than Params::reintegration_threshold
//     re-integrates the buffer (Preintegrator::updateCalibration);
//   * a combined model (motion::Combined<M>, e.g. motion::ImuCombined): each factor whitens by the
//     joint covariance of (Δ, c_j − c_i), the calibration's walk inside the interval included.
//
// Minimal use:
//   using ImuProcessor = MotionProcessor<"imu_preintegrator", motion::Imu>;
//   using Estimator = Problem<Space3d, Sensor<"imu", ImuSensor, ImuProcessor>, …>;
//   est.process<"imu">(t, u);          // u: Model::Data (IMU: acc, gyro)
//
// Invariants: process() allocates nothing unless a keyframe is made; a refused sample (NaN, out of
// order, duplicate, beyond the sensor's range) changes nothing and its motion::Status is returned.
// A sample after a gap longer than max_gap is refused (kGap) too, but restarts the motion chain at
// its stamp (restartAfterGap), so the sensor is not lost for good. The vote's keyframe is looked for
// within min(time_tolerance, half the buffer's span), so it is never the origin.
//
// WARNING
//  * The sensor policy must declare the calibration key: in DynamicKeys for a dynamic calibration
//    (IMU bias: key::ImuBias), in StaticKeys for a static one (DiffDrive: key::Intrinsics<3>).
//  * The buffer has a fixed Capacity: the processor votes for a keyframe before it is full.
//  * state(t) inside an older interval uses the deltas integrated with that interval's calibration
//    guess: a calibration that moved since is corrected only through the misfit share (exact at
//    both keyframes, first order between). A keyframe thinned out by DualRateWindow ends the answers
//    in its two intervals.
#pragma once

#include <wolfpack/factor/motion_factor_blocks.hpp>
#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>
#include <wolfpack/motion/status.hpp>
#include <wolfpack/problem/join_queue.hpp>
#include <wolfpack/problem/processor.hpp>
#include <wolfpack/state/time_stamp.hpp>
#include <wolfpack/tree/nodes.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>
#include <deque>
#include <iterator>
#include <optional>
#include <utility>
#include <vector>

namespace wolfpack {

template <meta::FixedString Name, template <class> class ModelT, std::size_t Capacity = 1024>
class MotionProcessor {
 public:
  static constexpr meta::FixedString kName = Name;
  using Model = ModelT<double>;
  using Preintegrator = motion::Preintegrator<ModelT, double, Capacity>;
  using Data = typename Model::Data;
  using State = typename Model::State;
  using Calib = typename Model::Calib;
  using Layout = StateBlocks<State>;
  using Factor = MotionFactorBlocks<Model>;
  using CalibKey = typename Factor::CalibKey;
  using FrameKeys = typename Layout::Keys;
  using Factors = meta::TypeList<Factor>;
  using Landmarks = meta::TypeList<>;
  static constexpr bool kDynamicCalib = Model::kCalibDim > 0 && Model::kDynamicCalib;
  static constexpr bool kStaticCalib = Model::kCalibDim > 0 && !Model::kDynamicCalib;

  struct Params {
    Model model{};
    motion::PreintegratorParams<Model> preintegrator{};
    KeyframeVote vote{};
    MotionHold hold = MotionHold::kBackward;  // which interval a sample's rate covers
    double time_tolerance = 0.0025;         // [s] half a sample period is a good choice
    double reintegration_threshold = 1e-6;  // |Δc| that triggers a re-integration after a solve
    tree::Loss loss{};
  };

  MotionProcessor() : MotionProcessor(Params{}) {}
  explicit MotionProcessor(const Params& p)
      : params_(p), pre_(p.model, p.preintegrator), scratch_(p.model, p.preintegrator) {}

  const Params& params() const { return params_; }
  const ProcessorStats& stats() const { return stats_; }
  const Preintegrator& preintegrator() const { return pre_; }
  tree::NodeRef origin() const { return origin_frame_; }
  Duration timeTolerance() const { return Duration::fromSeconds(params_.time_tolerance); }

  // --- the Problem's hooks ------------------------------------------------------------------
  template <class Ctx>
  motion::Status process(Ctx& ctx, TimeStamp t, const Data& u) {
    if (params_.hold == MotionHold::kForward) return processHeldForward(ctx, t, u);
    return integrateSample(ctx, t, u);
  }


  template <class Ctx>
  void keyframeCreated(Ctx& ctx, tree::NodeRef frame, TimeStamp t, Duration other_tolerance) {
    const Duration tol = std::min(timeTolerance(), other_tolerance);
    if (origin_frame_.null()) {
      startAt(ctx, frame, t);
      return;
    }
    if (abs(t - pre_.origin()) <= tol) return;  // it is our origin
    if (t < pre_.origin()) {
      ++stats_.late;
      return;
    }
    // Ahead of our data — or after the origin with nothing integrated since (closing there made a
    // factor of an empty buffer, singular, so not made: 4 breaks of robot 2's chain on MRCLAM):
    // split when the data gets there.
    if (t > pre_.last() + timeTolerance() || pre_.size() == 0) {
      if (ahead_.full())
        ++stats_.late;
      else
        ahead_.push(t, frame);
      return;
    }
    ++stats_.keyframes_joined;
    closeAt(ctx, frame, t);
  }

  template <class Ctx>
  bool initialGuess(Ctx& ctx, tree::NodeRef frame, TimeStamp t) {
    State x;
    if (!state(ctx, t, x)) return false;
    auto* f = ctx.frame(frame);
    if (!f) return false;
    writeState(*f, x);
    return true;
  }

  /// x_t: in the live buffer, x_origin ⊞ Δ̄ at the last sample at or before t (the newest one for
  /// t beyond it); between two older keyframes i, j of the window, x_i ⊞ Δ̄_i(t) at the last sample
  /// at or before t, moved by the share α = (t_s − t_i)/(t_j − t_i) of the interval's misfit
  /// x_j ⊟ (x_i ⊞ Δ̄_ij) — so it meets both keyframes' estimates. False before the first keyframe,
  /// or where a keyframe of the interval left the window.
  template <class Ctx>
  bool state(const Ctx& ctx, TimeStamp t, State& out) const {
    const auto* f = origin_frame_.null() ? nullptr : ctx.frame(origin_frame_);
    if (!f) return false;
    if (t < pre_.origin()) return pastState(ctx, t, out);
    const State x_origin = readState(*f);
    if (t >= pre_.last()) {
      out = pre_.state(x_origin);
      return true;
    }
    return pre_.state(x_origin, t, out) == motion::Status::kOk;
  }

  template <class Ctx>
  void solved(Ctx& ctx) {
    if constexpr (Model::kCalibDim > 0) {
      if (origin_frame_.null()) return;
      static_cast<void>(pre_.updateCalibration(currentCalib(ctx), params_.reintegration_threshold));
    } else {
      static_cast<void>(ctx);
    }
  }


 private:
  // MotionHold::kBackward: u over (t_prev, t], the pre-integrator's own convention.
  template <class Ctx>
  motion::Status integrateSample(Ctx& ctx, TimeStamp t, const Data& u) {
    if (origin_frame_.null()) [[unlikely]] {
      const auto f = ctx.tree().frameAtOrBefore(t);
      if (!f) return refuse(motion::Status::kNotStarted);
      startAt(ctx, ctx.ref(f), ctx.tree().frame(f)->t);
    }
    if (pre_.size() == 0 && t == pre_.origin()) {  // the datum at the origin carries no motion
      ++stats_.processed;
      return motion::Status::kOk;
    }
    const motion::Status s = pre_.integrate(t, u);
    if (s == motion::Status::kGap) [[unlikely]] {
      restartAfterGap(ctx, t);
      return refuse(s);
    }
    if (s != motion::Status::kOk) return refuse(s);
    ++stats_.processed;
    ahead_.takeThrough(pre_.last(), [&](const auto& e) {
      if (ctx.tree().exists(e.value)) closeAt(ctx, e.value, e.t);
    });
    if (vote()) {
      ++stats_.keyframes_voted;
      // Never within reach of the origin: a time_tolerance longer than the buffer's span reused the
      // origin keyframe, closed nothing, and the full buffer then refused the sensor for good.
      const auto kf = ctx.createKeyframe(t, std::min(timeTolerance(), (t - pre_.origin()) / 2));
      if (kf) closeAt(ctx, ctx.ref(kf), ctx.tree().frame(kf)->t);
    }
    return motion::Status::kOk;
  }

  // MotionHold::kForward: u_k holds over (t_k, t_k+1] (a command until the next one, as MRCLAM logs
  // them): sample k integrates u_k−1 up to t_k, then u_k waits for the next stamp. A refused sample
  // (non-finite, out of order, duplicate) leaves the held one in place.
  template <class Ctx>
  motion::Status processHeldForward(Ctx& ctx, TimeStamp t, const Data& u) {
    if (!u.allFinite()) return refuse(motion::Status::kNonFinite);
    if (!held_) {
      held_ = Held{t, u};
      ++stats_.processed;
      return motion::Status::kOk;
    }
    if (t <= held_->t) return refuse(t == held_->t ? motion::Status::kDuplicate : motion::Status::kOutOfOrder);
    const motion::Status s = integrateSample(ctx, t, held_->u);
    if (s == motion::Status::kOk || s == motion::Status::kGap) held_ = Held{t, u};  // after a gap: restart here
    return s;
  }


  motion::Status refuse(motion::Status s) {
    ++stats_.refused;
    return s;
  }

  bool vote() const {
    const KeyframeVote& v = params_.vote;
    if (pre_.size() + 1 >= Capacity) return true;  // never let the buffer overflow
    if (!v.enabled) return false;
    if (v.max_time_span > 0 && pre_.duration() >= v.max_time_span) return true;
    if (v.max_buffer_length > 0 && pre_.size() >= v.max_buffer_length) return true;
    if (v.max_distance > 0 || v.max_angle > 0) {
      const auto& d = pre_.delta();
      double dist;
      if constexpr (requires { d.p(); })
        dist = d.p().norm();
      else
        dist = d.p.norm();
      if (v.max_distance > 0 && dist >= v.max_distance) return true;
      if (v.max_angle > 0 && d.R.log().norm() >= v.max_angle) return true;
    }
    return false;
  }

  template <class FrameT>
  static State readState(const FrameT& f) {
    return [&]<class... K>(meta::TypeList<K...>*) {
      return Layout::make(f.blocks.state.template get<K>().map()...);
    }(static_cast<FrameKeys*>(nullptr));
  }
  template <class FrameT>
  static void writeState(FrameT& f, const State& x) {
    [&]<class... K>(meta::TypeList<K...>*) {
      double* const blocks[] = {f.blocks.state.template get<K>().data()...};
      Layout::store(x, blocks);
    }(static_cast<FrameKeys*>(nullptr));
  }

  // The calibration the next buffer starts with: the origin capture's (dynamic) or the sensor's (static).
  template <class Ctx>
  Calib currentCalib(Ctx& ctx) {
    if constexpr (kDynamicCalib) {
      if (auto* c = ctx.capture(origin_capture_)) return c->blocks.state.template get<CalibKey>().coeffs();
      return pre_.calibration();
    } else if constexpr (kStaticCalib) {
      return ctx.sensor().blocks.state.template get<CalibKey>().coeffs();
    } else {
      return Calib();
    }
  }

  // A gap longer than max_gap ends the motion chain (a sensor that stopped and came back): the
  // buffer so far closes at a keyframe at its last sample, keyframes waiting inside the gap can no
  // longer be reached (late), and a new chain starts at a keyframe at t. The two chains are linked
  // only through the other sensors' factors; the new origin's calibration carries the old estimate
  // (with the parameters' prior sigma), so a bias is not forgotten across the gap. (A prior at the
  // predicted state with the first frame's sigmas was tried and is worse: on EuRoC the heading
  // turns by up to 1.5 rad in a 1.5 s gap, far outside such a prior.)
  template <class Ctx>
  void restartAfterGap(Ctx& ctx, TimeStamp t) {
    ++stats_.restarts;
    if (pre_.size() > 0)
      if (const auto kf = ctx.createKeyframe(pre_.last(), timeTolerance())) closeAt(ctx, ctx.ref(kf), ctx.tree().frame(kf)->t);
    stats_.late += ahead_.size();
    ahead_.clear();
    const Calib carried = currentCalib(ctx);
    if (const auto kf = ctx.createKeyframe(t, timeTolerance())) startAt(ctx, ctx.ref(kf), ctx.tree().frame(kf)->t, &carried);
  }

  // Joins keyframe `frame` at t as the new origin: its capture holds the calibration block (its
  // first value and prior from the parameters, or `carried` as value and prior mean).
  template <class Ctx>
  void startAt(Ctx& ctx, tree::NodeRef frame, TimeStamp t, const Calib* carried = nullptr) {
    auto& tree = ctx.tree();
    const auto cap = ctx.addCaptureFromParams(ctx.frameHandle(frame), t);  // first value, fixed, prior
    if (!cap) return;
    Calib c = Calib();
    if constexpr (kDynamicCalib) {
      auto& block = tree.capture(cap)->blocks.state.template get<CalibKey>();
      if (carried) {
        using G = typename std::remove_reference_t<decltype(block)>::Group;
        block.setValue(G(*carried));
        if (block.prior()) static_cast<void>(block.setPrior(block.value(), block.prior()->covariance));
      }
      c = block.coeffs();
    } else if constexpr (kStaticCalib) {
      c = currentCalib(ctx);
    }
    origin_frame_ = frame;
    origin_capture_ = ctx.ref(cap);
    pre_.reset(t, c);
  }

  // A closed interval's samples (stamp, Δ̄ from its origin), for state(t) inside the window.
  struct PastInterval {
    tree::NodeRef from, to;
    TimeStamp t_from, t_to;
    std::vector<std::pair<TimeStamp, typename Model::Delta>> samples;
    typename Model::Delta delta;  // Δ̄ over the whole interval
    double duration = 0;          // [s] of the buffer (its last sample may be within tolerance of t_to)
  };

  template <class Ctx>
  void remember(Ctx& ctx, tree::NodeRef frame, TimeStamp t, const Preintegrator& buffer) {
    std::erase_if(past_, [&](const PastInterval& p) { return !ctx.tree().exists(p.from) || !ctx.tree().exists(p.to); });
    PastInterval p{origin_frame_, frame, buffer.origin(), t, {}, buffer.delta(), buffer.duration()};
    p.samples.reserve(buffer.size());
    for (std::size_t k = 0; k < buffer.size(); ++k) p.samples.emplace_back(buffer.sampleTime(k), buffer.sampleDelta(k));
    past_.push_back(std::move(p));
  }

  template <class Ctx>
  bool pastState(const Ctx& ctx, TimeStamp t, State& out) const {
    const auto it = std::upper_bound(past_.begin(), past_.end(), t, [](TimeStamp a, const PastInterval& p) { return a < p.t_to; });
    if (it == past_.end() || t < it->t_from) return false;
    const auto* fi = ctx.frame(it->from);
    const auto* fj = ctx.frame(it->to);
    if (!fi || !fj) return false;
    const State x_i = readState(*fi), x_j = readState(*fj);
    const double T = it->duration;  // the motion factor's: x_j ≈ x_i ⊞ Δ̄ over the buffer's span
    const auto s = std::upper_bound(it->samples.begin(), it->samples.end(), t,
                                    [](TimeStamp a, const auto& e) { return a < e.first; });
    const TimeStamp t_s = s == it->samples.begin() ? it->t_from : std::prev(s)->first;
    const typename Model::Delta D = s == it->samples.begin() ? Model::Delta::identity() : std::prev(s)->second;
    const double alpha = T > 0 ? (t_s - it->t_from).seconds() / T : 0.0;
    const auto misfit = x_j.minus(params_.model.plus(x_i, it->delta, T));
    out = params_.model.plus(x_i, D, (t_s - it->t_from).seconds()).plus(alpha * misfit);
    return true;
  }

  // Ends the buffer at keyframe `frame` (t): split inside the buffer, else the whole buffer.
  template <class Ctx>
  void closeAt(Ctx& ctx, tree::NodeRef frame, TimeStamp t) {
    if (frame == origin_frame_) return;
    if (t <= pre_.origin()) {
      ++stats_.late;
      return;
    }
    const bool whole = t + timeTolerance() >= pre_.last();
    if (whole) {
      remember(ctx, frame, t, pre_);
      emit(ctx, frame, t, pre_.result());
      pre_.reset(pre_.last(), pre_.calibration());
    } else {
      if (pre_.split(t, scratch_) != motion::Status::kOk) {
        ++stats_.late;
        return;
      }
      ++stats_.splits;
      remember(ctx, frame, t, scratch_);
      // The split shares the sample spanning t: x_origin ⊞ Δ(first part) is a better guess at t
      // than the state at the sample before it, and the new keyframe is not in the solver yet.
      if (auto* f = ctx.frame(frame); f && ctx.frameHandle(frame) == ctx.tree().lastFrame())
        if (const auto* o = ctx.frame(origin_frame_)) writeState(*f, scratch_.state(readState(*o)));
      emit(ctx, frame, t, scratch_.result());
    }
  }

  template <class Ctx>
  void emit(Ctx& ctx, tree::NodeRef frame, TimeStamp t, const motion::PreintegratedMotion<Model>& m) {
    auto& tree = ctx.tree();
    const auto cap = ctx.addCapture(ctx.frameHandle(frame), t);
    if (!cap) return;
    auto* c = tree.capture(cap);
    if constexpr (kDynamicCalib) {
      auto& block = c->blocks.state.template get<CalibKey>();
      block.setValue(typename std::remove_reference_t<decltype(block)>::Group(m.calib));
      constexpr std::size_t k = meta::IndexOf<CalibKey, typename Ctx::DynamicKeys>;
      block.setFixed(ctx.sensorParams().dynamic_params[k].fixed);
    }
    c->motion.buffer_size = pre_.size();
    c->motion.delta = m.delta.minus(Model::Delta::identity());
    c->motion.calib = m.calib;
    const tree::NodeRef cap_ref = ctx.ref(cap);
    const auto feat = tree.addFeature(cap_ref, m.delta.minus(Model::Delta::identity()), m.covariance);
    const motion::MotionFactor<Model> mf(params_.model, m);
    if (!mf.valid()) {
      ++stats_.invalid_factors;
    } else {
      if (!ctx.addFactor(feat, Factor(mf),
                         {.frames = {ctx.frameHandle(origin_frame_), ctx.frameHandle(frame)}, .captures = {origin_capture_, cap_ref}},
                         params_.loss))
        ++stats_.invalid_factors;
    }
    origin_frame_ = frame;
    origin_capture_ = cap_ref;
  }

  Params params_;
  Preintegrator pre_;
  Preintegrator scratch_;  // the first half of a split (a member: buffers are large)
  tree::NodeRef origin_frame_;
  tree::NodeRef origin_capture_;
  JoinQueue<tree::NodeRef, 8> ahead_;  // keyframes ahead of our data: closed when the data reaches them
  struct Held {
    TimeStamp t;
    Data u;
  };
  std::optional<Held> held_;  // MotionHold::kForward: the sample whose interval is still open
  std::deque<PastInterval> past_;  // the window's closed intervals, oldest first (state(t))
  ProcessorStats stats_;
};

}  // namespace wolfpack
