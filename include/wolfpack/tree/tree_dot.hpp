// wolfpack/tree/tree_dot.hpp — the tree as a factor graph in Graphviz DOT (the paper's graphs).
//
// What: writeDot(os, tree, {.states, .fixed_sensors}) writes an undirected `graph` with
//   variables  one node per keyframe (id, stamp), per landmark, per capture owning an active
//              dynamic block (e.g. an IMU bias; its own node, tied to its frame by a dotted edge
//              that is ownership, not a factor), and per sensor with an active estimated block
//   factors    one small filled box per factor, labelled with the factor kind's kName, with one
//              edge to each distinct node whose blocks it uses; one grey box "prior K" per active
//              block with a prior, with one edge to its node
// A variable's label lists its active blocks that are fixed ("O [fix]"), or every active block
// with its value when `states` is set; a node with an active fixed block has a dashed outline.
// Node names are those of print() (tree_io.hpp): kind letter + id, "prior <node> <key>" for priors.
//
// Minimal use:
//   std::ofstream f(dot_file);
//   tree::writeDot(f, est.tree(), {.states = true});       // then: dot -Tsvg graph.dot > graph.svg
//
// Invariants: the output depends only on the tree's content: each section (frames, captures,
// landmarks, sensors, factors, priors) is written in id order (sensors in index order), never in
// pool slot order; every edge's ends are nodes declared before it.
//
// WARNING
//  * A sensor whose active blocks are all fixed is a constant of its factors: no node and no edge,
//    unless `fixed_sensors` is set.
//  * Inactive blocks (no factor uses them) are not drawn: they do not reach the solver.
#pragma once

#include <wolfpack/tree/tree.hpp>
#include <wolfpack/tree/tree_io.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace wolfpack::tree {

struct DotOptions {
  bool states = false;         // every active block's value in its node's label
  bool fixed_sensors = false;  // also draw sensors whose active blocks are all fixed
};

namespace detail {
// Backslashes pass through: labels use DOT's "\n" line break (names come from kName literals).
inline std::string dotQuoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '\\';
    q += c;
  }
  return q + '"';
}

/// What a node's active blocks add to the graph.
struct DotBlocks {
  std::string label;                // "\n"-separated lines (DOT's escaped newline), one per shown block
  bool any_fixed = false;
  bool any_estimated = false;
  std::vector<std::string> priors;  // keys of the active blocks with a prior
};
template <class BlocksT>
DotBlocks dotBlocks(const BlocksT& blocks, const DotOptions& o) {
  DotBlocks d;
  blocks.forEach([&](auto k, auto key, const auto& block) {
    if (blocks.uses[k.value] == 0) return;
    const std::string name(decltype(key)::type::kName.view());
    (block.fixed() ? d.any_fixed : d.any_estimated) = true;
    if (block.hasPrior()) d.priors.push_back(name);
    if (block.fixed() || o.states)
      d.label += "\\n" + name + (block.fixed() ? " [fix]" : "") + (o.states ? " = " + vec(block.coeffs()) : std::string());
  });
  return d;
}

/// The sections of the graph, each sorted by id before it is written (priors by section, then id).
struct DotSections {
  using Items = std::vector<std::pair<std::uint64_t, std::string>>;
  Items variables[4];  // frames, captures, landmarks, sensors
  Items factors, priors;

  void variable(int section, std::uint32_t id, const std::string& node, std::string label, const DotBlocks& b,
                const std::string& extra = {}) {
    std::string s = "  " + dotQuoted(node) + " [label=" + dotQuoted(label + b.label) + (b.any_fixed ? ", style=dashed" : "") + "];\n" + extra;
    variables[section].emplace_back(id, std::move(s));
    for (const std::string& k : b.priors) {
      const std::string p = "prior " + node + ' ' + k;
      priors.emplace_back((std::uint64_t(section) << 32) | id, "  " + dotQuoted(p) + " [label=" + dotQuoted("prior " + k) +
                                  ", shape=box, style=filled, fillcolor=gray60, fontsize=8, width=0, height=0];\n  " +
                                  dotQuoted(p) + " -- " + dotQuoted(node) + ";\n");
    }
  }
  void write(std::ostream& os) {
    for (Items* items : {&variables[0], &variables[1], &variables[2], &variables[3], &factors, &priors}) {
      std::stable_sort(items->begin(), items->end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& item : *items) os << item.second;
    }
  }
};
}  // namespace detail

template <class C>
void writeDot(std::ostream& os, const Tree<C>& tree, const DotOptions& o = {}) {
  using TreeT = Tree<C>;
  enum : int { kFrames, kCaptures, kLandmarks, kSensors };
  detail::DotSections out;
  std::array<bool, TreeT::kNumSensors> sensor_drawn{};

  tree.framePool().forEach([&](auto h, const auto& f) {
    std::ostringstream label;
    label << detail::name(tree, TreeT::ref(h)) << "\\nt = " << std::fixed << std::setprecision(9) << f.t.seconds();
    out.variable(kFrames, f.id, detail::name(tree, TreeT::ref(h)), label.str(), detail::dotBlocks(f.blocks, o));
  });
  [&]<std::size_t... S>(std::index_sequence<S...>) {
    (tree.template captures<S>().forEach([&](auto h, const auto& c) {
      const detail::DotBlocks b = detail::dotBlocks(c.blocks, o);
      if (!b.any_fixed && !b.any_estimated) return;
      const std::string node = detail::name(tree, TreeT::ref(h));
      const std::string owner = "  " + detail::dotQuoted(node) + " -- " + detail::dotQuoted(detail::name(tree, TreeT::ref(c.frame))) +
                                " [style=dotted];\n";
      out.variable(kCaptures, c.id, node, node + " \"" + std::string(meta::At<S, typename C::Sensors>::kName.view()) + '"', b, owner);
    }), ...);
    ([&] {
      const detail::DotBlocks b = detail::dotBlocks(tree.template sensor<S>().blocks, o);
      sensor_drawn[S] = b.any_estimated || (o.fixed_sensors && b.any_fixed);
      if (!sensor_drawn[S]) return;
      const std::string node = detail::name(tree, TreeT::sensorRef(S));
      out.variable(kSensors, S, node, node + " \"" + std::string(meta::At<S, typename C::Sensors>::kName.view()) + '"', b);
    }(), ...);
  }(std::make_index_sequence<TreeT::kNumSensors>{});
  meta::forEach<typename C::LandmarkKinds>([&](auto t) {
    using L = typename decltype(t)::type;
    tree.template landmarks<L>().forEach([&](auto h, const auto& n) {
      const std::string node = detail::name(tree, TreeT::ref(h));
      std::string label = node + ' ' + detail::kindName<L>();
      if constexpr (requires { n.data.id; }) label += " id = " + std::to_string(n.data.id);
      out.variable(kLandmarks, n.id, node, label, detail::dotBlocks(n.blocks, o));
    });
  });
  meta::forEach<typename C::FactorKinds>([&](auto t) {
    using F = typename decltype(t)::type;
    tree.template factors<F>().forEach([&](auto h, const auto& n) {
      const std::string node = detail::dotQuoted(detail::name(tree, TreeT::ref(h)));
      std::string s = "  " + node + " [label=" + detail::dotQuoted(detail::kindName<F>()) +
                      ", shape=box, style=filled, fillcolor=black, fontcolor=white, fontsize=8, width=0, height=0];\n";
      for (std::size_t p = 0; p < n.owner.size(); ++p) {
        const NodeRef& r = n.owner[p];
        const bool first = std::find(n.owner.begin(), n.owner.begin() + p, r) == n.owner.begin() + p;
        if (first && (r.kind != NodeKind::kSensor || sensor_drawn[r.type]))
          s += "  " + node + " -- " + detail::dotQuoted(detail::name(tree, r)) + ";\n";
      }
      out.factors.emplace_back(n.id, std::move(s));
    });
  });

  os << "graph wolf {\n";
  out.write(os);
  os << "}\n";
}

}  // namespace wolfpack::tree
