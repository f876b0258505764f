// wolfpack/tree/detail/tree_check_records.hpp — the definitions of tree_check.hpp's untyped half:
// inline for header-only use, compiled once in wolfpack::diagnostics (src/problem/diagnostics.cpp)
// otherwise (tree/detail/diagnostics_inline.hpp).
#pragma once

#include <wolfpack/tree/tree_check.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace wolfpack::tree::detail {

WOLFPACK_DIAGNOSTICS_INLINE std::string describe(const NodeRef& r) {
  static constexpr const char* kNames[] = {"frame", "capture", "feature", "factor", "landmark", "sensor"};
  return std::string(kNames[static_cast<int>(r.kind)]) + "[" + std::to_string(r.type) + "]#" + std::to_string(r.index) +
         "/" + std::to_string(r.generation);
}

WOLFPACK_DIAGNOSTICS_INLINE std::tuple<int, std::uint16_t, std::uint32_t, std::uint32_t> lookupKey(const NodeRef& r) {
  switch (r.kind) {
    case NodeKind::kFrame:
    case NodeKind::kFeature: return {static_cast<int>(r.kind), 0, r.index, r.generation};
    case NodeKind::kSensor: return {static_cast<int>(r.kind), r.type, 0, 0};
    default: return {static_cast<int>(r.kind), r.type, r.index, r.generation};
  }
}

WOLFPACK_DIAGNOSTICS_INLINE CheckReport checkRecords(const CheckInput& in) {
  CheckReport report;
  auto fail = [&](std::string what) { report.problems.push_back(std::move(what)); };
  using Key = std::tuple<int, std::uint16_t, std::uint32_t, std::uint32_t>;
  auto index = [](const auto& records) {
    std::map<Key, std::size_t> at;
    for (std::size_t i = 0; i < records.size(); ++i) at.emplace(lookupKey(records[i].ref), i);
    return at;
  };
  const std::map<Key, std::size_t> frames = index(in.frames), captures = index(in.captures),
                                   features = index(in.features), factors = index(in.factors),
                                   owners = index(in.owners);
  // The record a ref names, or nullptr (a ref of another kind names nothing in `records`).
  auto find = [](const auto& records, const std::map<Key, std::size_t>& at, const NodeRef& r,
                 NodeKind kind) -> const typename std::decay_t<decltype(records)>::value_type* {
    if (r.kind != kind) return nullptr;
    const auto it = at.find(lookupKey(r));
    return it == at.end() ? nullptr : &records[it->second];
  };
  auto count = [](const std::vector<NodeRef>& list, const NodeRef& r) { return std::count(list.begin(), list.end(), r); };

  // Trajectory: frames ↔ time index, frames ↔ captures, captures ↔ features.
  std::size_t indexed = 0;
  for (const CheckInput::Indexed& e : in.by_time) {
    const auto* f = find(in.frames, frames, e.frame, NodeKind::kFrame);
    if (!f) { fail("time index holds a removed frame at " + std::to_string(e.ns) + " ns"); continue; }
    if (f->ns != e.ns) fail("frame " + describe(e.frame) + " is indexed at the wrong time");
    ++indexed;
  }
  if (indexed != in.frames.size()) fail("time index and frame pool disagree on the number of frames");
  for (const CheckInput::FrameRecord& f : in.frames) {
    for (const NodeRef& c : *f.captures) {
      const auto* cap = find(in.captures, captures, c, NodeKind::kCapture);
      if (!cap) fail(describe(f.ref) + " lists missing " + describe(c));
      else if (!(lookupKey(cap->frame) == lookupKey(f.ref))) fail(describe(c) + " does not point back to " + describe(f.ref));
    }
  }
  for (const CheckInput::CaptureRecord& c : in.captures) {
    const auto* f = find(in.frames, frames, c.frame, NodeKind::kFrame);
    if (!f) fail(describe(c.ref) + " hangs from a missing frame");
    else if (count(*f->captures, c.ref) != 1) fail(describe(c.ref) + " is not listed once by its frame");
    for (const NodeRef& ft : c.features) {
      const auto* feat = find(in.features, features, ft, NodeKind::kFeature);
      if (!feat) fail(describe(c.ref) + " lists a missing feature");
      else if (!(feat->capture == c.ref)) fail("feature " + describe(ft) + " does not point back to " + describe(c.ref));
    }
  }
  for (const CheckInput::FeatureRecord& ft : in.features) {
    const auto* c = find(in.captures, captures, ft.capture, NodeKind::kCapture);
    if (!c) fail(describe(ft.ref) + " hangs from a missing capture");
    else if (count(c->features, ft.ref) != 1) fail(describe(ft.ref) + " is not listed once by its capture");
    for (const NodeRef& f : *ft.factors) {
      const auto* n = find(in.factors, factors, f, NodeKind::kFactor);
      if (!n) fail(describe(ft.ref) + " lists missing " + describe(f));
      else if (!(lookupKey(n->feature) == lookupKey(ft.ref))) fail(describe(f) + " does not point back to its feature");
    }
  }

  // Factors: feature back-link, places, constrained-by back-links; the uses they imply.
  std::map<std::pair<Key, std::size_t>, std::uint32_t> uses;
  for (const CheckInput::FactorRecord& n : in.factors) {
    const NodeRef& me = n.ref;
    const auto* ft = find(in.features, features, n.feature, NodeKind::kFeature);
    if (n.run_time_places) {
      if (ft) fail(describe(me) + " has run-time places but hangs from a feature");
      if (!n.counts_agree) fail(describe(me) + " has places of different counts");
    } else if (!ft) fail(describe(me) + " hangs from a missing feature");
    else if (count(*ft->factors, me) != 1) fail(describe(me) + " is not listed once by its feature");
    for (std::size_t p = 0; p < n.owner.size(); ++p) {
      const auto* o = find(in.owners, owners, n.owner[p], n.owner[p].kind);
      if (o && n.key[p] < o->data.size()) {
        if (o->data[n.key[p]] != n.data[p]) fail(describe(me) + " place " + std::to_string(p) + " points at another block than its node's");
        const std::uint64_t serial = o->serial[n.key[p]];
        if (serial == 0 || serial != n.serial[p]) fail(describe(me) + " place " + std::to_string(p) + " uses an inactive or re-activated block");
      } else {
        fail(describe(me) + " place " + std::to_string(p) + " names missing " + describe(n.owner[p]));
      }
      ++uses[{lookupKey(n.owner[p]), n.key[p]}];
      if (!o || count(*o->constrained_by, me) != 1)
        fail(describe(n.owner[p]) + " does not list " + describe(me) + " once as constraining it");
    }
  }

  // Every constrained-by entry is a live factor that names the node; every block's use count.
  for (const CheckInput::OwnerRecord& o : in.owners) {
    for (const NodeRef& f : *o.constrained_by) {
      const auto* n = find(in.factors, factors, f, NodeKind::kFactor);
      if (!n) fail(describe(o.ref) + " is constrained by missing " + describe(f));
      else if (std::find(n->owner.begin(), n->owner.end(), o.ref) == n->owner.end())
        fail(describe(o.ref) + " lists " + describe(f) + " which does not constrain it");
    }
    for (std::size_t k = 0; k < o.uses.size(); ++k) {
      const auto it = uses.find({lookupKey(o.ref), k});
      const std::uint32_t expected = it == uses.end() ? 0u : it->second;
      if (o.uses[k] != expected)
        fail(describe(o.ref) + " block " + std::to_string(k) + " counts " + std::to_string(o.uses[k]) + " uses, factors say " + std::to_string(expected));
      if ((o.uses[k] > 0) != (o.serial[k] != 0)) fail(describe(o.ref) + " block " + std::to_string(k) + " active flag and serial disagree");
    }
  }
  return report;
}

}  // namespace wolfpack::tree::detail
