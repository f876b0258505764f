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
// Cost: O(nodes · places · log) with a std::map of expected uses; a debugging and test tool, not a
// per-sample one.
#pragma once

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
inline std::string describe(const NodeRef& r) {
  static constexpr const char* kNames[] = {"frame", "capture", "feature", "factor", "landmark", "sensor"};
  return std::string(kNames[static_cast<int>(r.kind)]) + "[" + std::to_string(r.type) + "]#" + std::to_string(r.index) +
         "/" + std::to_string(r.generation);
}
}  // namespace detail

template <class C>
CheckReport Tree<C>::check() const {
  CheckReport report;
  auto fail = [&](std::string what) { report.problems.push_back(std::move(what)); };
  auto& self = const_cast<Tree&>(*this);
  // Expected block uses, recomputed from the factors.
  std::map<std::tuple<NodeKind, std::uint16_t, std::uint32_t, std::uint32_t, std::size_t>, std::uint32_t> uses;
  auto blockKey = [](const NodeRef& o, std::size_t k) { return std::make_tuple(o.kind, o.type, o.index, o.generation, k); };

  // Trajectory: frames ↔ time index, frames ↔ captures, captures ↔ features.
  std::size_t indexed = 0;
  for (const auto& [ns, h] : by_time_) {
    const FrameT* f = frame(h);
    if (!f) { fail("time index holds a removed frame at " + std::to_string(ns) + " ns"); continue; }
    if (f->t.ns() != ns) fail("frame " + detail::describe(ref(h)) + " is indexed at the wrong time");
    ++indexed;
  }
  if (indexed != frames_.size()) fail("time index and frame pool disagree on the number of frames");
  frames_.forEach([&](Handle<FrameT> h, const FrameT& f) {
    for (const NodeRef& c : f.captures) {
      bool back = false;
      if (!withCapture(c, [&](const auto& cap) { back = cap.frame == h; }))
        fail(detail::describe(ref(h)) + " lists missing " + detail::describe(c));
      else if (!back)
        fail(detail::describe(c) + " does not point back to " + detail::describe(ref(h)));
    }
  });
  [&]<std::size_t... S>(std::index_sequence<S...>) {
    (std::get<S>(captures_).forEach([&](Handle<CaptureT<S>> h, const CaptureT<S>& c) {
      const NodeRef me = ref(h);
      const FrameT* f = frame(c.frame);
      if (!f) fail(detail::describe(me) + " hangs from a missing frame");
      else if (std::count(f->captures.begin(), f->captures.end(), me) != 1)
        fail(detail::describe(me) + " is not listed once by its frame");
      for (const Handle<Feature>& ft : c.features) {
        const Feature* feat = feature(ft);
        if (!feat) fail(detail::describe(me) + " lists a missing feature");
        else if (!(feat->capture == me)) fail("feature " + detail::describe(ref(ft)) + " does not point back to " + detail::describe(me));
      }
    }), ...);
  }(std::make_index_sequence<kSensors>{});
  features_.forEach([&](Handle<Feature> h, const Feature& ft) {
    bool listed = false;
    if (!withCapture(ft.capture, [&](const auto& c) { listed = std::count(c.features.begin(), c.features.end(), h) == 1; }))
      fail(detail::describe(ref(h)) + " hangs from a missing capture");
    else if (!listed)
      fail(detail::describe(ref(h)) + " is not listed once by its capture");
    for (const NodeRef& f : ft.factors) {
      bool back = false;
      if (!visitFactor(f, [&](const auto& n) { back = n.feature == h; })) fail(detail::describe(ref(h)) + " lists missing " + detail::describe(f));
      else if (!back) fail(detail::describe(f) + " does not point back to its feature");
    }
  });

  // Factors: feature back-link, places, constrained-by back-links.
  [&]<std::size_t... K>(std::index_sequence<K...>) {
    (std::get<K>(factors_).forEach([&](auto h, const auto& n) {
      const NodeRef me = ref(h);
      const Feature* ft = feature(n.feature);
      if constexpr (requires { decltype(n.factor)::kRunTimePlaces; }) {  // a marginalization prior: no feature
        if (ft) fail(detail::describe(me) + " has run-time places but hangs from a feature");
        if (n.key.size() != n.owner.size() || n.data.size() != n.owner.size() || n.serial.size() != n.owner.size())
          fail(detail::describe(me) + " has places of different counts");
      } else if (!ft) fail(detail::describe(me) + " hangs from a missing feature");
      else if (std::count(ft->factors.begin(), ft->factors.end(), me) != 1) fail(detail::describe(me) + " is not listed once by its feature");
      for (std::size_t p = 0; p < n.owner.size(); ++p) {
        bool found = false;
        self.visitBlockSlot(n.owner[p], n.key[p], [&](const auto& block, const std::uint32_t&, const std::uint64_t& serial) {
          found = true;
          if (block.data() != n.data[p]) fail(detail::describe(me) + " place " + std::to_string(p) + " points at another block than its node's");
          if (serial == 0 || serial != n.serial[p]) fail(detail::describe(me) + " place " + std::to_string(p) + " uses an inactive or re-activated block");
        });
        if (!found) fail(detail::describe(me) + " place " + std::to_string(p) + " names missing " + detail::describe(n.owner[p]));
        ++uses[blockKey(n.owner[p], n.key[p])];
        bool listed = false;
        self.withConstrainedBy(n.owner[p], [&](std::vector<NodeRef>& by) { listed = std::count(by.begin(), by.end(), me) == 1; });
        if (!listed) fail(detail::describe(n.owner[p]) + " does not list " + detail::describe(me) + " once as constraining it");
      }
    }), ...);
  }(std::make_index_sequence<kNumFactorKinds>{});

  // Every constrained-by entry is a live factor that names the node; every block's use count.
  auto checkNode = [&](const NodeRef& node, const auto& blocks, const std::vector<NodeRef>& by) {
    for (const NodeRef& f : by) {
      bool names = false;
      if (!visitFactor(f, [&](const auto& n) { names = std::find(n.owner.begin(), n.owner.end(), node) != n.owner.end(); }))
        fail(detail::describe(node) + " is constrained by missing " + detail::describe(f));
      else if (!names)
        fail(detail::describe(node) + " lists " + detail::describe(f) + " which does not constrain it");
    }
    for (std::size_t k = 0; k < blocks.uses.size(); ++k) {
      const auto it = uses.find(blockKey(node, k));
      const std::uint32_t expected = it == uses.end() ? 0u : it->second;
      if (blocks.uses[k] != expected)
        fail(detail::describe(node) + " block " + std::to_string(k) + " counts " + std::to_string(blocks.uses[k]) + " uses, factors say " + std::to_string(expected));
      if ((blocks.uses[k] > 0) != (blocks.serial[k] != 0)) fail(detail::describe(node) + " block " + std::to_string(k) + " active flag and serial disagree");
    }
  };
  frames_.forEach([&](Handle<FrameT> h, const FrameT& f) { checkNode(ref(h), f.blocks, f.constrained_by); });
  [&]<std::size_t... S>(std::index_sequence<S...>) {
    (std::get<S>(captures_).forEach([&](Handle<CaptureT<S>> h, const CaptureT<S>& c) { checkNode(ref(h), c.blocks, c.constrained_by); }), ...);
    (checkNode(sensorRef(S), std::get<S>(sensors_).blocks, std::get<S>(sensors_).constrained_by), ...);
  }(std::make_index_sequence<kSensors>{});
  [&]<std::size_t... L>(std::index_sequence<L...>) {
    (std::get<L>(landmarks_).forEach([&](auto h, const auto& n) { checkNode(ref(h), n.blocks, n.constrained_by); }), ...);
  }(std::make_index_sequence<kNumLandmarkKinds>{});
  return report;
}

}  // namespace wolfpack::tree
