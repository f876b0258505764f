// wolfpack/tree/nodes.hpp — the nodes of the WOLF tree and the references between them.
//
// What: the node types a Tree<Composition> stores, one Pool per type (tree/pool.hpp):
//   Frame            a keyframe: its time, the blocks of every frame key of the Problem, its captures
//   Capture<…, S>    data of sensor S at a frame: its dynamic parameter blocks, its features
//   Feature          a metric measurement and its covariance; its factors
//   FactorNode<F>    a factor value F, the feature it hangs from, the node and block of each place
//   LandmarkNode<L>  a landmark of kind L in the map: its blocks
//   SensorNode<S>    sensor S of the hardware: its static parameter blocks
// and NodeRef, a typed-at-run-time reference {kind, type index, handle} used where a link may point
// at several node types (a factor's places, a "constrained by" list, a capture of any sensor).
// Blocks<Space, Keys> holds one StateBlock per key with its use count: a block is *active* (reaches
// the solver) while at least one factor uses it.
//
// Every node has an `id`, unique per node kind over the tree's life (WOLF's node ids).
//
// Invariants: links are bidirectional (Tree keeps them so and Tree::check() verifies it); a
// block's `uses` equals the number of (factor, place) pairs that point at it; serial[k] != 0 while
// active, unique over the life of the tree (what a solver back-end keys its mirror by).
//
// WARNING
//  * Nodes are plain data written by Tree: change links and activation through Tree, never by hand.
//  * Handles and NodeRefs go stale when their node is removed (Pool generations catch that).
#pragma once

#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/state/state_composite.hpp>
#include <wolfpack/state/time_stamp.hpp>
#include <wolfpack/tree/pool.hpp>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace wolfpack::tree {

enum class NodeKind : std::uint8_t { kFrame, kCapture, kFeature, kFactor, kLandmark, kSensor };

/// A reference to a node of any kind: `type` is the sensor index (captures, sensors), the factor
/// kind index (factors) or the landmark kind index (landmarks); 0 otherwise.
struct NodeRef {
  NodeKind kind = NodeKind::kFrame;
  std::uint16_t type = 0;
  std::uint32_t index = 0xffffffffu;
  std::uint32_t generation = 0;

  template <class T>
  static NodeRef of(NodeKind kind, std::size_t type, Handle<T> h) {
    return NodeRef{kind, static_cast<std::uint16_t>(type), h.index, h.generation};
  }
  template <class T>
  Handle<T> as() const {
    return Handle<T>{index, generation};
  }
  bool null() const { return index == 0xffffffffu; }
  friend bool operator==(const NodeRef&, const NodeRef&) = default;
};

/// One StateBlock per key, with the use count and solver serial of each.
template <class Space, class KeyList>
struct Blocks;
template <class Space, class... Keys>
struct Blocks<Space, meta::TypeList<Keys...>> {
  using KeyList = meta::TypeList<Keys...>;
  static constexpr std::size_t kSize = sizeof...(Keys);
  StateComposite<Space, Keys...> state;
  std::array<std::uint32_t, kSize> uses{};
  std::array<std::uint64_t, kSize> serial{};

  template <class K>
  static constexpr std::size_t indexOf() {
    return meta::IndexOf<K, KeyList>;
  }
  template <class K>
  bool active() const {
    return uses[indexOf<K>()] > 0;
  }
  /// f(std::integral_constant<std::size_t, k>, std::type_identity<K>, StateBlock&) for every key.
  template <class F>
  void forEach(F&& f) {
    forEachImpl(f, std::index_sequence_for<Keys...>{});
  }
  template <class F>
  void forEach(F&& f) const {
    forEachImpl(f, std::index_sequence_for<Keys...>{});
  }

 private:
  template <class F, std::size_t... Is>
  void forEachImpl([[maybe_unused]] F& f, std::index_sequence<Is...>) {
    (static_cast<void>(f(std::integral_constant<std::size_t, Is>{}, std::type_identity<Keys>{}, state.template get<Keys>())), ...);
  }
  template <class F, std::size_t... Is>
  void forEachImpl([[maybe_unused]] F& f, std::index_sequence<Is...>) const {
    (static_cast<void>(f(std::integral_constant<std::size_t, Is>{}, std::type_identity<Keys>{}, state.template get<Keys>())), ...);
  }
};

template <class Space, class FrameKeys>
struct Frame {
  std::uint32_t id = 0;  // tree-wide, per node kind, in creation order (what print() shows)
  TimeStamp t;
  Blocks<Space, FrameKeys> blocks;
  std::vector<NodeRef> captures;
  std::vector<NodeRef> constrained_by;
  explicit Frame(TimeStamp stamp) : t(stamp) {}
};

/// What a motion capture shows when printed: its buffer, delta and calibration.
/// One state block of the tree: its owner (frame, capture, landmark, sensor) and its index among the
/// owner's keys (what Tree::serialOf and a back-end's covariance queries take).
struct BlockRef {
  NodeRef owner;
  std::size_t key = 0;
};

struct MotionSummary {
  std::size_t buffer_size = 0;
  Eigen::VectorXd delta;  // the delta as a tangent vector, Δ ⊖ identity
  Eigen::VectorXd calib;  // c̄, the calibration the buffer was integrated with
  bool present() const { return delta.size() > 0; }
};

struct Feature {
  std::uint32_t id = 0;  // tree-wide, per node kind, in creation order (what print() shows)
  NodeRef capture;
  Eigen::VectorXd measurement;
  Eigen::MatrixXd covariance;
  std::vector<NodeRef> factors;
  Feature(NodeRef c, Eigen::VectorXd z, Eigen::MatrixXd cov)
      : capture(c), measurement(std::move(z)), covariance(std::move(cov)) {}
};

template <class Space, class DynamicKeys, class FrameT, std::size_t SensorIndex>
struct Capture {
  std::uint32_t id = 0;  // tree-wide, per node kind, in creation order (what print() shows)
  static constexpr std::size_t kSensor = SensorIndex;  // which sensor's data (one type per sensor)
  TimeStamp t;
  Handle<FrameT> frame;
  Blocks<Space, DynamicKeys> blocks;
  std::vector<Handle<Feature>> features;
  std::vector<NodeRef> constrained_by;
  MotionSummary motion;
  Capture(TimeStamp stamp, Handle<FrameT> f) : t(stamp), frame(f) {}
};


/// A robust loss on a factor's squared residual (the back-end maps it onto its own loss functions).
struct Loss {
  enum class Kind : std::uint8_t { kNone, kHuber, kCauchy, kSoftLOne, kArctan, kTukey };
  Kind kind = Kind::kNone;
  double scale = 1.0;
};

template <class F>
struct FactorNode {
  std::uint32_t id = 0;  // tree-wide, per node kind, in creation order (what print() shows)
  static constexpr std::size_t kPlaces = meta::Size<typename F::Blocks>;
  F factor;
  Handle<Feature> feature;
  std::array<NodeRef, kPlaces> owner{};       // the node holding each place's block
  std::array<std::size_t, kPlaces> key{};     // the block's index among its owner's keys
  std::array<double*, kPlaces> data{};        // the block's storage (the solver's parameter block)
  std::array<std::uint64_t, kPlaces> serial{};
  Loss loss;
  FactorNode(F f, Handle<Feature> feat, Loss l) : factor(std::move(f)), feature(feat), loss(l) {}
};
/// A factor whose places are known only at run time (`F::kRunTimePlaces`, factor/marginal_prior.hpp):
/// the same fields, sized when it is placed (Tree::addMarginalPrior); it hangs from no feature.
template <class F>
  requires requires { F::kRunTimePlaces; }
struct FactorNode<F> {
  std::uint32_t id = 0;
  F factor;
  Handle<Feature> feature;  // null
  std::vector<NodeRef> owner;
  std::vector<std::size_t> key;
  std::vector<double*> data;
  std::vector<std::uint64_t> serial;
  Loss loss;
  FactorNode(F f, Handle<Feature> feat, Loss l) : factor(std::move(f)), feature(feat), loss(l) {}
};

template <class Space, class L>
struct LandmarkNode {
  std::uint32_t id = 0;  // tree-wide, per node kind, in creation order (what print() shows)
  L data;
  Blocks<Space, typename L::Keys> blocks;
  std::vector<NodeRef> constrained_by;
  explicit LandmarkNode(L l) : data(std::move(l)) {}
};

template <class Space, class StaticKeys>
struct SensorNode {
  Blocks<Space, StaticKeys> blocks;
  std::vector<NodeRef> constrained_by;
};

}  // namespace wolfpack::tree
