// wolfpack/problem/problem.hpp — Problem<Space, Parts...>: sensors and their processors composed at
// compile time around one WOLF tree, a tree manager and a solver back-end.
//
// What: the parts are Sensor<"name", SensorPolicy, Processors...> entries plus, optionally, one tree
// manager (problem/tree_manager.hpp: KeepAll by default) and one back-end slot
// (solver/ceres/backend.hpp's CeresBackend, solver/eigen/eigen_backend.hpp's EigenBackend; none by
// default: the tree only). Composition<…> derives
// and checks the frame keys, factor and landmark kinds (composition.hpp). At run time:
//   * process<"name">(t, data...) calls each processor of that sensor (a fold: no virtual call);
//   * the first datum of any sensor creates the first keyframe, with its state and prior from the
//     parameters (FirstFrame: mode factor/fix/initial guess);
//   * a processor that votes for a keyframe calls ctx.createKeyframe(t): the frame gets its initial
//     guess from the processors that can predict one (motion), is broadcast to every other processor
//     (keyframeCreated: they join it within min(own, other) tolerance, or split their buffer there),
//     then the tree manager sees it (sliding window …);
//   * solve() mirrors the tree's changes into the back-end, solves, writes the estimate back and
//     tells the processors (a motion processor re-integrates when its calibration moved);
//   * the constructor applies the sensors' parameter blocks and adds the initial map (params.map):
//     each landmark of the kind its name gives, with its id, its blocks set by their BlockInit.
//
// Minimal use:
//   using Estimator = Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>,
//                             Sensor<"rb", RangeBearingSensor, RangeBearingProcessor>,
//                             Sensor<"fix", AbsoluteSensor, AbsolutePoseProcessor<Space2d>>, SlidingWindow,
//                             CeresBackend>;
//   Estimator est(params);                                     // Estimator::Params (from JSON: problem_json.hpp)
//   est.process<"odom">(t, Eigen::Vector3d(dx, dy, dtheta));   // compile-time dispatch by name
//   SolveReport r = est.solve();
//   tree::print(std::cout, est.tree(), {.depth = 4});      // tree_io.hpp
//
// Invariants: per-sample processing allocates nothing unless a keyframe is made; every tree change
// goes through Tree, so the back-end mirror stays exact; processors of a sensor run in their order.
//
// WARNING
//  * Not thread-safe: one thread calls process()/solve(). A threaded back-end solves on its own
//    copy (startSolve()/poll()), so process() and state() keep answering meanwhile.
//  * Keyframe stamps are unique: a second keyframe request within the creator's tolerance of an
//    existing one returns that one.
#pragma once

#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/motion/status.hpp>
#include <wolfpack/problem/composition.hpp>
#include <wolfpack/problem/health.hpp>
#include <wolfpack/problem/processor.hpp>
#include <wolfpack/problem/problem_params.hpp>
#include <wolfpack/problem/tree_manager.hpp>
#include <wolfpack/state/time_stamp.hpp>
#include <wolfpack/tree/tree.hpp>

#include <array>
#include <cstddef>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

namespace wolfpack {

/// The default back-end slot: no solver, the tree only. Nothing mirrors the tree's change log, so
/// the Problem drains it (update) after every keyframe: it stays bounded over a long run.
struct NoBackend {
  static constexpr bool kIsBackend = true;
  struct Params {};
  template <class TreeT>
  struct Engine {
    explicit Engine(const Params&) {}
    void update(TreeT& tree) { tree.clearEvents(); }
  };
};

namespace detail {
template <class T>
concept IsBackendSlot = requires { T::kIsBackend; };
template <class T>
struct IsSensorPart : std::bool_constant<SensorEntry<T>> {};
template <class T>
struct IsManagerPart : std::bool_constant<TreeManagerPolicy<T>> {};
template <class T>
struct IsBackendPart : std::bool_constant<IsBackendSlot<T>> {};
template <class T>
struct IsOtherPart : std::bool_constant<!SensorEntry<T> && !TreeManagerPolicy<T> && !IsBackendSlot<T>> {};

template <class List, class Default>
struct FirstOr {
  using type = Default;
};
template <class T, class... Ts, class Default>
struct FirstOr<meta::TypeList<T, Ts...>, Default> {
  using type = T;
};

template <class Space, class Sensors>
struct CompositionOf;
template <class Space, class... Ss>
struct CompositionOf<Space, meta::TypeList<Ss...>> {
  using type = Composition<Space, Ss...>;
};

template <class Manager>
struct ManagerFactors {
  using type = meta::TypeList<>;
};
template <class Manager>
  requires requires { typename Manager::Factors; }
struct ManagerFactors<Manager> {
  using type = typename Manager::Factors;
};

template <class Other>
struct CheckOtherParts {
  static_assert(meta::Size<Other> == 0,
                "wolfpack::Problem<Space, Parts...>: a part is neither a Sensor<\"name\", SensorPolicy, Processors...>, a "
                "tree manager (KeepAll, SlidingWindow, …) nor a back-end (CeresBackend); wrap sensors in wolfpack::Sensor");
  static constexpr bool value = true;
};

// A processor that declares `using Data` (an Eigen type: the motion processors) takes one datum of
// that compile-time size; Eigen would otherwise convert and fail deep inside with
// YOU_MIXED_MATRICES_OF_DIFFERENT_SIZES.
template <class Proc, class... Data>
inline constexpr bool kDatumSizeMatches = true;
template <class Proc, class D>
  requires requires {
    Proc::Data::RowsAtCompileTime;
    D::RowsAtCompileTime;
  }
inline constexpr bool kDatumSizeMatches<Proc, D> =
    // As ints: Eigen's sizes are enumerators of a different enum per expression type (C++20 deprecates comparing those).
    int(D::RowsAtCompileTime) == int(Proc::Data::RowsAtCompileTime) &&
    int(D::ColsAtCompileTime) == int(Proc::Data::ColsAtCompileTime);

// The index of the element of List whose kName is `name`, or Size<List> when none is.
template <class List>
std::size_t indexOfName(std::string_view name) {
  std::size_t i = 0, found = meta::Size<List>;
  meta::forEach<List>([&](auto t) {
    if (found == meta::Size<List> && decltype(t)::type::kName == name) found = i;
    ++i;
  });
  return found;
}
}  // namespace detail

template <class Space, class... Parts>
class Problem {
  using PartList = meta::TypeList<Parts...>;
  static_assert(detail::CheckOtherParts<meta::Filter<detail::IsOtherPart, PartList>>::value);

 public:
  using SpaceType = Space;
  using Manager = typename detail::FirstOr<meta::Filter<detail::IsManagerPart, PartList>, KeepAll>::type;
  using Composition = CompositionWith<typename detail::CompositionOf<Space, meta::Filter<detail::IsSensorPart, PartList>>::type,
                                      typename detail::ManagerFactors<Manager>::type>;
  using BackendSlot = typename detail::FirstOr<meta::Filter<detail::IsBackendPart, PartList>, NoBackend>::type;
  static_assert(meta::Size<meta::Filter<detail::IsManagerPart, PartList>> <= 1,
                "wolfpack::Problem<Space, Parts...>: give at most one tree manager");
  static_assert(meta::Size<meta::Filter<detail::IsBackendPart, PartList>> <= 1,
                "wolfpack::Problem<Space, Parts...>: give at most one back-end");
  using Sensors = typename Composition::Sensors;
  using Processors = typename Composition::Processors;
  using TreeT = tree::Tree<Composition>;
  using FrameT = typename TreeT::FrameT;
  using Backend = typename BackendSlot::template Engine<TreeT>;
  using Params = ProblemParams<Composition, Manager, BackendSlot>;
  static constexpr std::size_t kNumSensors = meta::Size<Sensors>;
  static constexpr std::size_t kNumProcessors = meta::Size<Processors>;

 private:
  // Processor P's sensor index: processors are listed sensor by sensor.
  static constexpr auto kSensorOfProcessor = [] {
    std::array<std::size_t, kNumProcessors + 1> out{};
    std::size_t p = 0, s = 0;
    meta::forEach<Sensors>([&](auto t) {
      using S = typename decltype(t)::type;
      for (std::size_t k = 0; k < meta::Size<typename S::ProcessorList>; ++k) out[p++] = s;
      ++s;
    });
    return out;
  }();
  template <std::size_t S>
  static constexpr std::size_t kFirstProcessor = [] {
    std::size_t p = 0;
    while (p < kNumProcessors && kSensorOfProcessor[p] != S) ++p;
    return p;
  }();
  template <std::size_t S>
  static constexpr std::size_t kProcessorCount = meta::Size<typename meta::At<S, Sensors>::ProcessorList>;

  template <class L>
  struct ProcessorTuple;
  template <class... Ps>
  struct ProcessorTuple<meta::TypeList<Ps...>> {
    using type = std::tuple<Ps...>;
  };

 public:
  /// What a processor sees of the problem: the tree, its sensor, and the keyframe machinery.
  template <std::size_t P>
  class Context {
   public:
    static constexpr std::size_t kProcessor = P;
    static constexpr std::size_t kSensor = kSensorOfProcessor[P];
    using ProblemType = Problem;
    using TreeT = Problem::TreeT;
    using FrameT = Problem::FrameT;

    using SensorT = meta::At<kSensor, typename Composition::Sensors>;
    using DynamicKeys = typename SensorT::Policy::DynamicKeys;  // this sensor's per-capture blocks
    using StaticKeys = typename SensorT::Policy::StaticKeys;    // its per-sensor blocks
    using CaptureT = typename TreeT::template CaptureT<kSensor>;

    explicit Context(Problem& problem) : problem_(problem) {}
    TreeT& tree() { return problem_.tree_; }
    const TreeT& tree() const { return problem_.tree_; }

    // This sensor's part of the tree, without the `typename`/`.template` of a dependent tree type.
    /// This sensor's capture at keyframe kf, stamped t.
    tree::Handle<CaptureT> addCapture(tree::Handle<FrameT> kf, TimeStamp t) { return tree().template addCapture<kSensor>(kf, t); }
    /// The same, its dynamic blocks set from the sensor's dynamic parameters (value, fixed, prior):
    /// a capture whose blocks are its own epoch's (a clock bias, a time offset).
    tree::Handle<CaptureT> addCaptureFromParams(tree::Handle<FrameT> kf, TimeStamp t) {
      const auto cap = addCapture(kf, t);
      if (auto* c = tree().capture(cap))
        c->blocks.forEach([&](auto k, auto, auto& block) { static_cast<void>(sensorParams().dynamic_params[k.value].applyTo(block)); });
      return cap;
    }
    /// A factor of this sensor on feature feat (Tree::addFactor: null when a place cannot be resolved —
    /// count it, as ProcessorStats::invalid_factors, so that it shows in health()).
    template <class F>
    auto addFactor(tree::Handle<tree::Feature> feat, F f, const tree::Links<F, FrameT>& links, tree::Loss loss = {}) {
      return tree().template addFactor<kSensor>(feat, std::move(f), links, loss);
    }
    /// This sensor's node (its static parameter blocks).
    auto& sensor() { return tree().template sensor<kSensor>(); }
    const auto& sensor() const { return tree().template sensor<kSensor>(); }
    /// This sensor's capture behind a ref (null when it is gone).
    CaptureT* capture(tree::NodeRef r) { return tree().capture(r.template as<CaptureT>()); }
    /// The keyframe behind a ref (null when it is gone) and its typed handle.
    FrameT* frame(tree::NodeRef r) { return tree().frame(frameHandle(r)); }
    const FrameT* frame(tree::NodeRef r) const { return tree().frame(frameHandle(r)); }
    static tree::Handle<FrameT> frameHandle(tree::NodeRef r) { return r.template as<FrameT>(); }
    /// The ref of any node handle of this tree.
    template <class H>
    static tree::NodeRef ref(H h) { return TreeT::ref(h); }
    /// The keyframe at t (made now if none lies within `tolerance`): guessed, broadcast, managed.
    tree::Handle<FrameT> createKeyframe(TimeStamp t, Duration tolerance) {
      return problem_.template createKeyframe<P>(t, tolerance);
    }
    const auto& sensorParams() const { return std::get<kSensor>(problem_.params_.sensors); }
    Problem& problem() { return problem_; }

   private:
    Problem& problem_;
  };

  explicit Problem(const Params& params = {})
      : params_(params),
        processors_(makeProcessors(std::make_index_sequence<kNumProcessors>{})),
        manager_(params.manager),
        backend_(params.backend) {
    checkHooks(std::make_index_sequence<kNumProcessors>{});  // processor.hpp
    tree_.pruneEmptyParents(params.prune_empty_parents);
    applySensorParams(std::make_index_sequence<kNumSensors>{});
    addInitialMap();
  }
  Problem(const Problem&) = delete;
  Problem& operator=(const Problem&) = delete;

  // --- data in ------------------------------------------------------------------------------
  /// Data of the sensor named Name, for each of its processors in order; the first non-kOk status.
  template <meta::FixedString Name, class... Data>
  motion::Status process(TimeStamp t, const Data&... data) {
    constexpr std::size_t S = Composition::template kSensorIndex<Name>;
    if (!started_) [[unlikely]]
      start(t);
    motion::Status status = motion::Status::kOk;
    [&]<std::size_t... k>(std::index_sequence<k...>) {
      (static_cast<void>(runProcessor<kFirstProcessor<S> + k>(status, t, data...)), ...);
    }(std::make_index_sequence<kProcessorCount<S>>{});
    return status;
  }

  // --- the tree, the processors, the parameters ----------------------------------------------
  TreeT& tree() { return tree_; }
  const TreeT& tree() const { return tree_; }
  template <std::size_t P>
  auto& processor() { return std::get<P>(processors_); }
  template <std::size_t P>
  const auto& processor() const { return std::get<P>(processors_); }
  /// The first processor of the sensor named Name.
  template <meta::FixedString Name>
  auto& processorOf() { return std::get<kFirstProcessor<Composition::template kSensorIndex<Name>>>(processors_); }
  const Params& params() const { return params_; }
  /// Every processor's data by status and its own counters (health.hpp; describe(health()) prints it).
  Health health() const {
    Health h;
    [&]<std::size_t... P>(std::index_sequence<P...>) {
      (h.processors.push_back(processorHealth<P>()), ...);
    }(std::make_index_sequence<kNumProcessors>{});
    if (solves_written_ > 0) h.factors = factorConsistency(tree_);
    return h;
  }
  Manager& manager() { return manager_; }
  Backend& backend() { return backend_; }

  // --- estimates ----------------------------------------------------------------------------
  /// The state at t from the first processor that can predict one (a motion processor:
  /// last keyframe ⊞ pre-integrated delta). False when none can (before the first keyframe).
  template <class State>
  bool state(TimeStamp t, State& out) {
    bool done = false;
    [&]<std::size_t... P>(std::index_sequence<P...>) {
      ((done = done || stateFrom<P>(t, out)), ...);
    }(std::make_index_sequence<kNumProcessors>{});
    return done;
  }

  // --- solving ------------------------------------------------------------------------------
  /// Mirrors the tree into the back-end, solves, writes the estimate back (synchronous).
  auto solve()
    requires requires(Backend& b, TreeT& t) { b.solve(t); }
  {
    auto report = backend_.solve(tree_);
    notifySolved();
    return report;
  }
  /// Threaded back-end: hands the current tree changes to the solver thread and returns at once.
  void startSolve()
    requires requires(Backend& b, TreeT& t) { b.startSolve(t); }
  {
    backend_.startSolve(tree_);
  }
  /// Threaded back-end: writes a finished solve's estimate back; false if none finished yet.
  bool poll()
    requires requires(Backend& b, TreeT& t) { b.poll(t); }
  {
    if (!backend_.poll(tree_)) return false;
    notifySolved();
    return true;
  }

  /// Keyframes made so far (over the whole run, including ones the manager removed).
  std::size_t keyframesMade() const { return keyframes_made_; }

 private:
  template <std::size_t... P>
  auto makeProcessors(std::index_sequence<P...>) {
    return typename ProcessorTuple<Processors>::type(std::get<P>(params_.processors)...);
  }

  template <std::size_t... S>
  void applySensorParams(std::index_sequence<S...>) {
    (applyBlockParams(tree::Tree<Composition>::sensorRef(S), std::get<S>(params_.sensors).static_params,
                      tree_.template sensor<S>().blocks),
     ...);
  }
  template <class BlockParamsList, class BlocksT>
  void applyBlockParams(tree::NodeRef, const BlockParamsList& list, BlocksT& blocks) {
    blocks.forEach([&](auto k, auto, auto& block) { list[k.value].applyTo(block); });
  }

  // params.map: throws std::invalid_argument for a kind that is not one of LandmarkKinds, and for
  // two landmarks of one kind with the same id (a tracker finds map landmarks by id: it saw one).
  void addInitialMap() {
    using Kinds = typename Composition::LandmarkKinds;
    std::set<std::pair<std::size_t, int>> ids;
    for (const InitialLandmark& lm : params_.map) {
      const std::size_t kind = detail::indexOfName<Kinds>(lm.kind);
      if (kind == meta::Size<Kinds>)
        throw std::invalid_argument("wolfpack::Problem: params.map has a landmark of kind \"" + lm.kind +
                                    "\", which no processor of this Problem creates");
      meta::withIndex<meta::Size<Kinds>>(kind, [&](auto k) {
        using L = meta::At<decltype(k)::value, Kinds>;
        L data{};
        if constexpr (requires { data.id = lm.id; }) {
          if (!ids.emplace(kind, lm.id).second)
            throw std::invalid_argument("wolfpack::Problem: params.map has two landmarks of kind \"" + lm.kind +
                                        "\" with id " + std::to_string(lm.id));
          data.id = lm.id;
        }
        tree_.landmark(tree_.addLandmark(std::move(data)))->blocks.forEach([&](auto b, auto, auto& block) {
          if (b.value < lm.blocks.size()) static_cast<void>(lm.blocks[b.value].applyTo(block));
        });
      });
    }
  }

  template <std::size_t P, class... Data>
  bool runProcessor(motion::Status& status, TimeStamp t, const Data&... data) {
    Context<P> ctx(*this);
    using Proc = meta::At<P, Processors>;
    static_assert(detail::kDatumSizeMatches<Proc, Data...>,
                  "wolfpack::Problem::process<Name>(t, datum): the datum's size is not its processor's Data size (a "
                  "motion processor takes its model's Data: Odom2d (dx, dy, dθ) 3, Odom2dTwist (v, ω) 2, DiffDrive "
                  "(wheel angles) 2, Odom3d 6, Imu (acc, gyro) 6 rows)");
    if constexpr (requires(Proc& p) { p.process(ctx, t, data...); }) {
      const motion::Status s = std::get<P>(processors_).process(ctx, t, data...);
      ++statuses_[P][static_cast<std::size_t>(s)];  // health(): every datum, by its status
      if (status == motion::Status::kOk) status = s;
    } else {
      static_assert(requires(Proc& p) { p.process(ctx, t, data...); },
                    "wolfpack::Problem::process<Name>(t, data...): a processor of this sensor has no "
                    "`Status process(Ctx&, TimeStamp, const Data&...)` for these data types");
    }
    return true;
  }

  template <std::size_t P>
  ProcessorHealth processorHealth() const {
    using Proc = meta::At<P, Processors>;
    ProcessorHealth p;
    p.sensor = std::string(meta::At<kSensorOfProcessor[P], Sensors>::kName.view());
    p.processor = std::string(Proc::kName.view());
    p.statuses = statuses_[P];
    if constexpr (requires(const Proc& q) { { q.stats() } -> std::convertible_to<ProcessorStats>; })
      p.stats = std::get<P>(processors_).stats();
    return p;
  }

  template <std::size_t P, class State>
  bool stateFrom(TimeStamp t, State& out) {
    Context<P> ctx(*this);
    using Proc = meta::At<P, Processors>;
    if constexpr (requires(Proc& p) { { p.state(ctx, t, out) } -> std::convertible_to<bool>; })
      return std::get<P>(processors_).state(ctx, t, out);
    else
      return false;
  }

  // The first datum: the first keyframe, with the prior of the parameters, broadcast to everyone.
  void start(TimeStamp t) {
    started_ = true;
    const tree::Handle<FrameT> f = tree_.addFrame(t);
    first_frame_ = f;
    applyFirstFrame(*tree_.frame(f));
    ++keyframes_made_;
    broadcast<kNumProcessors>(tree::Tree<Composition>::ref(f), t, Duration::fromNanoseconds(0));
    manager_.keyframeAdded(tree_);
    if constexpr (std::is_same_v<BackendSlot, NoBackend>) backend_.update(tree_);
  }
  void applyFirstFrame(FrameT& frame) {
    const FirstFrame<Composition>& ff = params_.first_frame;
    frame.blocks.forEach([&](auto k, auto, auto& block) {
      const auto& init = ff.blocks[k.value];
      init.applyTo(block);
      if (ff.mode == PriorMode::kFix) block.fix();
      if (ff.mode != PriorMode::kFactor) block.clearPrior();
    });
  }

  template <std::size_t Origin>
  tree::Handle<FrameT> createKeyframe(TimeStamp t, Duration tolerance) {
    if (auto near = tree_.frameNear(t, tolerance)) return near;
    const tree::Handle<FrameT> f = tree_.addFrame(t);
    const tree::NodeRef ref = tree::Tree<Composition>::ref(f);
    ++keyframes_made_;
    // Initial guess: the creator first, then any other processor that can predict.
    bool guessed = guessFrom<Origin>(ref, t);
    [&]<std::size_t... P>(std::index_sequence<P...>) {
      ((guessed = guessed || (P != Origin && guessFrom<P>(ref, t))), ...);
    }(std::make_index_sequence<kNumProcessors>{});
    if (!guessed) copyLastEstimate(f);
    broadcast<Origin>(ref, t, tolerance);
    manager_.keyframeAdded(tree_);
    if constexpr (std::is_same_v<BackendSlot, NoBackend>) backend_.update(tree_);
    return tree_.frame(f) ? f : tree::Handle<FrameT>{};
  }

  // Every processor's hooks match their signatures (a near miss is a compile error, not silence).
  // Instantiated by sizeof, not read as ::value in a static_assert: clang then adds a second error
  // after the hook's own message.
  template <std::size_t... P>
  static constexpr void checkHooks(std::index_sequence<P...>) {
    ((void)sizeof(detail::CheckHooks<meta::At<P, Processors>, Context<P>>), ...);
  }

  template <std::size_t P>
  bool guessFrom(tree::NodeRef frame, TimeStamp t) {
    Context<P> ctx(*this);
    if constexpr (detail::HasGuessHook<meta::At<P, Processors>, Context<P>>)
      return std::get<P>(processors_).initialGuess(ctx, frame, t);
    else
      return false;
  }

  // No predictor: the keyframe starts at the previous keyframe's values.
  void copyLastEstimate(tree::Handle<FrameT> f) {
    FrameT* frame = tree_.frame(f);
    const tree::Handle<FrameT> prev = tree_.frameAtOrBefore(frame->t - Duration::fromNanoseconds(1));
    const FrameT* from = tree_.frame(prev);
    if (!from) return;
    frame->blocks.forEach([&](auto k, auto key, auto& block) {
      using K = typename decltype(key)::type;
      static_cast<void>(k);
      block.setValue(from->blocks.state.template get<K>().value());
    });
  }

  // keyframeCreated(ctx, frame, t, tolerance) on every processor except the origin (kNumProcessors: none).
  template <std::size_t Origin>
  void broadcast(tree::NodeRef frame, TimeStamp t, Duration tolerance) {
    [&]<std::size_t... P>(std::index_sequence<P...>) {
      (static_cast<void>(P != Origin && tree_.exists(frame) ? (notifyKeyframe<P>(frame, t, tolerance), true) : false), ...);
    }(std::make_index_sequence<kNumProcessors>{});
  }
  template <std::size_t P>
  void notifyKeyframe(tree::NodeRef frame, TimeStamp t, Duration tolerance) {
    Context<P> ctx(*this);
    if constexpr (detail::HasKeyframeHook<meta::At<P, Processors>, Context<P>>)
      std::get<P>(processors_).keyframeCreated(ctx, frame, t, tolerance);
  }

  void notifySolved() {
    ++solves_written_;
    [&]<std::size_t... P>(std::index_sequence<P...>) {
      (static_cast<void>(solvedHook<P>()), ...);
    }(std::make_index_sequence<kNumProcessors>{});
  }
  template <std::size_t P>
  bool solvedHook() {
    Context<P> ctx(*this);
    if constexpr (detail::HasSolvedHook<meta::At<P, Processors>, Context<P>>) std::get<P>(processors_).solved(ctx);
    return true;
  }

  Params params_;
  TreeT tree_;
  typename ProcessorTuple<Processors>::type processors_;
  Manager manager_;
  Backend backend_;
  tree::Handle<FrameT> first_frame_;
  std::size_t keyframes_made_ = 0;
  std::size_t solves_written_ = 0;  // estimates written back (health() reports the factors after one)
  bool started_ = false;
  std::array<std::array<std::size_t, motion::kStatusCount>, kNumProcessors> statuses_{};  // health()
};

}  // namespace wolfpack
