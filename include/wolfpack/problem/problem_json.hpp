// wolfpack/problem/problem_json.hpp — the parameters of a Problem type from JSON: the structure is
// the type, the file carries only parameters.
//
// What: readProblemParams<ProblemT>(reader) fills ProblemT::Params (problem_params.hpp) from a JSON
// document, and loadProblemParams<ProblemT>(path) loads a file, reads it and calls finish(). Every
// name comes from the type — sensor S::kName, processor P::kName, state key K::kName, landmark
// L::kName — and every value is read through params::Reader, so that finish() rejects any key that
// nothing read (a sensor or processor the type does not have, a misspelled key) with a did-you-mean.
// The schema; a value not marked required keeps the default of its struct:
//
//   {
//     "first_frame": {                                   required
//       "mode": "factor" | "fix" | "initial_guess",      required (PriorMode)
//       "state": {"<frame key>": <block>, …}             optional, every key optional
//     },
//     "sensors": {                                       required
//       "<sensor>": {                                    required: every sensor of the type
//         "parameters": {"<static or dynamic key>": <block>, …},    optional, every key optional
//         "processors": {"<processor>": <processor>, …}             required: every processor of it
//       }, …
//     },
//     "tree_manager": <manager>,   only when the manager has parameters (not KeepAll)
//     "solver": <backend>,         only when the back-end has parameters (not NoBackend)
//     "map": [{"type": "<landmark>", "id": 3, "state": {"<key>": <block>, …}}, …],   optional;
//                                  "id" required when the landmark type has one; every key of
//                                  the landmark required under "state", with a "value"
//     "prune_empty_parents": false
//   }
//   <block>   {"value": […], "sigma": […], "fixed": false}   (BlockInit) value: the ambient or the
//             tangent size of the key's group in the Problem's Space (SO2: (cos, sin) or an angle);
//             sigma: the tangent size, every element a standard deviation in [1e-150, 1e150] (it sets a prior)
//   <loss>    {"type": "none" | "huber" | "cauchy" | "soft_l1" | "arctan" | "tukey", "scale": 1.0}
//   <vote>    {"enabled", "max_time_span", "max_buffer_length", "max_distance", "max_angle"}
//   <processor>, by the core template it is:
//     MotionProcessor    {"model": <model>, "preintegrator": {"max_gap": [s]}, "vote": <vote>,
//                         "hold": "backward" | "forward", "time_tolerance", "reintegration_threshold", "loss": <loss>}
//       <model>  Odom2d, Odom3d  {"k_disp_to_disp", "k_disp_to_rot", "k_rot_to_rot", "min_disp_var", "min_rot_var"}
//                Odom2dWithCovariance, Odom3dWithCovariance  {} (each sample carries its covariance)
//                Odom2dTwist     {"lin_noise", "ang_noise", "min_var_rate"}
//                DiffDrive       {"k_wheel_var", "min_wheel_var", "min_var_rate"}
//                Imu             {"acc_noise", "gyro_noise", "acc_drift", "gyro_drift", "acc_range", "gyro_range", "gravity": [3],
//                                 "R_b_s": [[3], [3], [3]]}
//     AbsoluteProcessor  {"time_tolerance", "vote": <vote>, "loss": <loss>, "max_lead", "max_norm"}
//     LandmarkTracker    {"time_tolerance", "keyframes": "join" | "own", "min_tracked", "max_time_span", "loss": <loss>}
//     FeatureTracker     {"time_tolerance", "min_tracks", "max_time_span", "max_new_features", "loss": <loss>}
//     LoopCloser         {"time_tolerance", "min_keyframes_apart", "min_similarity", "max_distance",
//                         "loss": <loss>}
//   <manager> SlidingWindow  {"window", "oldest": "fix" | "prior" | "marginalize", "prior_sigma", "remove_orphan_landmarks"}
//             DualRateWindow the same and {"recent", "rate"}
//   <backend> CeresBackend   its own reader, solver/ceres/backend_params_json.hpp (keys listed there);
//             EigenBackend   solver/eigen/eigen_backend_json.hpp
// The rules (units, ranges) are those written next to each field in its struct; docs/json.md has a
// whole file.
//
// Minimal use:
//   #include <wolfpack/problem/problem_json.hpp>
//   Estimator est(loadProblemParams<Estimator>(json_file));   // throws params::Error
//   // or, from text:  params::Reader root = params::Reader::fromText(text);
//   //                  auto p = readProblemParams<Estimator>(root);  root.finish();
//
// Invariants: only JSON-facing code lives here (the layer rule: params/ and `*_json.hpp` headers
// may include nlohmann-json; this one needs only params/reader.hpp, whose walk of the document is
// compiled in wolfpack::json). Each reader is a `readParams(params::Reader&, X&)` in X's namespace,
// found by ADL, so that `Reader::required<X>` / `optional` read X anywhere; enums are read by
// `params::Decoder` through `params::EnumNames<E>`. A value's size is checked when it is read, so a
// Params read here never makes BlockInit::applyTo() refuse.
//
// WARNING
//  * Call finish() (loadProblemParams does): without it a misspelled key is silently ignored.
//  * A missing required key is reported before unknown keys: a sensor renamed from "odom" to
//    "odmo" is first "/sensors/odom: required key is missing".
//  * The processor readers match the *shape* of the core templates' Params (MotionProcessor,
//    AbsoluteProcessor, LandmarkTracker): a plugin processor with Params of its own writes its
//    `readParams` in its own `*_json.hpp` (a non-template overload wins over these templates).
//  * The back-end's parameters are read by the back-end's own reader, which the TU includes: for
//    CeresBackend <wolfpack/solver/ceres/backend_params_json.hpp> (a compile error says so).
#pragma once

#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/motion/models/diffdrive.hpp>
#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/motion/models/odom2d.hpp>
#include <wolfpack/motion/models/odom3d.hpp>
#include <wolfpack/motion/models/odometry_noise.hpp>
#include <wolfpack/motion/models/reported_covariance.hpp>
#include <wolfpack/motion/preintegrator.hpp>
#include <wolfpack/params/error.hpp>
#include <wolfpack/params/reader.hpp>
#include <wolfpack/params/rules.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/problem/problem_params.hpp>
#include <wolfpack/problem/processors/absolute_processor.hpp>
#include <wolfpack/problem/processors/feature_tracker.hpp>
#include <wolfpack/problem/processors/landmark_tracker.hpp>
#include <wolfpack/problem/processors/loop_closer.hpp>
#include <wolfpack/problem/processors/motion_processor.hpp>
#include <wolfpack/problem/tree_manager.hpp>
#include <wolfpack/state/state_key.hpp>
#include <wolfpack/state/time_stamp.hpp>
#include <wolfpack/tree/nodes.hpp>

#include <Eigen/Core>

#include <array>
#include <concepts>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

// --- enums: a JSON string each ---------------------------------------------------------------------
namespace wolfpack::params {

/// EnumNames<E>: `static constexpr std::array<std::pair<std::string_view, E>, N> kNames`, the JSON
/// string of each value of E; with it, Reader reads E from one of those strings (else a range error
/// listing them).
template <class E>
struct EnumNames;

namespace detail {
template <class E>
concept NamedEnum = std::is_enum_v<E> && requires { EnumNames<E>::kNames; };
}  // namespace detail

template <class E>
struct Decoder<E, std::enable_if_t<detail::NamedEnum<E>>> {
  static E decode(const Reader& node) {
    OneOf<std::string> names;
    for (const auto& entry : EnumNames<E>::kNames) names.allowed.emplace_back(entry.first);
    const std::string text = node.as<std::string>(names);
    for (const auto& entry : EnumNames<E>::kNames)
      if (entry.first == text) return entry.second;
    return EnumNames<E>::kNames[0].second;  // not reached: the oneOf rule holds
  }
};

template <>
struct EnumNames<PriorMode> {
  static constexpr std::array<std::pair<std::string_view, PriorMode>, 3> kNames{
      {{"factor", PriorMode::kFactor}, {"fix", PriorMode::kFix}, {"initial_guess", PriorMode::kInitialGuess}}};
};
template <>
struct EnumNames<OldestPolicy> {
  static constexpr std::array<std::pair<std::string_view, OldestPolicy>, 3> kNames{
      {{"fix", OldestPolicy::kFix}, {"prior", OldestPolicy::kPrior}, {"marginalize", OldestPolicy::kMarginalize}}};
};
template <>
struct EnumNames<TrackerKeyframes> {
  static constexpr std::array<std::pair<std::string_view, TrackerKeyframes>, 2> kNames{
      {{"join", TrackerKeyframes::kJoin}, {"own", TrackerKeyframes::kOwn}}};
};
template <>
struct EnumNames<MotionHold> {
  static constexpr std::array<std::pair<std::string_view, MotionHold>, 2> kNames{
      {{"backward", MotionHold::kBackward}, {"forward", MotionHold::kForward}}};
};
template <>
struct EnumNames<tree::Loss::Kind> {
  using K = tree::Loss::Kind;
  static constexpr std::array<std::pair<std::string_view, K>, 6> kNames{{{"none", K::kNone},
                                                                          {"huber", K::kHuber},
                                                                          {"cauchy", K::kCauchy},
                                                                          {"soft_l1", K::kSoftLOne},
                                                                          {"arctan", K::kArctan},
                                                                          {"tukey", K::kTukey}}};
};

}  // namespace wolfpack::params

// --- machinery shared by the readers --------------------------------------------------------------
namespace wolfpack::detail::json {

// True when `key` is present; asks for it either way, so that finish() can suggest it for a typo.
inline bool present(const params::Reader& r, std::string_view key) { return r.ask(key); }

// The array under `key` as a vector (rules on each element), or nothing when absent.
template <class... Rules>
std::optional<Eigen::VectorXd> optionalVector(const params::Reader& r, std::string_view key, const Rules&... rules) {
  if (!present(r, key)) return std::nullopt;
  const std::vector<double> v = r.required<std::vector<double>>(key, rules...);
  return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
}

inline std::string keyPath(const params::Reader& r, std::string_view key) {
  return r.path() + "/" + params::detail::escapePointerToken(key);
}

// A type error when `v` (under `key`) has neither the tangent nor the ambient size.
inline void checkSize(const params::Reader& r, std::string_view key, const Eigen::VectorXd& v, int tangent, int ambient) {
  if (v.size() == tangent || v.size() == ambient) return;
  const std::string rule = tangent == ambient ? "must have " + std::to_string(tangent) + " elements"
                                              : "must have " + std::to_string(tangent) + " (tangent) or " +
                                                    std::to_string(ambient) + " (ambient) elements";
  throw params::Error(params::ErrorKind::Type, keyPath(r, key), rule, std::to_string(v.size()));
}

// The block under `block` (an object reader), its sizes checked against group G.
template <class G>
BlockInit readBlock(const params::Reader& block) {
  BlockInit init = block.as<BlockInit>();
  if (init.value) {
    checkSize(block, "value", *init.value, G::kTangentDim, G::kAmbientDim);
    // Ambient coefficients are normalized by G's constructor: a zero rotation part (SE2 (1, 0, 0, 0)
    // passed a whole-vector check) or one whose squared norm overflows ([1e300, 1e300] became
    // (0, 0)) is no element. Checked on the element's coefficients: X⁻¹X must be the identity's
    // (Eigen leaves a zero vector as it is when normalizing, and log() of it reads as identity).
    if constexpr (G::kAmbientDim != G::kTangentDim) {
      if (init.value->size() == G::kAmbientDim) {
        const G X{typename G::Coeffs(*init.value)};
        if (!X.coeffs().allFinite() ||
            !((X.inverse().compose(X).coeffs() - G::identity().coeffs()).norm() < 1e-9))
          block.at("value").failRange(
              "must have a nonzero rotation part of finite norm (ambient coefficients are normalized)");
      }
    }
  }
  if (init.sigma) checkSize(block, "sigma", *init.sigma, G::kTangentDim, G::kTangentDim);
  return init;
}

// out[i] = the block of the i-th key of Keys under `state`, by K::kName. Optional keys keep out[i];
// required ones (a map landmark's) must be there, with a value.
enum class KeyNeed : bool { kOptional, kRequiredWithValue };
template <class Space, class Keys, class Out>
void readKeyBlocks(const params::Reader& state, Out& out, KeyNeed need) {
  static_assert(meta::NamesUnique<Keys>, "wolfpack::readProblemParams<ProblemT>: two keys of one node have the same kName");
  std::size_t i = 0;
  meta::forEach<Keys>([&](auto t) {
    using K = typename decltype(t)::type;
    if (need == KeyNeed::kRequiredWithValue) {
      const params::Reader block = state.child(K::kName);
      block.require("value");  // the Reader's own "missing" message
      out[i] = readBlock<KeyGroup<K, Space>>(block);
    } else if (const std::optional<params::Reader> block = state.optionalChild(K::kName)) {
      out[i] = readBlock<KeyGroup<K, Space>>(*block);
    }
    ++i;
  });
}

// A model built from its noise (or IMU) parameters, read over the model's current ones.
template <class Model, class Noise>
void readModel(params::Reader& r, Model& model, Noise noise) {
  readParams(r, noise);
  model = Model(noise);
}

// Members every core processor's Params has.
template <class P>
void readTimingAndLoss(params::Reader& r, P& p) {
  p.time_tolerance = r.optional("time_tolerance", p.time_tolerance, params::nonNegative());
  p.loss = r.optional("loss", p.loss);
}

// Members SlidingWindow and DualRateWindow share.
template <class P>
void readWindow(params::Reader& r, P& p) {
  p.window = r.optional("window", p.window, params::rule("must be >= 2", [](std::size_t n) { return n >= 2; }));
  p.oldest = r.optional("oldest", p.oldest);
  if (const char* why = windowProblem(p.window, p.oldest))
    throw params::Error(params::ErrorKind::Range, r.path() + "/window", why, std::to_string(p.window));
  p.prior_sigma = r.optional("prior_sigma", p.prior_sigma, params::standardDeviation());
  p.remove_orphan_landmarks = r.optional("remove_orphan_landmarks", p.remove_orphan_landmarks);
}

// The shapes of the core processors' Params (see WARNING).
template <class T>
concept MotionParamsShape = requires(T& p) {
  p.model;
  p.preintegrator;
  p.reintegration_threshold;
  p.time_tolerance;
} && std::same_as<decltype(T::vote), KeyframeVote> && std::same_as<decltype(T::loss), tree::Loss>;
template <class T>
concept AbsoluteParamsShape = requires(T& p) { p.time_tolerance; } && !requires(T& p) { p.model; } &&
                              std::same_as<decltype(T::vote), KeyframeVote> &&
                              std::same_as<decltype(T::loss), tree::Loss>;
template <class T>
concept TrackerParamsShape = requires(T& p) {
  p.time_tolerance;
  p.min_tracked;
  p.max_time_span;
} && std::same_as<decltype(T::loss), tree::Loss>;

// The index in the Problem's processor tuple of sensor S's first processor.
template <class C, std::size_t S>
constexpr std::size_t firstProcessor() {
  std::size_t n = 0;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((n += meta::Size<typename meta::At<I, typename C::Sensors>::ProcessorList>), ...);
  }(std::make_index_sequence<S>{});
  return n;
}

template <class C, std::size_t S, class Params>
void readSensor(const params::Reader& sensors, Params& p) {
  using Entry = meta::At<S, typename C::Sensors>;
  using Space = typename C::SpaceType;
  using StaticKeys = typename Entry::Policy::StaticKeys;
  using DynamicKeys = typename Entry::Policy::DynamicKeys;
  using Procs = typename Entry::ProcessorList;
  static_assert(meta::NamesUnique<meta::Concat<StaticKeys, DynamicKeys>>,
                "wolfpack::readProblemParams<ProblemT>: a sensor has a static and a dynamic key of the same kName; "
                "JSON names them by kName under \"parameters\"");
  static_assert(meta::NamesUnique<Procs>,
                "wolfpack::readProblemParams<ProblemT>: two processors of one sensor have the same kName; "
                "JSON names them by kName under \"processors\"");
  const params::Reader sensor = sensors.child(Entry::kName);
  if (const std::optional<params::Reader> parameters = sensor.optionalChild("parameters")) {
    readKeyBlocks<Space, StaticKeys>(*parameters, std::get<S>(p.sensors).static_params, KeyNeed::kOptional);
    readKeyBlocks<Space, DynamicKeys>(*parameters, std::get<S>(p.sensors).dynamic_params, KeyNeed::kOptional);
  }
  if constexpr (meta::Size<Procs> > 0) {
    const params::Reader processors = sensor.child("processors");
    constexpr std::size_t first = firstProcessor<C, S>();
    [&]<std::size_t... k>(std::index_sequence<k...>) {
      ((std::get<first + k>(p.processors) =
            processors.template required<typename meta::At<k, Procs>::Params>(meta::At<k, Procs>::kName)),
       ...);
    }(std::make_index_sequence<meta::Size<Procs>>{});
  }
}

template <class C>
InitialLandmark readLandmark(const params::Reader& r) {
  using Kinds = typename C::LandmarkKinds;
  static_assert(meta::NamesUnique<Kinds>,
                "wolfpack::readProblemParams<ProblemT>: two landmark kinds have the same kName; JSON names them by "
                "kName in \"map\"");
  params::OneOf<std::string> kinds;
  meta::forEach<Kinds>([&](auto t) { kinds.allowed.emplace_back(decltype(t)::type::kName.view()); });
  InitialLandmark lm;
  lm.kind = r.required<std::string>("type", kinds);
  meta::withIndex<meta::Size<Kinds>>(wolfpack::detail::indexOfName<Kinds>(lm.kind), [&](auto k) {
    using L = meta::At<decltype(k)::value, Kinds>;
    if constexpr (requires(L l) { l.id = lm.id; }) lm.id = r.required<int>("id");
    lm.blocks.resize(meta::Size<typename L::Keys>);
    readKeyBlocks<typename C::SpaceType, typename L::Keys>(r.child("state"), lm.blocks, KeyNeed::kRequiredWithValue);
  });
  return lm;
}

}  // namespace wolfpack::detail::json

// --- readers, each in the namespace of what it reads ----------------------------------------------
namespace wolfpack::tree {

inline void readParams(params::Reader& r, Loss& loss) {
  loss.kind = r.required<Loss::Kind>("type");
  loss.scale = r.optional("scale", loss.scale, params::positive());
}

}  // namespace wolfpack::tree

namespace wolfpack::motion {

template <class S>
void readParams(params::Reader& r, OdometryNoise<S>& n) {
  n.k_disp_to_disp = r.optional("k_disp_to_disp", n.k_disp_to_disp, params::nonNegative());
  n.k_disp_to_rot = r.optional("k_disp_to_rot", n.k_disp_to_rot, params::nonNegative());
  n.k_rot_to_rot = r.optional("k_rot_to_rot", n.k_rot_to_rot, params::nonNegative());
  n.min_disp_var = r.optional("min_disp_var", n.min_disp_var, params::positive());
  n.min_rot_var = r.optional("min_rot_var", n.min_rot_var, params::positive());
}
template <class S>
void readParams(params::Reader& r, TwistNoise<S>& n) {
  n.lin_noise = r.optional("lin_noise", n.lin_noise, params::positive());
  n.ang_noise = r.optional("ang_noise", n.ang_noise, params::positive());
  n.min_var_rate = r.optional("min_var_rate", n.min_var_rate, params::positive());
}
template <class S>
void readParams(params::Reader& r, WheelNoise<S>& n) {
  n.k_wheel_var = r.optional("k_wheel_var", n.k_wheel_var, params::nonNegative());
  n.min_wheel_var = r.optional("min_wheel_var", n.min_wheel_var, params::positive());
  n.min_var_rate = r.optional("min_var_rate", n.min_var_rate, params::positive());
}
template <class S>
void readParams(params::Reader& r, ImuParams<S>& p) {
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  p.acc_noise = r.optional("acc_noise", p.acc_noise, params::standardDeviation());  // densities: σ²/dt must not underflow
  p.gyro_noise = r.optional("gyro_noise", p.gyro_noise, params::standardDeviation());
  p.acc_drift = r.optional("acc_drift", p.acc_drift, params::nonNegative());
  p.gyro_drift = r.optional("gyro_drift", p.gyro_drift, params::nonNegative());
  p.gravity = r.optional("gravity", p.gravity);
  p.R_b_s = r.optional("R_b_s", p.R_b_s,
                       params::rule(std::string("must be a rotation matrix (") + lie::kRotationMatrixRule + ")",
                                    [](const Mat3& R) { return lie::isRotationMatrix(R); }));
  p.acc_range = r.optional("acc_range", p.acc_range, params::positive());
  p.gyro_range = r.optional("gyro_range", p.gyro_range, params::positive());
}

template <class S>
void readParams(params::Reader& r, Odom2d<S>& m) {
  ::wolfpack::detail::json::readModel(r, m, m.noise());
}
template <class S>
void readParams(params::Reader& r, Odom2dTwist<S>& m) {
  ::wolfpack::detail::json::readModel(r, m, m.noise());
}
template <class S>
void readParams(params::Reader& r, Odom3d<S>& m) {
  ::wolfpack::detail::json::readModel(r, m, m.noise());
}
/// Nothing to tune: each sample carries its covariance ({} only; any key is an unknown key).
template <class Base>
void readParams(params::Reader&, ReportedCovariance<Base>&) {}
template <class S>
void readParams(params::Reader& r, DiffDrive<S>& m) {
  ::wolfpack::detail::json::readModel(r, m, m.noise());
}
template <class S>
void readParams(params::Reader& r, Imu<S>& m) {
  ::wolfpack::detail::json::readModel(r, m, m.params());
}

template <class Model>
void readParams(params::Reader& r, PreintegratorParams<Model>& p) {
  p.max_gap = Duration::fromSeconds(r.optional("max_gap", p.max_gap.seconds(), params::positive()));
}

}  // namespace wolfpack::motion

namespace wolfpack {

inline void readParams(params::Reader& r, BlockInit& b) {
  if (auto value = detail::json::optionalVector(r, "value")) b.value = std::move(value);
  if (auto sigma = detail::json::optionalVector(r, "sigma", params::standardDeviation())) b.sigma = std::move(sigma);
  b.fixed = r.optional("fixed", b.fixed);
}

inline void readParams(params::Reader& r, KeyframeVote& v) {
  v.enabled = r.optional("enabled", v.enabled);
  v.max_time_span = r.optional("max_time_span", v.max_time_span, params::nonNegative());
  v.max_buffer_length = r.optional("max_buffer_length", v.max_buffer_length);
  v.max_distance = r.optional("max_distance", v.max_distance, params::nonNegative());
  v.max_angle = r.optional("max_angle", v.max_angle, params::nonNegative());
}

/// MotionProcessor<…>::Params.
template <detail::json::MotionParamsShape P>
void readParams(params::Reader& r, P& p) {
  p.model = r.optional("model", p.model);
  p.preintegrator = r.optional("preintegrator", p.preintegrator);
  p.vote = r.optional("vote", p.vote);
  p.hold = r.optional("hold", p.hold);
  detail::json::readTimingAndLoss(r, p);
  // A tolerance is a fraction of a sample step; one as long as max_gap (the longest step) reaches
  // across the buffer: another sensor's keyframe anywhere in it closed the whole buffer there.
  if (Duration::fromSeconds(p.time_tolerance) >= p.preintegrator.max_gap) {
    const std::string rule = "must be < preintegrator.max_gap (" + std::to_string(p.preintegrator.max_gap.seconds()) +
                             " s, the longest sample step)";
    if (r.has("time_tolerance")) r.at("time_tolerance").failRange(rule);
    throw params::Error(params::ErrorKind::Range, r.path() + "/time_tolerance", rule,
                        params::detail::jsonText(p.time_tolerance));
  }
  p.reintegration_threshold = r.optional("reintegration_threshold", p.reintegration_threshold, params::nonNegative());
}
/// AbsoluteProcessor<…>::Params.
template <detail::json::AbsoluteParamsShape P>
void readParams(params::Reader& r, P& p) {
  p.vote = r.optional("vote", p.vote);
  detail::json::readTimingAndLoss(r, p);
  if constexpr (requires { p.max_lead; }) p.max_lead = r.optional("max_lead", p.max_lead, params::nonNegative());
  if constexpr (requires { p.max_norm; }) p.max_norm = r.optional("max_norm", p.max_norm, params::nonNegative());
}
/// LandmarkTracker<…>::Params.
template <detail::json::TrackerParamsShape P>
void readParams(params::Reader& r, P& p) {
  if constexpr (requires { p.keyframes; }) p.keyframes = r.optional("keyframes", p.keyframes);
  p.min_tracked = r.optional("min_tracked", p.min_tracked);
  p.max_time_span = r.optional("max_time_span", p.max_time_span, params::nonNegative());
  detail::json::readTimingAndLoss(r, p);
}

/// FeatureTracker<…>::Params.
inline void readParams(params::Reader& r, FeatureTrackerParams& p) {
  p.min_tracks = r.optional("min_tracks", p.min_tracks);
  p.max_time_span = r.optional("max_time_span", p.max_time_span, params::nonNegative());
  p.max_new_features = r.optional("max_new_features", p.max_new_features);
  detail::json::readTimingAndLoss(r, p);
}
/// LoopCloser<…>::Params.
inline void readParams(params::Reader& r, LoopCloserParams& p) {
  p.min_keyframes_apart = r.optional("min_keyframes_apart", p.min_keyframes_apart);
  p.min_similarity = r.optional("min_similarity", p.min_similarity);
  p.max_distance = r.optional("max_distance", p.max_distance, params::nonNegative());
  detail::json::readTimingAndLoss(r, p);
}

inline void readParams(params::Reader& r, SlidingWindow::Params& p) { detail::json::readWindow(r, p); }
inline void readParams(params::Reader& r, DualRateWindow::Params& p) {
  detail::json::readWindow(r, p);
  p.recent = r.optional("recent", p.recent);
  p.rate = r.optional("rate", p.rate, params::positive());
}

/// ProblemT::Params from the document under `root` (schema above). Does not call finish().
template <class ProblemT>
typename ProblemT::Params readProblemParams(params::Reader& root) {
  using C = typename ProblemT::Composition;
  typename ProblemT::Params p;
  const params::Reader first = root.child("first_frame");
  p.first_frame.mode = first.required<PriorMode>("mode");
  if (const std::optional<params::Reader> state = first.optionalChild("state"))
    detail::json::readKeyBlocks<typename C::SpaceType, typename C::FrameKeys>(*state, p.first_frame.blocks,
                                                                              detail::json::KeyNeed::kOptional);
  const params::Reader sensors = root.child("sensors");
  [&]<std::size_t... S>(std::index_sequence<S...>) {
    (detail::json::readSensor<C, S>(sensors, p), ...);
  }(std::make_index_sequence<ProblemT::kNumSensors>{});
  if constexpr (!std::is_empty_v<typename ProblemT::Manager::Params>)
    p.manager = root.optional("tree_manager", p.manager);
  if constexpr (!std::is_empty_v<typename ProblemT::BackendSlot::Params>) {
    static_assert(params::detail::HasReadParams<typename ProblemT::BackendSlot::Params>,
                  "wolfpack::readProblemParams: the back-end's parameters have no JSON reader in this TU; for "
                  "CeresBackend include <wolfpack/solver/ceres/backend_params_json.hpp>, for EigenBackend "
                  "<wolfpack/solver/eigen/eigen_backend_json.hpp>");
    p.backend = root.optional("solver", p.backend);
  }
  if (detail::json::present(root, "map")) {
    std::map<std::pair<std::string, int>, std::size_t> seen;  // (kind, id) → its index in "map"
    for (const params::Reader& entry : root.children("map")) {
      p.map.push_back(detail::json::readLandmark<C>(entry));
      const InitialLandmark& lm = p.map.back();
      if (!entry.has("id")) continue;  // a kind without ids
      const auto [it, fresh] = seen.emplace(std::pair(lm.kind, lm.id), p.map.size() - 1);
      if (!fresh)  // a tracker finds map landmarks by id: it would have seen one of the two
        throw params::Error(params::ErrorKind::Range, entry.path() + "/id",
                            "must be unique among the " + lm.kind + " of the map (also /map/" +
                                std::to_string(it->second) + "/id)",
                            std::to_string(lm.id));
    }
  }
  p.prune_empty_parents = root.optional("prune_empty_parents", p.prune_empty_parents);
  return p;
}

/// The parameters in the JSON file at `path`, read and finished (unknown keys rejected).
template <class ProblemT>
typename ProblemT::Params loadProblemParams(const std::string& path) {
  params::Reader root = params::Reader::fromFile(path);
  typename ProblemT::Params p = readProblemParams<ProblemT>(root);
  root.finish();
  return p;
}

}  // namespace wolfpack
