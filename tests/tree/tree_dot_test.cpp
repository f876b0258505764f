// writeDot: the factor graph of a small tree, checked by structure (nodes, edges, styles, order)
// since graphviz is not installed to render it.
#include "support/time.hpp"

#include "tree/tree_fixtures.hpp"

#include <wolfpack/tree/tree_dot.hpp>

#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace wolfpack::test {
namespace {
using treefx::Tree;
using tree::NodeRef;
using FrameH = tree::Handle<Tree::FrameT>;

/// The DOT text split into declared nodes (name → attribute list, in order) and edges.
struct Dot {
  std::vector<std::string> order;
  std::map<std::string, std::string> nodes;
  std::vector<std::pair<std::string, std::string>> edges;  // (from, to), solid (factor) edges
  std::vector<std::pair<std::string, std::string>> owned;  // dotted capture → frame edges
  std::vector<std::string> undeclared;                     // edge ends not declared before the edge
};
// The quoted name at line[pos] (a '"', a non-empty name, a '"'); pos moves past it. Empty if none.
std::string quoted(const std::string& line, std::size_t& pos) {
  if (pos >= line.size() || line[pos] != '"') return {};
  const std::size_t end = line.find('"', pos + 1);
  if (end == std::string::npos || end == pos + 1) return {};
  std::string name = line.substr(pos + 1, end - pos - 1);
  pos = end + 1;
  return name;
}
Dot parse(const std::string& text) {
  REQUIRE(text.rfind("graph wolf {\n", 0) == 0);
  REQUIRE(text.size() >= 2);
  REQUIRE(text.substr(text.size() - 2) == "}\n");
  // Parsed by hand: <regex> trips GCC 12's -Wmaybe-uninitialized (inside std::function) in the
  // sanitizer build's -O1, which -Werror turns into a build failure.
  Dot d;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    if (line == "}") break;
    std::size_t pos = 2;
    const std::string a = line.rfind("  \"", 0) == 0 ? quoted(line, pos) : std::string();
    const std::string rest = a.empty() ? std::string() : line.substr(pos);
    if (rest.rfind(" [label=", 0) == 0 && rest.ends_with("];")) {
      REQUIRE(d.nodes.emplace(a, rest.substr(2, rest.size() - 4)).second);  // each node declared once
      d.order.push_back(a);
    } else if (rest.rfind(" -- \"", 0) == 0) {
      pos += 4;
      const std::string b = quoted(line, pos);
      const std::string tail = line.substr(pos);
      if (b.empty() || (tail != ";" && tail != " [style=dotted];")) FAIL("not an edge line: " << line);
      for (const std::string& end : {a, b})
        if (!d.nodes.count(end)) d.undeclared.push_back(end);
      (tail == ";" ? d.edges : d.owned).emplace_back(a, b);
    } else {
      FAIL("not a node or edge line: " << line);
    }
  }
  CHECK_FALSE(std::getline(in, line));  // nothing after the closing brace
  return d;
}
std::set<std::string> neighbours(const Dot& d, const std::string& factor) {
  std::set<std::string> s;
  for (const auto& [a, b] : d.edges)
    if (a == factor) s.insert(b);
  return s;
}
std::string dot(const Tree& t, tree::DotOptions o = {}) {
  std::ostringstream s;
  tree::writeDot(s, t, o);
  return s.str();
}

// Between(F0, F1), Between(F1, F2), Observation(F1, S1, L0), Drift(F1, C, F2, C) with the drift
// sensor's captures C at F1 and F2; F0's P fixed, a prior on F2's O.
struct World {
  Tree t;
  FrameH f0 = t.addFrame(at(0)), f1 = t.addFrame(at(1)), f2 = t.addFrame(at(2));
  World() {
    between(f0, f1);
    between(f1, f2);
    auto lm = t.addLandmark(treefx::Point{7});
    auto rb = t.addCapture<1>(f1, at(1));
    auto z = t.addFeature(Tree::ref(rb), Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity());
    REQUIRE_FALSE(t.addFactor<1>(z, treefx::Observation{}, {.frames = {f1}, .landmark = Tree::ref(lm)}).null());
    auto d1 = t.addCapture<2>(f1, at(1)), d2 = t.addCapture<2>(f2, at(2));
    auto zd = t.addFeature(Tree::ref(d2), Eigen::Vector4d::Zero(), Eigen::Matrix4d::Identity());
    REQUIRE_FALSE(t.addFactor<2>(zd, treefx::Drift{}, {.frames = {f1, f2}, .captures = {Tree::ref(d1), Tree::ref(d2)}}).null());
    t.setFixed(Tree::ref(f0), meta::IndexOf<key::P, Tree::FrameKeys>, true);
    t.setBlock(Tree::ref(f2), meta::IndexOf<key::O, Tree::FrameKeys>, [](auto& b) {
      using B = std::remove_cvref_t<decltype(b)>;
      REQUIRE(b.setPrior(B::Group::identity(), B::Covariance::Identity()) == PriorStatus::kOk);
    }, tree::Event::Type::kBlockPrior);
    REQUIRE(t.check().ok());
  }
  void between(FrameH a, FrameH b) {
    auto cap = t.addCapture<0>(b, t.frame(b)->t);
    auto feat = t.addFeature(Tree::ref(cap), Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
    REQUIRE_FALSE(t.addFactor<0>(feat, treefx::Between{}, {.frames = {a, b}}).null());
  }
};

}  // namespace

TEST_CASE("tree dot: one node per keyframe, landmark, dynamic-block capture, estimated sensor, factor and prior") {
  World w;
  const Dot d = parse(dot(w.t));
  CHECK(d.undeclared.empty());
  // Frames, captures, landmarks, sensors, factors, priors, each in id order. The odometry and rb
  // captures own no block; the odometry and drift sensors have no static block.
  CHECK(d.order == std::vector<std::string>{"F0", "F1", "F2", "C3", "C4", "L0", "S1", "X0", "X1", "X2", "X3", "prior F2 O"});
  CHECK(d.edges.size() == 2 + 2 + 3 + 4 + 1);
  CHECK(neighbours(d, "X0") == std::set<std::string>{"F0", "F1"});
  CHECK(neighbours(d, "X1") == std::set<std::string>{"F1", "F2"});
  CHECK(neighbours(d, "X2") == std::set<std::string>{"F1", "S1", "L0"});
  CHECK(neighbours(d, "X3") == std::set<std::string>{"F1", "C3", "F2", "C4"});  // F1 and F2 once each
  CHECK(neighbours(d, "prior F2 O") == std::set<std::string>{"F2"});
  CHECK(d.owned == std::vector<std::pair<std::string, std::string>>{{"C3", "F1"}, {"C4", "F2"}});

  CHECK(d.nodes.at("X0").find("label=\"Between\"") == 0);
  CHECK(d.nodes.at("X2").find("label=\"Observation\"") == 0);
  CHECK(d.nodes.at("X3").find("style=filled") != std::string::npos);
  CHECK(d.nodes.at("prior F2 O").find("label=\"prior O\"") == 0);
  CHECK(d.nodes.at("L0") == "label=\"L0 Point id = 7\"");
  CHECK(d.nodes.at("S1") == "label=\"S1 \\\"rb\\\"\"");
  CHECK(d.nodes.at("C3") == "label=\"C3 \\\"drift\\\"\"");
  // The fixed block: named in the label, dashed outline; no other variable is dashed.
  CHECK(d.nodes.at("F0") == "label=\"F0\\nt = 0.000000000\\nP [fix]\", style=dashed");
  CHECK(d.nodes.at("F1") == "label=\"F1\\nt = 1.000000000\"");
  for (const char* n : {"F1", "F2", "C3", "C4", "L0", "S1"}) CHECK(d.nodes.at(n).find("dashed") == std::string::npos);
}

TEST_CASE("tree dot: states adds every active block's value, an inactive block is never shown") {
  World w;
  const Dot d = parse(dot(w.t, {.states = true}));
  CHECK(d.nodes.at("F0") == "label=\"F0\\nt = 0.000000000\\nP [fix] = (0, 0)\\nO = (1, 0)\", style=dashed");  // O as (cos, sin)
  CHECK(d.nodes.at("C3") == "label=\"C3 \\\"drift\\\"\\nI = (0, 0)\"");
  CHECK(d.nodes.at("F1").find("V") == std::string::npos);  // a frame key no factor uses
}

TEST_CASE("tree dot: a sensor with only fixed active blocks is a constant, drawn only with fixed_sensors") {
  World w;
  w.t.setFixed(Tree::sensorRef(1), meta::IndexOf<key::ExtrinsicP, treefx::RbSensor::StaticKeys>, true);
  const Dot d = parse(dot(w.t));
  CHECK(d.nodes.count("S1") == 0);
  CHECK(neighbours(d, "X2") == std::set<std::string>{"F1", "L0"});
  CHECK(d.undeclared.empty());

  const Dot all = parse(dot(w.t, {.fixed_sensors = true}));
  CHECK(all.nodes.at("S1") == "label=\"S1 \\\"rb\\\"\\nPs [fix]\", style=dashed");
  CHECK(neighbours(all, "X2") == std::set<std::string>{"F1", "S1", "L0"});
}

TEST_CASE("tree dot: nodes are written in id order, not in pool slot order") {
  World w;
  REQUIRE(w.t.remove(Tree::ref(w.f0)));         // frees F0's slot and its factor X0's
  const FrameH f3 = w.t.addFrame(at(3));        // F3, in slot 0
  w.between(w.f2, f3);                          // X4, in X0's slot
  REQUIRE(w.t.framePool().capacity() == 3);     // the slots were reused
  const std::string text = dot(w.t);
  const Dot d = parse(text);
  CHECK(d.undeclared.empty());
  CHECK(d.order == std::vector<std::string>{"F1", "F2", "F3", "C3", "C4", "L0", "S1", "X1", "X2", "X3", "X4", "prior F2 O"});
  CHECK(neighbours(d, "X4") == std::set<std::string>{"F2", "F3"});
  CHECK(dot(w.t) == text);  // writing changes nothing
}

TEST_CASE("tree dot: an empty tree is an empty graph") {
  Tree t;
  CHECK(dot(t) == "graph wolf {\n}\n");
}

}  // namespace wolfpack::test
