// wolfpack/tree/tree_check.hpp — Tree::check(): every invariant of the tree, verified from its links.
//
// What: check() walks every pool and recomputes what the tree keeps incrementally — the time index,
// each link's back-link (frame ↔ capture ↔ feature ↔ factor, factor → owner ↔ constrained-by),
// each factor place's block pointer and serial, and each block's use count — and names every
// disagreement in CheckReport::problems. It reads the tree as an outsider would, through the same
// visitors (visitNode and its kinds) the tree's own edits use. tree.hpp includes this header: a
// Tree always has its check; the definition lives here so that tree.hpp reads as the tree's model.
//
// Minimal use:
//   const tree::CheckReport r = tree.check();
//   if (!r.ok()) for (const std::string& p : r.problems) std::cerr << p << '\n';
//
// Cost: O(nodes · places · log) with std::maps by node; a debugging and test tool, not a per-sample
// one.
//
// How: check() copies what it reads of each node — its links, its blocks' storage, uses and serials —
// into plain records (detail::CheckInput), one short loop per node type, and detail::checkRecords()
// verifies the records without types: a plain function, so that wolfpack::diagnostics compiles it
// once (tree/detail/diagnostics_inline.hpp) — compiled in the TU, the check cost hello_wolfpack.cpp
// 1.8 s of its 16.7 s at -O2, typed visitors or records alike.
#pragma once

#include <wolfpack/tree/detail/diagnostics_inline.hpp>
#include <wolfpack/tree/tree.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace wolfpack::tree {

namespace detail {
// What check() reads of a tree, without its types; each list in the order the tree's pools hold it.
struct CheckInput {
  struct Indexed {  // one entry of the time index
    std::int64_t ns = 0;
    NodeRef frame;
  };
  struct FrameRecord {
    NodeRef ref;
    std::int64_t ns = 0;
    const std::vector<NodeRef>* captures = nullptr;
  };
  struct CaptureRecord {
    NodeRef ref;
    NodeRef frame;
    std::vector<NodeRef> features;
  };
  struct FeatureRecord {
    NodeRef ref;
    NodeRef capture;
    const std::vector<NodeRef>* factors = nullptr;
  };
  struct FactorRecord {
    NodeRef ref;
    NodeRef feature;               // null for a factor with run-time places
    bool run_time_places = false;  // a marginalization prior
    bool counts_agree = true;      // its place arrays have one size
    std::vector<NodeRef> owner;
    std::vector<std::size_t> key;
    std::vector<const void*> data;
    std::vector<std::uint64_t> serial;
  };
  struct OwnerRecord {  // a node with blocks: frame, capture, sensor, landmark
    NodeRef ref;
    std::vector<const void*> data;  // per key
    std::vector<std::uint32_t> uses;
    std::vector<std::uint64_t> serial;
    const std::vector<NodeRef>* constrained_by = nullptr;
  };
  std::vector<Indexed> by_time;
  std::vector<FrameRecord> frames;
  std::vector<CaptureRecord> captures;
  std::vector<FeatureRecord> features;
  std::vector<FactorRecord> factors;
  std::vector<OwnerRecord> owners;  // frames, then captures, sensors, landmarks
};

// "frame[0]#3/1": a node's kind, type, index and generation, for the check's messages.
WOLFPACK_DIAGNOSTICS_INLINE std::string describe(const NodeRef& r);
// A node's identity as the tree's lookups see it: a frame or feature ref's type, and a sensor ref's
// index and generation, are not read.
WOLFPACK_DIAGNOSTICS_INLINE std::tuple<int, std::uint16_t, std::uint32_t, std::uint32_t> lookupKey(const NodeRef& r);
// Every invariant of Tree::check(), on its records (tree/detail/tree_check_records.hpp).
WOLFPACK_DIAGNOSTICS_INLINE CheckReport checkRecords(const CheckInput& in);

template <class BlocksT>
CheckInput::OwnerRecord ownerRecord(NodeRef ref, const BlocksT& blocks, const std::vector<NodeRef>& constrained_by) {
  CheckInput::OwnerRecord o{.ref = ref, .data = {}, .uses = {blocks.uses.begin(), blocks.uses.end()},
                            .serial = {blocks.serial.begin(), blocks.serial.end()}, .constrained_by = &constrained_by};
  blocks.forEach([&](auto, auto, const auto& block) { o.data.push_back(block.data()); });
  return o;
}
}  // namespace detail

template <class C>
CheckReport Tree<C>::check() const {
  detail::CheckInput in;
  for (const auto& [ns, h] : by_time_) in.by_time.push_back({ns, ref(h)});
  frames_.forEach([&](Handle<FrameT> h, const FrameT& f) {
    in.frames.push_back({ref(h), f.t.ns(), &f.captures});
    in.owners.push_back(detail::ownerRecord(ref(h), f.blocks, f.constrained_by));
  });
  [&]<std::size_t... S>(std::index_sequence<S...>) {
    (std::get<S>(captures_).forEach([&](Handle<CaptureT<S>> h, const CaptureT<S>& c) {
      detail::CheckInput::CaptureRecord& r = in.captures.emplace_back();
      r.ref = ref(h);
      r.frame = ref(c.frame);
      for (const Handle<Feature>& ft : c.features) r.features.push_back(ref(ft));
      in.owners.push_back(detail::ownerRecord(ref(h), c.blocks, c.constrained_by));
    }), ...);
    (in.owners.push_back(detail::ownerRecord(sensorRef(S), std::get<S>(sensors_).blocks, std::get<S>(sensors_).constrained_by)), ...);
  }(std::make_index_sequence<kSensors>{});
  [&]<std::size_t... L>(std::index_sequence<L...>) {
    (std::get<L>(landmarks_).forEach([&](auto h, const auto& n) { in.owners.push_back(detail::ownerRecord(ref(h), n.blocks, n.constrained_by)); }), ...);
  }(std::make_index_sequence<kNumLandmarkKinds>{});
  features_.forEach([&](Handle<Feature> h, const Feature& ft) { in.features.push_back({ref(h), ft.capture, &ft.factors}); });
  [&]<std::size_t... K>(std::index_sequence<K...>) {
    (std::get<K>(factors_).forEach([&](auto h, const auto& n) {
      detail::CheckInput::FactorRecord& r = in.factors.emplace_back();
      r.ref = ref(h);
      r.feature = ref(n.feature);
      if constexpr (requires { decltype(n.factor)::kRunTimePlaces; }) {
        r.run_time_places = true;
        r.counts_agree = n.key.size() == n.owner.size() && n.data.size() == n.owner.size() && n.serial.size() == n.owner.size();
      }
      const std::size_t places = std::min({n.owner.size(), n.key.size(), n.data.size(), n.serial.size()});
      r.owner.assign(n.owner.begin(), n.owner.begin() + static_cast<std::ptrdiff_t>(places));
      r.key.assign(n.key.begin(), n.key.begin() + static_cast<std::ptrdiff_t>(places));
      r.data.assign(n.data.begin(), n.data.begin() + static_cast<std::ptrdiff_t>(places));
      r.serial.assign(n.serial.begin(), n.serial.begin() + static_cast<std::ptrdiff_t>(places));
    }), ...);
  }(std::make_index_sequence<kNumFactorKinds>{});
  return detail::checkRecords(in);
}

}  // namespace wolfpack::tree

#ifndef WOLFPACK_DIAGNOSTICS_PRECOMPILED
#include <wolfpack/tree/detail/tree_check_records.hpp>  // header-only use: the definitions, inline
#endif
