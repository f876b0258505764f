// wolfpack/tree/tree_io.hpp — the tree printed as WOLF prints it.
//
// What: print(os, tree, {.depth, .states, .flags, .constrained_by}) writes Hardware (sensors and
// their processors), Trajectory (keyframes → captures → features → factors) and Map (landmarks):
//   depth 0  counts only          depth 1  + sensors, keyframes, landmarks
//   depth 2  + captures            depth 3  + features       depth 4  + factors
// `states` adds each active block's value, `flags` marks blocks est(imated) / fix(ed) and
// inactive ones, `constrained_by` lists the factors constraining each node. A motion capture
// prints its buffer size, delta and calibration. Node names are kind letter + id:
// S sensor, F frame, C capture, f feature, X factor, L landmark, then the node's id (nodes.hpp).
//
// Minimal use:
//   tree::print(std::cout, est.tree(), {.depth = 4, .states = true});
#pragma once

#include <wolfpack/tree/tree.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>

namespace wolfpack::tree {

struct PrintOptions {
  int depth = 4;
  bool states = false;
  bool flags = true;
  bool constrained_by = false;
};

namespace detail {
template <class TreeT>
std::string name(const TreeT& tree, const NodeRef& r) {
  static constexpr char kLetter[] = {'F', 'C', 'f', 'X', 'L', 'S'};
  return std::string(1, kLetter[static_cast<int>(r.kind)]) + std::to_string(tree.idOf(r));
}
inline std::string vec(const Eigen::VectorXd& v) {
  std::ostringstream s;
  s << std::setprecision(4) << '(';
  for (Eigen::Index i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << ')';
  return s.str();
}
template <class T>
std::string kindName() {
  if constexpr (requires { T::kName; })
    return std::string(T::kName.view());
  else
    return "?";
}

template <class BlocksT>
void printBlocks(std::ostream& os, const BlocksT& blocks, const PrintOptions& o) {
  blocks.forEach([&](auto k, auto key, const auto& block) {
    using K = typename decltype(key)::type;
    const bool active = blocks.uses[k.value] > 0;
    if (!o.flags && !active) return;
    os << ' ' << K::kName.view();
    if (o.flags) os << (active ? (block.fixed() ? "[fix]" : "[est]") : "[off]") << (block.hasPrior() ? "+prior" : "");
    if (o.states && active) os << " = " << vec(block.coeffs());
  });
}
template <class TreeT>
void printBy(std::ostream& os, const TreeT& tree, const std::vector<NodeRef>& by, const PrintOptions& o, const std::string& indent) {
  if (!o.constrained_by || by.empty()) return;
  os << indent << "  <-- ";
  for (const NodeRef& f : by) os << name(tree, f) << ' ';
  os << '\n';
}
}  // namespace detail

template <class C>
void print(std::ostream& os, const Tree<C>& tree, const PrintOptions& o = {}) {
  using TreeT = Tree<C>;
  using FrameT = typename TreeT::FrameT;
  std::size_t captures = 0, factors = 0, landmarks = 0;
  [&]<std::size_t... S>(std::index_sequence<S...>) {
    ((captures += tree.template captures<S>().size()), ...);
  }(std::make_index_sequence<TreeT::kNumSensors>{});
  meta::forEach<typename C::FactorKinds>([&](auto t) { factors += tree.template factors<typename decltype(t)::type>().size(); });
  meta::forEach<typename C::LandmarkKinds>([&](auto t) { landmarks += tree.template landmarks<typename decltype(t)::type>().size(); });
  os << "Wolf tree: " << TreeT::kNumSensors << " sensors, " << tree.numFrames() << " keyframes, " << captures
     << " captures, " << tree.featurePool().size() << " features, " << factors << " factors, " << landmarks << " landmarks\n";
  if (o.depth < 1) return;

  os << "Hardware\n";
  [&]<std::size_t... S>(std::index_sequence<S...>) {
    (([&] {
       using Sen = meta::At<S, typename C::Sensors>;
       const auto& node = tree.template sensor<S>();
       os << "  " << detail::name(tree, TreeT::sensorRef(S)) << " \"" << Sen::kName.view() << "\"";
       detail::printBlocks(os, node.blocks, o);
       os << '\n';
       detail::printBy(os, tree, node.constrained_by, o, "  ");
       meta::forEach<typename Sen::ProcessorList>([&](auto p) { os << "    Prc \"" << detail::kindName<typename decltype(p)::type>() << "\"\n"; });
     }()),
     ...);
  }(std::make_index_sequence<TreeT::kNumSensors>{});

  os << "Trajectory\n";
  for (const auto& [ns, h] : tree.trajectory()) {
    const FrameT& f = *tree.frame(h);
    const NodeRef fr = TreeT::ref(h);
    os << "  " << detail::name(tree, fr) << " t = " << std::fixed << std::setprecision(9) << f.t.seconds() << std::defaultfloat;
    detail::printBlocks(os, f.blocks, o);
    os << '\n';
    detail::printBy(os, tree, f.constrained_by, o, "  ");
    if (o.depth < 2) continue;
    for (const NodeRef& c : f.captures) {
      tree.withCapture(c, [&](const auto& cap) {
        using Cap = std::remove_cvref_t<decltype(cap)>;
        os << "    " << detail::name(tree, c) << " \"" << meta::At<Cap::kSensor, typename C::Sensors>::kName.view() << "\"";
        detail::printBlocks(os, cap.blocks, o);
        if (cap.motion.present())
          os << " buffer = " << cap.motion.buffer_size << " delta = " << detail::vec(cap.motion.delta)
             << (cap.motion.calib.size() ? " calib = " + detail::vec(cap.motion.calib) : std::string());
        os << '\n';
        detail::printBy(os, tree, cap.constrained_by, o, "    ");
        if (o.depth < 3) return;
        for (const Handle<Feature>& fh : cap.features) {
          const Feature& ft = *tree.feature(fh);
          os << "      " << detail::name(tree, TreeT::ref(fh)) << " z = " << detail::vec(ft.measurement) << '\n';
          if (o.depth < 4) continue;
          for (const NodeRef& x : ft.factors) {
            tree.visitFactor(x, [&](const auto& n) {
              using F = std::remove_cvref_t<decltype(n.factor)>;
              os << "        " << detail::name(tree, x) << ' ' << detail::kindName<F>() << " -->";
              for (std::size_t p = 0; p < n.owner.size(); ++p)
                if (std::find(n.owner.begin(), n.owner.begin() + p, n.owner[p]) == n.owner.begin() + p) os << ' ' << detail::name(tree, n.owner[p]);
              os << '\n';
            });
          }
        }
      });
    }
  }

  os << "Map\n";
  meta::forEach<typename C::LandmarkKinds>([&](auto t) {
    using L = typename decltype(t)::type;
    tree.template landmarks<L>().forEach([&](auto h, const auto& n) {
      const NodeRef r = TreeT::ref(h);
      os << "  " << detail::name(tree, r) << ' ' << detail::kindName<L>();
      if constexpr (requires { n.data.id; }) os << " id = " << n.data.id;
      detail::printBlocks(os, n.blocks, o);
      os << '\n';
      detail::printBy(os, tree, n.constrained_by, o, "  ");
    });
  });

  // Factors that hang from no feature: the marginalization priors.
  bool header = false;
  meta::forEach<typename C::FactorKinds>([&](auto t) {
    using F = typename decltype(t)::type;
    if constexpr (requires { F::kRunTimePlaces; }) {
      tree.template factors<F>().forEach([&](auto h, const auto& n) {
        if (!header) os << "Priors\n", header = true;
        os << "  " << detail::name(tree, TreeT::ref(h)) << ' ' << detail::kindName<F>() << " rank " << n.factor.residualSize()
           << " -->";
        for (std::size_t p = 0; p < n.owner.size(); ++p) os << ' ' << detail::name(tree, n.owner[p]) << '.' << n.key[p];
        os << '\n';
      });
    }
  });
}

}  // namespace wolfpack::tree
