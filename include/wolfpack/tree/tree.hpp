// wolfpack/tree/tree.hpp — the WOLF tree of one Problem type: storage, bidirectional links,
// block activation, removal, the change log a solver back-end mirrors; check() in tree_check.hpp.
//
// What: Tree<C> (C = problem::Composition<…>) stores
//   Hardware   one SensorNode<S> per sensor (its static parameter blocks)
//   Trajectory keyframes in time order → Capture<S> → Feature → FactorNode<F>
//   Map        LandmarkNode<L> per landmark kind
// in pools (stable addresses, stable handles). Every link is kept both ways: frame ↔ captures,
// capture ↔ features, feature ↔ factors, and factor → the node of each of its places with that
// node's "constrained by" back-link. addFactor<S>() resolves each place of F (FrameBlock,
// CaptureBlock, SensorBlock, LandmarkBlock; factor/factor.hpp) to its block once, activating it;
// addMarginalPrior() places a factor whose blocks are known only at run time (the marginalization
// prior, factor/marginal_prior.hpp) on given blocks, with the same links and use counts, no feature.
// A block is active while some factor uses it; only active blocks appear in the change log
// (`events()`), which a back-end drains to mirror the tree incrementally. The log holds only what a
// mirror has not seen: an add still in it cancels with its removal, and a block change already in it
// (or the block's pending add, which reads the block as it is then) is not repeated, so a tree that
// is never drained keeps a log the size of its live content, not of its history.
//
// Minimal use (the Problem does this for its processors):
//   tree::Tree<C> tree;                                  // C: a Composition (problem/composition.hpp)
//   auto kf0 = tree.addFrame(t0), kf1 = tree.addFrame(t1);
//   auto cap = tree.addCapture<0>(kf1, t1);              // sensor 0's data at kf1
//   auto feat = tree.addFeature(tree.ref(cap), z, cov);
//   auto fac = tree.addFactor<0>(feat, Between{}, {.frames = {kf0, kf1}});   // Between: one of C's factors
//   tree.remove(tree.ref(kf0));    // its captures, features, factors, and the factors constraining it
//   assert(tree.check().ok());
//
// Invariants (check() verifies each): every link resolves and has its back-link; a factor's block
// pointers are the blocks of the nodes it names; each block's use count is its number of places;
// active ⇔ uses > 0 ⇔ serial != 0; the time index holds exactly the live frames.
//
// WARNING
//  * Not thread-safe: one thread owns the tree (a threaded back-end works on its own copy).
//  * pruneEmptyParents(true) (WOLF's option) makes remove() of a factor/feature/capture climb and
//    remove parents left empty; removing a node downward never prunes.
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/state/time_stamp.hpp>
#include <wolfpack/tree/nodes.hpp>
#include <wolfpack/tree/pool.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace wolfpack::tree {

/// One change a back-end must mirror. Blocks are named by their owner and key index (resolve with
/// Tree::visitBlock) and by serial (unique over the tree's life); factors by their NodeRef.
struct Event {
  enum class Type : std::uint8_t {
    kBlockAdded,    // a block became active (first factor using it)
    kBlockRemoved,  // no factor uses it any more (or its node is gone)
    kBlockFixed,    // its fixed flag changed
    kBlockPrior,    // its prior was set or cleared
    kBlockValue,    // its value was set from outside the solver
    kFactorAdded,
    kFactorRemoved,
  };
  Type type;
  std::uint64_t serial = 0;  // blocks
  NodeRef node;              // the block's owner, or the factor
  std::uint16_t key = 0;     // the block's index among its owner's keys
};

/// The frames, captures, … a factor links: frames[I] is the I-th frame of its places, captures[I]
/// the capture at that frame (for CaptureBlock places), landmark the landmark of LandmarkBlock places.
template <class F, class FrameT>
struct Links {
  std::array<Handle<FrameT>, kFactorFrames<F>> frames{};
  std::array<NodeRef, kFactorFrames<F>> captures{};
  NodeRef landmark{};
};

/// The outcome of Tree::check(): empty problems() means every invariant holds.
struct CheckReport {
  std::vector<std::string> problems;
  bool ok() const { return problems.empty(); }
};

namespace detail {
template <class C, class Seq>
struct TreeTypes;
template <class C, std::size_t... S>
struct TreeTypes<C, std::index_sequence<S...>> {
  using Space = typename C::SpaceType;
  using FrameT = Frame<Space, typename C::FrameKeys>;
  template <std::size_t I>
  using SensorAt = meta::At<I, typename C::Sensors>;
  template <std::size_t I>
  using CaptureAt = Capture<Space, typename SensorAt<I>::Policy::DynamicKeys, FrameT, I>;
  template <std::size_t I>
  using SensorNodeAt = SensorNode<Space, typename SensorAt<I>::Policy::StaticKeys>;
  using CapturePools = std::tuple<Pool<CaptureAt<S>>...>;
  using SensorNodes = std::tuple<SensorNodeAt<S>...>;
};
template <class Space, class List>
struct LandmarkPools;
template <class Space, class... L>
struct LandmarkPools<Space, meta::TypeList<L...>> {
  using type = std::tuple<Pool<LandmarkNode<Space, L>>...>;
};
template <class List>
struct FactorPools;
template <class... F>
struct FactorPools<meta::TypeList<F...>> {
  using type = std::tuple<Pool<FactorNode<F>>...>;
};
inline void eraseRef(std::vector<NodeRef>& v, const NodeRef& r) {
  const auto it = std::find(v.begin(), v.end(), r);
  if (it != v.end()) v.erase(it);
}
}  // namespace detail

template <class C>
class Tree {
  static constexpr std::size_t kSensors = meta::Size<typename C::Sensors>;
  using Types = detail::TreeTypes<C, std::make_index_sequence<kSensors>>;

 public:
  using Composition = C;
  using Space = typename C::SpaceType;
  using FrameKeys = typename C::FrameKeys;
  using FactorKinds = typename C::FactorKinds;
  using LandmarkKinds = typename C::LandmarkKinds;
  using FrameT = typename Types::FrameT;
  template <std::size_t S>
  using SensorT = typename Types::template SensorAt<S>;
  template <std::size_t S>
  using CaptureT = typename Types::template CaptureAt<S>;
  template <std::size_t S>
  using SensorNodeT = typename Types::template SensorNodeAt<S>;
  template <class F>
  using FactorT = FactorNode<F>;
  template <class L>
  using LandmarkT = LandmarkNode<Space, L>;
  static constexpr std::size_t kNumSensors = kSensors;
  static constexpr std::size_t kNumFactorKinds = meta::Size<FactorKinds>;
  static constexpr std::size_t kNumLandmarkKinds = meta::Size<LandmarkKinds>;
  template <class F>
  static constexpr std::size_t kFactorIndex = meta::IndexOf<F, FactorKinds>;
  template <class L>
  static constexpr std::size_t kLandmarkIndex = meta::IndexOf<L, LandmarkKinds>;

  Tree() = default;
  Tree(const Tree&) = delete;
  Tree& operator=(const Tree&) = delete;

  // --- references ---------------------------------------------------------------------------
  static NodeRef ref(Handle<FrameT> h) { return NodeRef::of(NodeKind::kFrame, 0, h); }
  template <class Cap>
    requires requires { Cap::kSensor; }
  static NodeRef ref(Handle<Cap> h) { return NodeRef::of(NodeKind::kCapture, Cap::kSensor, h); }
  static NodeRef ref(Handle<Feature> h) { return NodeRef::of(NodeKind::kFeature, 0, h); }
  template <class F>
  static NodeRef ref(Handle<FactorT<F>> h) { return NodeRef::of(NodeKind::kFactor, kFactorIndex<F>, h); }
  template <class L>
  static NodeRef ref(Handle<LandmarkT<L>> h) { return NodeRef::of(NodeKind::kLandmark, kLandmarkIndex<L>, h); }
  static NodeRef sensorRef(std::size_t s) { return NodeRef{NodeKind::kSensor, static_cast<std::uint16_t>(s), 0, 0}; }

  // --- access -------------------------------------------------------------------------------
  FrameT* frame(Handle<FrameT> h) { return frames_.get(h); }
  const FrameT* frame(Handle<FrameT> h) const { return frames_.get(h); }
  template <class Cap>
    requires requires { Cap::kSensor; }
  Cap* capture(Handle<Cap> h) { return std::get<Cap::kSensor>(captures_).get(h); }
  template <class Cap>
    requires requires { Cap::kSensor; }
  const Cap* capture(Handle<Cap> h) const { return std::get<Cap::kSensor>(captures_).get(h); }
  Feature* feature(Handle<Feature> h) { return features_.get(h); }
  const Feature* feature(Handle<Feature> h) const { return features_.get(h); }
  template <class F>
  FactorT<F>* factor(Handle<FactorT<F>> h) { return std::get<kFactorIndex<F>>(factors_).get(h); }
  template <class F>
  const FactorT<F>* factor(Handle<FactorT<F>> h) const { return std::get<kFactorIndex<F>>(factors_).get(h); }
  template <class L>
  LandmarkT<L>* landmark(Handle<LandmarkT<L>> h) { return std::get<kLandmarkIndex<L>>(landmarks_).get(h); }
  template <class L>
  const LandmarkT<L>* landmark(Handle<LandmarkT<L>> h) const { return std::get<kLandmarkIndex<L>>(landmarks_).get(h); }
  template <std::size_t S>
  SensorNodeT<S>& sensor() { return std::get<S>(sensors_); }
  template <std::size_t S>
  const SensorNodeT<S>& sensor() const { return std::get<S>(sensors_); }

  template <std::size_t S>
  Pool<CaptureT<S>>& captures() { return std::get<S>(captures_); }
  template <std::size_t S>
  const Pool<CaptureT<S>>& captures() const { return std::get<S>(captures_); }
  template <class F>
  Pool<FactorT<F>>& factors() { return std::get<kFactorIndex<F>>(factors_); }
  template <class F>
  const Pool<FactorT<F>>& factors() const { return std::get<kFactorIndex<F>>(factors_); }
  template <class L>
  Pool<LandmarkT<L>>& landmarks() { return std::get<kLandmarkIndex<L>>(landmarks_); }
  template <class L>
  const Pool<LandmarkT<L>>& landmarks() const { return std::get<kLandmarkIndex<L>>(landmarks_); }
  const Pool<FrameT>& framePool() const { return frames_; }
  const Pool<Feature>& featurePool() const { return features_; }

  /// The keyframes in time order (stamp in ns → handle).
  const std::map<std::int64_t, Handle<FrameT>>& trajectory() const { return by_time_; }
  std::size_t numFrames() const { return frames_.size(); }
  Handle<FrameT> firstFrame() const { return by_time_.empty() ? Handle<FrameT>{} : by_time_.begin()->second; }
  Handle<FrameT> lastFrame() const { return by_time_.empty() ? Handle<FrameT>{} : by_time_.rbegin()->second; }
  /// The keyframe nearest to t within `tolerance` (inclusive), or null.
  Handle<FrameT> frameNear(TimeStamp t, Duration tolerance) const {
    if (by_time_.empty()) return {};
    auto it = by_time_.lower_bound(t.ns());
    Handle<FrameT> best;
    Duration best_dt = tolerance;  // Duration arithmetic saturates: no overflow at any stamp or tolerance
    auto consider = [&](auto i) {
      const Duration dt = abs(TimeStamp::fromNanoseconds(i->first) - t);
      if (best ? dt < best_dt : dt <= best_dt) best_dt = dt, best = i->second;
    };
    if (it != by_time_.end()) consider(it);
    if (it != by_time_.begin()) consider(std::prev(it));
    return best;
  }
  /// The last keyframe at or before t, or null.
  Handle<FrameT> frameAtOrBefore(TimeStamp t) const {
    auto it = by_time_.upper_bound(t.ns());
    return it == by_time_.begin() ? Handle<FrameT>{} : std::prev(it)->second;
  }

  // --- building -----------------------------------------------------------------------------
  /// A keyframe at t (the existing one if there is a keyframe at exactly t). Its blocks start inactive.
  Handle<FrameT> addFrame(TimeStamp t) {
    if (auto it = by_time_.find(t.ns()); it != by_time_.end()) return it->second;
    const Handle<FrameT> h = frames_.emplace(t);
    frames_.get(h)->id = nextId(NodeKind::kFrame);
    by_time_.emplace(t.ns(), h);
    return h;
  }

  template <std::size_t S>
  Handle<CaptureT<S>> addCapture(Handle<FrameT> f, TimeStamp t) {
    FrameT* fr = frame(f);
    if (!fr) return {};
    const Handle<CaptureT<S>> h = std::get<S>(captures_).emplace(t, f);
    std::get<S>(captures_).get(h)->id = nextId(NodeKind::kCapture);
    fr->captures.push_back(ref(h));
    return h;
  }

  Handle<Feature> addFeature(NodeRef capture, Eigen::VectorXd z, Eigen::MatrixXd cov) {
    std::vector<Handle<Feature>>* list = nullptr;
    withCapture(capture, [&](auto& c) { list = &c.features; });
    if (!list) return {};
    const Handle<Feature> h = features_.emplace(capture, std::move(z), std::move(cov));
    features_.get(h)->id = nextId(NodeKind::kFeature);
    list->push_back(h);
    return h;
  }

  template <class L>
  Handle<LandmarkT<L>> addLandmark(L data) {
    const Handle<LandmarkT<L>> h = landmarks<L>().emplace(std::move(data));
    landmarks<L>().get(h)->id = nextId(NodeKind::kLandmark);
    return h;
  }

  /// A factor of sensor S's processor on `feature`, its places resolved through `links` and
  /// activated; null (and nothing changes) when a linked node does not exist.
  template <std::size_t S, class F>
  Handle<FactorT<F>> addFactor(Handle<Feature> feat, F f, const Links<F, FrameT>& links, Loss loss = {}) {
    Feature* ft = feature(feat);
    if (!ft) return {};
    constexpr std::size_t kPlaces = FactorT<F>::kPlaces;
    std::array<NodeRef, kPlaces> owner{};
    std::array<std::size_t, kPlaces> key{};
    bool ok = true;
    [&]<std::size_t... P>(std::index_sequence<P...>) {
      ((ok = ok && resolvePlace<S>(static_cast<meta::At<P, typename F::Blocks>*>(nullptr), links, owner[P], key[P])), ...);
    }(std::make_index_sequence<kPlaces>{});
    if (!ok) return {};
    const Handle<FactorT<F>> h = factors<F>().emplace(std::move(f), feat, loss);
    FactorT<F>& node = *factor(h);
    node.id = nextId(NodeKind::kFactor);
    const NodeRef me = ref(h);
    node.owner = owner;
    node.key = key;
    for (std::size_t p = 0; p < kPlaces; ++p) activatePlace(node, p, me);
    ft->factors.push_back(me);
    events_.push_back({Event::Type::kFactorAdded, 0, me, 0});
    return h;
  }

  /// A factor with run-time places (F::kRunTimePlaces: the marginalization prior) on `blocks`, each
  /// an existing block; it hangs from no feature. Null (and nothing changes) when a block does not
  /// exist or F is not a factor kind of this tree.
  template <class F>
    requires requires { F::kRunTimePlaces; }
  Handle<FactorT<F>> addMarginalPrior(F f, const std::vector<BlockRef>& blocks) {
    for (const BlockRef& b : blocks) {
      bool found = false;
      visitBlockSlot(b.owner, b.key, [&](auto&, std::uint32_t&, std::uint64_t&) { found = true; });
      if (!found) return {};
    }
    const Handle<FactorT<F>> h = factors<F>().emplace(std::move(f), Handle<Feature>{}, Loss{});
    FactorT<F>& node = *factor(h);
    node.id = nextId(NodeKind::kFactor);
    const NodeRef me = ref(h);
    for (std::size_t p = 0; p < blocks.size(); ++p) {
      node.owner.push_back(blocks[p].owner);
      node.key.push_back(blocks[p].key);
      node.data.push_back(nullptr);
      node.serial.push_back(0);
      activatePlace(node, p, me);
    }
    events_.push_back({Event::Type::kFactorAdded, 0, me, 0});
    return h;
  }

  // --- block flags, priors, values (through the tree, so a back-end hears of them) ----------
  template <class F>
  void setBlock(NodeRef owner, std::size_t key, F&& change, Event::Type what) {
    std::uint64_t s = 0;
    visitBlockSlot(owner, key, [&](auto& block, std::uint32_t&, std::uint64_t& serial) {
      change(block);
      s = serial;
    });
    if (s != 0 && !pendingFor(s, what)) events_.push_back({what, s, owner, static_cast<std::uint16_t>(key)});
  }
  void setFixed(NodeRef owner, std::size_t key, bool fixed) {
    setBlock(owner, key, [&](auto& b) { b.setFixed(fixed); }, Event::Type::kBlockFixed);
  }

  // --- removal ------------------------------------------------------------------------------
  void pruneEmptyParents(bool on) { prune_ = on; }
  /// hook(frame) just before each keyframe is removed (a tree manager's slide, remove(), pruning),
  /// with its blocks at their last values: how a user keeps the trajectory as it leaves a window.
  /// One hook per tree; an empty function removes it. It must not change the tree.
  void onFrameRemoval(std::function<void(const FrameT&)> hook) { frame_removal_ = std::move(hook); }
  bool pruneEmptyParents() const { return prune_; }

  /// Removes the node, what hangs from it and the factors constraining it; false for a stale ref.
  bool remove(NodeRef r) { return removeImpl(r, prune_); }

  // --- the change log -----------------------------------------------------------------------
  const std::vector<Event>& events() const { return events_; }
  std::vector<Event> takeEvents() { return std::exchange(events_, {}); }
  void clearEvents() { events_.clear(); }

  // --- visiting blocks ----------------------------------------------------------------------
  /// f(StateBlock<G>&) for block `key` of node `owner`; false when the node does not exist.
  template <class F>
  bool visitBlock(NodeRef owner, std::size_t key, F&& f) {
    bool found = false;
    visitBlockSlot(owner, key, [&](auto& block, std::uint32_t&, std::uint64_t&) {
      f(block);
      found = true;
    });
    return found;
  }
  /// The serial of an active block (0: inactive or no such node).
  std::uint64_t serialOf(NodeRef owner, std::size_t key) {
    std::uint64_t s = 0;
    visitBlockSlot(owner, key, [&](auto&, std::uint32_t&, std::uint64_t& serial) { s = serial; });
    return s;
  }

  // --- visiting nodes: the one dispatch from a NodeRef to its typed node ----------------------
  /// fn(node&) with the node `r` names, typed: FrameT, CaptureT<S>, Feature, FactorT<F>,
  /// LandmarkT<L> or SensorNodeT<S>; false when it does not exist. Every walk over node kinds
  /// (ids, existence, blocks, constrained-by lists, check, print) goes through here.
  template <class Fn>
  bool visitNode(NodeRef r, Fn&& fn) {
    switch (r.kind) {
      case NodeKind::kFrame: return callIf(frame(r.template as<FrameT>()), fn);
      case NodeKind::kCapture: return withCapture(r, fn);
      case NodeKind::kFeature: return callIf(feature(r.template as<Feature>()), fn);
      case NodeKind::kFactor: return visitFactor(r, fn);
      case NodeKind::kLandmark: return withLandmark(r, fn);
      case NodeKind::kSensor: {
        bool found = false;
        meta::withIndex<kSensors>(r.type, [&](auto s) { fn(sensor<decltype(s)::value>()), found = true; });
        return found;
      }
    }
    return false;
  }
  template <class Fn>
  bool visitNode(NodeRef r, Fn&& fn) const {
    return const_cast<Tree*>(this)->visitNode(r, [&](const auto& n) { fn(n); });
  }

  /// f(FactorT<F>&) for a factor ref; false when it does not exist.
  template <class Fn>
  bool visitFactor(NodeRef r, Fn&& fn) {
    bool found = false;
    if (r.kind != NodeKind::kFactor) return false;
    meta::withIndex<kNumFactorKinds>(r.type, [&](auto k) {
      using F = meta::At<decltype(k)::value, FactorKinds>;
      found = callIf(factor(r.template as<FactorT<F>>()), fn);
    });
    return found;
  }
  template <class Fn>
  bool visitFactor(NodeRef r, Fn&& fn) const {
    return const_cast<Tree*>(this)->visitFactor(r, [&](const auto& n) { fn(n); });
  }

  /// f(CaptureT<S>&) for a capture ref of any sensor; false when it does not exist.
  template <class Fn>
  bool withCapture(NodeRef r, Fn&& fn) {
    bool found = false;
    if (r.kind != NodeKind::kCapture) return false;
    meta::withIndex<kSensors>(r.type, [&](auto s) { found = callIf(capture(r.template as<CaptureT<decltype(s)::value>>()), fn); });
    return found;
  }
  template <class Fn>
  bool withCapture(NodeRef r, Fn&& fn) const {
    return const_cast<Tree*>(this)->withCapture(r, [&](const auto& c) { fn(c); });
  }

  /// f(LandmarkT<L>&) for a landmark ref of any kind; false when it does not exist.
  template <class Fn>
  bool withLandmark(NodeRef r, Fn&& fn) {
    bool found = false;
    if (r.kind != NodeKind::kLandmark) return false;
    meta::withIndex<kNumLandmarkKinds>(r.type, [&](auto k) {
      using L = meta::At<decltype(k)::value, LandmarkKinds>;
      found = callIf(landmark(r.template as<LandmarkT<L>>()), fn);
    });
    return found;
  }

  /// The node's id (see nodes.hpp); the sensor index for sensors; 0 when it does not exist.
  std::uint32_t idOf(NodeRef r) const {
    if (r.kind == NodeKind::kSensor) return r.type;
    std::uint32_t id = 0;
    visitNode(r, [&](const auto& n) {
      if constexpr (requires { n.id; }) id = n.id;
    });
    return id;
  }

  bool exists(NodeRef r) const {
    return visitNode(r, [](const auto&) {});
  }

  // --- check --------------------------------------------------------------------------------
  CheckReport check() const;

 private:
  // Resolves one place of a factor to (owner, key index).
  template <std::size_t S, class K, std::size_t I, class F>
  bool resolvePlace(FrameBlock<K, I>*, const Links<F, FrameT>& l, NodeRef& owner, std::size_t& key) {
    if (!frames_.contains(l.frames[I])) return false;
    owner = ref(l.frames[I]);
    key = meta::IndexOf<K, FrameKeys>;
    return true;
  }
  template <std::size_t S, class K, std::size_t I, class F>
  bool resolvePlace(CaptureBlock<K, I>*, const Links<F, FrameT>& l, NodeRef& owner, std::size_t& key) {
    const NodeRef c = l.captures[I];
    if (c.kind != NodeKind::kCapture || c.type != S || !std::get<S>(captures_).contains(c.template as<CaptureT<S>>())) return false;
    owner = c;
    key = meta::IndexOf<K, typename SensorT<S>::Policy::DynamicKeys>;
    return true;
  }
  template <std::size_t S, class K, class F>
  bool resolvePlace(SensorBlock<K>*, const Links<F, FrameT>&, NodeRef& owner, std::size_t& key) {
    owner = sensorRef(S);
    key = meta::IndexOf<K, typename SensorT<S>::Policy::StaticKeys>;
    return true;
  }
  template <std::size_t S, class L, class K, class F>
  bool resolvePlace(LandmarkBlock<L, K>*, const Links<F, FrameT>& l, NodeRef& owner, std::size_t& key) {
    if (l.landmark.kind != NodeKind::kLandmark || l.landmark.type != kLandmarkIndex<L> ||
        !landmarks<L>().contains(l.landmark.template as<LandmarkT<L>>()))
      return false;
    owner = l.landmark;
    key = meta::IndexOf<K, typename L::Keys>;
    return true;
  }

  // fn(*node) when the pool lookup found one.
  template <class N, class Fn>
  static bool callIf(N* node, Fn& fn) {
    if (node) fn(*node);
    return node != nullptr;
  }

  template <class BlocksT, class Fn>
  static void visitIn(BlocksT& blocks, std::size_t key, Fn& fn) {
    blocks.forEach([&](auto k, auto, auto& block) {
      if (k.value == key) fn(block, blocks.uses[k.value], blocks.serial[k.value]);
    });
  }

 public:
  /// fn(StateBlock&, uses&, serial&) for block `key` of `owner` (internal bookkeeping; check/print use it).
  template <class Fn>
  void visitBlockSlot(NodeRef owner, std::size_t key, Fn&& fn) {
    visitNode(owner, [&](auto& n) {
      if constexpr (requires { n.blocks; }) visitIn(n.blocks, key, fn);
    });
  }
  template <class Fn>
  void visitBlockSlot(NodeRef owner, std::size_t key, Fn&& fn) const {
    const_cast<Tree*>(this)->visitBlockSlot(owner, key, [&](const auto& b, const std::uint32_t& u, const std::uint64_t& s) { fn(b, u, s); });
  }

  /// fn(std::vector<NodeRef>&) on the "constrained by" list of a node that has one.
  template <class Fn>
  void withConstrainedBy(NodeRef owner, Fn&& fn) {
    visitNode(owner, [&](auto& n) {
      if constexpr (requires { n.constrained_by; }) fn(n.constrained_by);
    });
  }

 private:
  std::uint32_t nextId(NodeKind k) { return next_id_[static_cast<std::size_t>(k)]++; }

  // Place p of factor node n (owner and key set): its block gains a use (activated, with a new
  // serial, on its first), n points at it, and the owner lists n once as constraining it.
  template <class Node>
  void activatePlace(Node& n, std::size_t p, NodeRef me) {
    visitBlockSlot(n.owner[p], n.key[p], [&](auto& block, std::uint32_t& uses, std::uint64_t& serial) {
      if (uses++ == 0) {
        serial = ++next_serial_;
        events_.push_back({Event::Type::kBlockAdded, serial, n.owner[p], static_cast<std::uint16_t>(n.key[p])});
      }
      n.data[p] = block.data();
      n.serial[p] = serial;
    });
    if (std::find(n.owner.begin(), n.owner.begin() + static_cast<std::ptrdiff_t>(p), n.owner[p]) ==
        n.owner.begin() + static_cast<std::ptrdiff_t>(p))
      withConstrainedBy(n.owner[p], [&](std::vector<NodeRef>& by) { by.push_back(me); });
  }

  bool removeImpl(NodeRef r, bool prune) {
    switch (r.kind) {
      case NodeKind::kFrame: return removeFrame(r.template as<FrameT>());
      case NodeKind::kCapture: return removeCapture(r, prune);
      case NodeKind::kFeature: return removeFeature(r.template as<Feature>(), prune);
      case NodeKind::kFactor: return removeFactor(r, prune);
      case NodeKind::kLandmark: return removeLandmark(r);
      case NodeKind::kSensor: return false;  // the hardware is the type
    }
    return false;
  }

  void removeConstraining(std::vector<NodeRef> by) {  // a copy: removal edits the node's list
    for (const NodeRef& f : by) removeFactor(f, false);
  }

  bool removeFactor(NodeRef r, bool prune) {
    Handle<Feature> feat;
    const bool found = visitFactor(r, [&](auto& n) {
      using F = decltype(n.factor);
      feat = n.feature;
      for (std::size_t p = 0; p < n.owner.size(); ++p) {
        visitBlockSlot(n.owner[p], n.key[p], [&](auto&, std::uint32_t& uses, std::uint64_t& serial) {
          if (--uses == 0) {
            if (!cancelPendingBlock(serial))
              events_.push_back({Event::Type::kBlockRemoved, serial, n.owner[p], static_cast<std::uint16_t>(n.key[p])});
            serial = 0;
          }
        });
        withConstrainedBy(n.owner[p], [&](std::vector<NodeRef>& by) { detail::eraseRef(by, r); });
      }
      if (!cancelPendingFactor(r)) events_.push_back({Event::Type::kFactorRemoved, 0, r, 0});
      factors<F>().erase(r.template as<FactorT<F>>());
    });
    if (!found) return false;
    if (Feature* ft = feature(feat)) {
      detail::eraseRef(ft->factors, r);
      if (prune && ft->factors.empty()) removeFeature(feat, true);
    }
    return true;
  }

  bool removeFeature(Handle<Feature> h, bool prune) {
    Feature* ft = feature(h);
    if (!ft) return false;
    const std::vector<NodeRef> facs = ft->factors;
    for (const NodeRef& f : facs) removeFactor(f, false);
    const NodeRef cap = ft->capture;
    features_.erase(h);
    bool empty = false;
    withCapture(cap, [&](auto& c) {
      c.features.erase(std::remove(c.features.begin(), c.features.end(), h), c.features.end());
      empty = c.features.empty() && c.constrained_by.empty();
    });
    if (prune && empty) removeCapture(cap, true);
    return true;
  }

  bool removeCapture(NodeRef r, bool prune) {
    Handle<FrameT> parent;
    const bool found = withCapture(r, [&](auto& c) {
      constexpr std::size_t S = std::remove_cvref_t<decltype(c)>::kSensor;
      parent = c.frame;
      const std::vector<Handle<Feature>> feats = c.features;
      for (const Handle<Feature>& f : feats) removeFeature(f, false);
      removeConstraining(c.constrained_by);
      std::get<S>(captures_).erase(r.template as<CaptureT<S>>());
    });
    if (!found) return false;
    if (FrameT* f = frame(parent)) {
      detail::eraseRef(f->captures, r);
      if (prune && f->captures.empty() && f->constrained_by.empty()) removeFrame(parent);
    }
    return true;
  }

  bool removeFrame(Handle<FrameT> h) {
    FrameT* f = frame(h);
    if (!f) return false;
    if (frame_removal_) frame_removal_(*f);
    const std::vector<NodeRef> caps = f->captures;
    for (const NodeRef& c : caps) removeCapture(c, false);
    removeConstraining(frame(h)->constrained_by);
    by_time_.erase(frame(h)->t.ns());
    frames_.erase(h);
    return true;
  }

  bool removeLandmark(NodeRef r) {
    return withLandmark(r, [&](auto& n) {
      using L = decltype(n.data);
      removeConstraining(n.constrained_by);
      landmarks<L>().erase(r.template as<LandmarkT<L>>());
    });
  }

  // --- keeping the change log to what a mirror has not seen (the header's comment) ----------
  // Whether the log already holds block `serial`'s add or a `what` change of it (searched from the
  // newest: a block's events all follow its add).
  bool pendingFor(std::uint64_t serial, Event::Type what) const {
    for (auto it = events_.rbegin(); it != events_.rend(); ++it) {
      if (it->serial != serial) continue;
      if (it->type == what || it->type == Event::Type::kBlockAdded) return true;
    }
    return false;
  }
  // A block going inactive: every event of it still in the log goes; true when one was its add (the
  // mirror never had it), false when the mirror has it and must hear of the removal.
  bool cancelPendingBlock(std::uint64_t serial) {
    bool added = false;
    events_.erase(std::remove_if(events_.begin(), events_.end(),
                                 [&](const Event& e) {
                                   if (e.serial != serial) return false;
                                   added = added || e.type == Event::Type::kBlockAdded;
                                   return true;
                                 }),
                  events_.end());
    return added;
  }
  // A factor going: when its add is still in the log, the add goes (true).
  bool cancelPendingFactor(NodeRef r) {
    for (auto it = events_.rbegin(); it != events_.rend(); ++it) {
      if (it->type != Event::Type::kFactorAdded || it->node != r) continue;
      events_.erase(std::next(it).base());
      return true;
    }
    return false;
  }

  Pool<FrameT> frames_;
  std::map<std::int64_t, Handle<FrameT>> by_time_;
  typename Types::CapturePools captures_;
  Pool<Feature> features_;
  typename detail::FactorPools<FactorKinds>::type factors_;
  typename detail::LandmarkPools<Space, LandmarkKinds>::type landmarks_;
  typename Types::SensorNodes sensors_;
  std::vector<Event> events_;
  std::uint64_t next_serial_ = 0;
  std::array<std::uint32_t, 6> next_id_{};
  bool prune_ = false;
  std::function<void(const FrameT&)> frame_removal_;
};

}  // namespace wolfpack::tree

#include <wolfpack/tree/tree_check.hpp>  // Tree::check(), defined apart
