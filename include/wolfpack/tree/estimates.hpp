// wolfpack/tree/estimates.hpp — the estimate as plain values: every keyframe's state in time order,
// every landmark's state by its id (what a user writes to a file or compares with ground truth).
//
// What: keyframeEstimates(tree) → {t, state} per keyframe, oldest first; landmarkEstimates<L>(tree)
// → {id, state} per landmark of kind L (its data's id), ascending id. `state.get<K>()` is a copy of
// block K's value (the lie group: .coeffs(), .angle(), …); copies do not follow later solves.
//
// Minimal use:
//   for (const auto& k : tree::keyframeEstimates(est.tree()))
//     poses.push_back(io::tumPose(k.t, lie::SE2d(k.state.get<key::P>().coeffs(), k.state.get<key::O>())));
//   for (const auto& l : tree::landmarkEstimates<PointLandmark2d>(est.tree())) map[l.id] = l.state.get<key::P>().coeffs();
//
// WARNING
//  * A sliding window holds only its keyframes: keep the others with tree.onFrameRemoval(hook), which
//    hands each one over as it leaves.
#pragma once

#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/state/state_key.hpp>
#include <wolfpack/state/time_stamp.hpp>
#include <wolfpack/tree/nodes.hpp>

#include <algorithm>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace wolfpack::tree {

/// The values of a node's blocks, by key: get<K>() is block K's group element (a copy).
template <class BlocksT>
struct BlockValues;
template <class Space, class... Keys>
struct BlockValues<Blocks<Space, meta::TypeList<Keys...>>> {
  std::tuple<KeyGroup<Keys, Space>...> values;
  explicit BlockValues(const Blocks<Space, meta::TypeList<Keys...>>& b) {
    b.forEach([&](auto k, auto, const auto& block) { std::get<decltype(k)::value>(values) = block.value(); });
  }
  template <class K>
  const KeyGroup<K, Space>& get() const {
    return std::get<meta::IndexOf<K, meta::TypeList<Keys...>>>(values);
  }
};

template <class BlocksT>
struct KeyframeEstimate {
  TimeStamp t;
  BlockValues<BlocksT> state;
};

template <class BlocksT>
struct LandmarkEstimate {
  int id = 0;
  BlockValues<BlocksT> state;
};

template <class TreeT>
auto keyframeEstimates(const TreeT& tree) {
  using B = decltype(std::declval<const typename TreeT::FrameT&>().blocks);
  std::vector<KeyframeEstimate<std::remove_cvref_t<B>>> out;
  out.reserve(tree.trajectory().size());
  for (const auto& [ns, h] : tree.trajectory()) {
    const auto* f = tree.frame(h);
    out.push_back({f->t, BlockValues<std::remove_cvref_t<B>>(f->blocks)});
  }
  return out;
}

template <class L, class TreeT>
auto landmarkEstimates(const TreeT& tree) {
  using Node = typename TreeT::template LandmarkT<L>;
  using B = std::remove_cvref_t<decltype(std::declval<const Node&>().blocks)>;
  std::vector<LandmarkEstimate<B>> out;
  tree.template landmarks<L>().forEach([&](auto, const Node& n) { out.push_back({n.data.id, BlockValues<B>(n.blocks)}); });
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return out;
}

}  // namespace wolfpack::tree
