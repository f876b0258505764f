// wolfpack/problem/processor.hpp — the processor contract in one place: what a processor must
// declare, the optional hooks with their exact signatures, and what every processor counts.
//
// What: a processor (one entry of Sensor<"name", SensorPolicy, Processors...>) provides
//   static constexpr meta::FixedString kName;            its JSON name
//   using FrameKeys, Factors, Landmarks;                 meta::TypeLists (composition.hpp checks them)
//   struct Params; explicit P(const Params&);
//   template <class Ctx> motion::Status process(Ctx&, TimeStamp, const Data&...);
// and may provide these hooks, which the Problem calls when they exist:
//   template <class Ctx> void keyframeCreated(Ctx&, tree::NodeRef frame, TimeStamp t, Duration other_tolerance);
//   template <class Ctx> bool initialGuess(Ctx&, tree::NodeRef frame, TimeStamp t);
//   template <class Ctx> void solved(Ctx&);
// A member with a hook's name but another signature would never be called: CheckHooks<P, Ctx>
// (asserted by the Problem for each processor) makes that a compile error that prints the
// signature. Processors count what they did in ProcessorStats; KeyframeVote is the shared
// keyframe-vote parameter block.
// What a processor sees, Ctx (Problem::Context, problem.hpp): ctx.tree(); ctx.createKeyframe(t, tol);
// its own sensor's part without `typename`/`.template`: ctx.addCapture(kf, t),
// ctx.addCaptureFromParams(kf, t) (its dynamic blocks set from the sensor's dynamic parameters),
// ctx.addFactor(feat, f, links, loss), ctx.sensor(), ctx.capture(ref), ctx.frame(ref),
// ctx.frameHandle(ref), ctx.ref(handle), Ctx::DynamicKeys / Ctx::StaticKeys. Data that wait for a
// keyframe (or keyframes for data) wait in a JoinQueue (join_queue.hpp).
// A factor on this capture's blocks (CaptureBlock<K, I>) needs the capture in links.captures[I];
// addFactor returns null when a place cannot be resolved: count it in ProcessorStats::invalid_factors.
//
// Minimal use (a processor that joins other processors' keyframes):
//   struct MyProcessor {
//     …
//     template <class Ctx>
//     void keyframeCreated(Ctx& ctx, tree::NodeRef frame, TimeStamp t, Duration other_tolerance) {
//       waiting_.takeNear(t, std::min(tolerance_, other_tolerance), [&](const auto& e) {
//         const auto cap = ctx.addCapture(ctx.frameHandle(frame), e.t);
//         …
//       });
//     }
//   };
//
// WARNING
//  * A final processor class cannot be probed for misnamed hooks (the probe derives from it): its
//    hooks are still called when they match, but a mismatch is not diagnosed.
#pragma once

#include <wolfpack/state/time_stamp.hpp>
#include <wolfpack/tree/nodes.hpp>

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace wolfpack {

/// A policy's per-datum check (every processor's): vector(x) and covariance(x) are fixed-size Eigen
/// values whose finiteness is tested without allocating.
template <class P, class X>
concept ChecksDatum = requires(const X& x) {
  { P::vector(x).allFinite() } -> std::convertible_to<bool>;
  { P::covariance(x).allFinite() } -> std::convertible_to<bool>;
};

/// When a processor asks for a keyframe (each 0 = that criterion off).
/// Which interval a motion sample's rate covers (MotionProcessor::Params::hold).
enum class MotionHold : std::uint8_t {
  kBackward,  // u_k over (t_k−1, t_k]: a measured rate (IMU, wheel encoders' mean over the step)
  kForward,   // u_k over (t_k, t_k+1]: a command held until the next (MRCLAM's odometry)
};

struct KeyframeVote {
  bool enabled = true;
  double max_time_span = 1.0;         // [s] buffer duration
  std::size_t max_buffer_length = 0;  // samples
  double max_distance = 0.0;          // [m] translation of the delta
  double max_angle = 0.0;             // [rad] rotation of the delta
};

/// What a processor counts (reported by examples and tests).
struct ProcessorStats {
  std::size_t processed = 0;          // data accepted
  std::size_t refused = 0;            // data refused (status != kOk)
  std::size_t keyframes_voted = 0;    // keyframes this processor asked for
  std::size_t keyframes_joined = 0;   // others' keyframes this processor joined
  std::size_t splits = 0;             // buffers split at another processor's keyframe
  std::size_t late = 0;               // data or keyframes too old to be joined
  std::size_t invalid_factors = 0;    // factors not made (e.g. singular covariance)
  std::size_t restarts = 0;           // motion chains restarted after a gap longer than max_gap
};

namespace detail {

template <class P, class Ctx>
concept HasKeyframeHook = requires(P& p, Ctx& ctx, tree::NodeRef f, TimeStamp t, Duration d) {
  { p.keyframeCreated(ctx, f, t, d) } -> std::same_as<void>;
};
template <class P, class Ctx>
concept HasGuessHook = requires(P& p, Ctx& ctx, tree::NodeRef f, TimeStamp t) {
  { p.initialGuess(ctx, f, t) } -> std::same_as<bool>;
};
template <class P, class Ctx>
concept HasSolvedHook = requires(P& p, Ctx& ctx) {
  { p.solved(ctx) } -> std::same_as<void>;
};

// Whether P has any member of a hook's name (a template, an overload set, a data member): a class
// deriving from P and from one that has the name makes the name ambiguous exactly when P has it.
struct HookNames {
  void keyframeCreated();
  void initialGuess();
  void solved();
};
template <class P>
struct HookProbe : P, HookNames {};
template <class P>
concept Probeable = std::is_class_v<P> && !std::is_final_v<P>;
template <class P>
concept NamesKeyframeHook = Probeable<P> && !requires { &HookProbe<P>::keyframeCreated; };
template <class P>
concept NamesGuessHook = Probeable<P> && !requires { &HookProbe<P>::initialGuess; };
template <class P>
concept NamesSolvedHook = Probeable<P> && !requires { &HookProbe<P>::solved; };

/// A hook that is declared but does not match its signature is an error, not silence.
template <class P, class Ctx>
struct CheckHooks {
  static_assert(!NamesKeyframeHook<P> || HasKeyframeHook<P, Ctx>,
                "wolfpack processor hook: keyframeCreated must be `template <class Ctx> void keyframeCreated(Ctx& ctx, "
                "tree::NodeRef frame, TimeStamp t, Duration other_tolerance)`; as declared it would never be called");
  static_assert(!NamesGuessHook<P> || HasGuessHook<P, Ctx>,
                "wolfpack processor hook: initialGuess must be `template <class Ctx> bool initialGuess(Ctx& ctx, "
                "tree::NodeRef frame, TimeStamp t)`; as declared it would never be called");
  static_assert(!NamesSolvedHook<P> || HasSolvedHook<P, Ctx>,
                "wolfpack processor hook: solved must be `template <class Ctx> void solved(Ctx& ctx)`; as declared it "
                "would never be called");
  static constexpr bool value = true;
};

}  // namespace detail
}  // namespace wolfpack
