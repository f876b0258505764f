// The tree: links both ways, activation, removal cascades and pruning, check() after thousands of
// random insertions and removals.
#include "support/time.hpp"

#include "tree/tree_fixtures.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <deque>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace wolfpack::test {
namespace {
using treefx::Tree;
using tree::NodeKind;
using tree::NodeRef;

std::string problems(const tree::CheckReport& r) {
  std::string s;
  for (const auto& p : r.problems) s += p + "\n";
  return s;
}

// A factor between frames a and b with a capture of the odometry sensor at b.
NodeRef addBetween(Tree& t, tree::Handle<Tree::FrameT> a, tree::Handle<Tree::FrameT> b) {
  auto cap = t.addCapture<0>(b, t.frame(b)->t);
  auto feat = t.addFeature(Tree::ref(cap), Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  return Tree::ref(t.addFactor<0>(feat, treefx::Between{}, {.frames = {a, b}}));
}

}  // namespace

TEST_CASE("tree: a factor activates exactly its blocks and links both ways") {
  Tree t;
  auto f0 = t.addFrame(at(0)), f1 = t.addFrame(at(1));
  CHECK(t.addFrame(at(1)) == f1);  // one keyframe per stamp
  CHECK_FALSE(t.frame(f0)->blocks.active<key::P>());
  const NodeRef fac = addBetween(t, f0, f1);
  REQUIRE_FALSE(fac.null());
  CHECK(t.frame(f0)->blocks.active<key::P>());
  CHECK(t.frame(f0)->blocks.active<key::O>());
  CHECK_FALSE(t.frame(f0)->blocks.active<key::V>());  // V is a frame key, but nobody uses it yet
  CHECK(t.frame(f0)->constrained_by == std::vector<NodeRef>{fac});
  CHECK(t.frame(f1)->constrained_by == std::vector<NodeRef>{fac});
  CHECK(t.frame(f1)->captures.size() == 1);
  const auto ev = t.takeEvents();
  // 4 blocks added, then the factor.
  REQUIRE(ev.size() == 5);
  for (int k = 0; k < 4; ++k) CHECK(ev[k].type == tree::Event::Type::kBlockAdded);
  CHECK(ev[4].type == tree::Event::Type::kFactorAdded);
  const auto* n = t.factor(fac.as<Tree::FactorT<treefx::Between>>());
  REQUIRE(n != nullptr);
  CHECK(n->data[0] == t.frame(f0)->blocks.state.get<key::P>().data());
  CHECK(n->data[3] == t.frame(f1)->blocks.state.get<key::O>().data());
  CHECK(t.check().ok());
}

TEST_CASE("tree: removing a frame removes its captures, features, factors and the factors constraining it") {
  Tree t;
  auto f0 = t.addFrame(at(0)), f1 = t.addFrame(at(1)), f2 = t.addFrame(at(2));
  addBetween(t, f0, f1);
  addBetween(t, f1, f2);
  auto lm = t.addLandmark(treefx::Point{7});
  auto cap = t.addCapture<1>(f1, at(1));
  auto feat = t.addFeature(Tree::ref(cap), Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity());
  const NodeRef obs = Tree::ref(t.addFactor<1>(feat, treefx::Observation{}, {.frames = {f1}, .landmark = Tree::ref(lm)}));
  REQUIRE_FALSE(obs.null());
  CHECK(t.sensor<1>().blocks.active<key::ExtrinsicP>());
  CHECK(t.landmark(lm)->constrained_by == std::vector<NodeRef>{obs});
  t.clearEvents();

  REQUIRE(t.remove(Tree::ref(f1)));
  INFO(problems(t.check()));
  CHECK(t.check().ok());
  CHECK(t.numFrames() == 2);
  CHECK(t.factors<treefx::Between>().size() == 0);  // both motion factors touched f1
  CHECK(t.factors<treefx::Observation>().size() == 0);
  CHECK(t.captures<0>().size() == 1);  // the capture at f2 stays (its factor is gone)
  CHECK(t.captures<1>().size() == 0);
  CHECK(t.featurePool().size() == 1);
  CHECK(t.landmark(lm)->constrained_by.empty());
  CHECK_FALSE(t.landmark(lm)->blocks.active<key::P>());
  CHECK_FALSE(t.sensor<1>().blocks.active<key::ExtrinsicP>());
  CHECK_FALSE(t.frame(f0)->blocks.active<key::P>());
  CHECK(t.frame(f1) == nullptr);
  CHECK_FALSE(t.remove(Tree::ref(f1)));  // a stale reference does nothing
  // Every block that was added is removed again, and both factors are reported.
  int removed_blocks = 0, removed_factors = 0;
  for (const auto& e : t.events()) {
    removed_blocks += e.type == tree::Event::Type::kBlockRemoved;
    removed_factors += e.type == tree::Event::Type::kFactorRemoved;
  }
  CHECK(removed_blocks == 2 + 2 + 2 + 1 + 1);  // f0 P,O · f1 P,O · f2 P,O · extrinsic · landmark
  CHECK(removed_factors == 3);
}

TEST_CASE("tree: a change log nobody drains stays the size of the live content, and still mirrors the tree") {
  Tree t;
  std::deque<tree::Handle<Tree::FrameT>> window{t.addFrame(at(0))};
  std::set<std::uint64_t> mirror_blocks;  // a back-end that drains once, half-way
  std::vector<NodeRef> mirror_factors;
  const auto drain = [&] {
    for (const tree::Event& e : t.takeEvents()) {
      using Type = tree::Event::Type;
      if (e.type == Type::kBlockAdded) CHECK(mirror_blocks.insert(e.serial).second);
      if (e.type == Type::kBlockRemoved) CHECK(mirror_blocks.erase(e.serial) == 1);
      if (e.type == Type::kFactorAdded) mirror_factors.push_back(e.node);
      if (e.type == Type::kFactorRemoved) {
        const auto it = std::find(mirror_factors.begin(), mirror_factors.end(), e.node);
        REQUIRE(it != mirror_factors.end());
        mirror_factors.erase(it);
      }
      if (e.type == Type::kBlockFixed) CHECK(mirror_blocks.count(e.serial) == 1);
    }
  };
  std::size_t longest = 0, longest_after_drain = 0, mirrored = 0;
  for (int k = 1; k <= 2000; ++k) {
    const auto f = t.addFrame(at(k));
    addBetween(t, window.back(), f);
    window.push_back(f);
    if (window.size() > 10) {
      REQUIRE(t.remove(Tree::ref(window.front())));
      window.pop_front();
    }
    t.setFixed(Tree::ref(window.front()), 0, true);  // the oldest's P, every keyframe: one change, not 2000
    std::size_t& longest_now = k <= 1000 ? longest : longest_after_drain;
    longest_now = std::max(longest_now, t.events().size());
    if (k == 1000) {
      drain();
      mirrored = mirror_blocks.size() + mirror_factors.size();
    }
  }
  // Undrained: at most 11 frames (22 blocks) and 10 factors live between two removals, plus one
  // fixed flag. After a drain, also the removals of what the mirror then had (once each).
  CHECK(longest <= 33);
  CHECK(mirrored == 29);
  CHECK(longest_after_drain <= 33 + mirrored);
  drain();
  std::set<std::uint64_t> live;
  for (const auto& f : window)
    for (std::size_t key = 0; key < 2; ++key) live.insert(t.serialOf(Tree::ref(f), key));
  CHECK(mirror_blocks == live);
  CHECK(mirror_factors.size() == t.factors<treefx::Between>().size());
  CHECK(t.check().ok());
}

TEST_CASE("tree: with pruning, removing the last factor climbs through empty parents") {
  Tree t;
  t.pruneEmptyParents(true);
  auto f0 = t.addFrame(at(0)), f1 = t.addFrame(at(1));
  const NodeRef fac = addBetween(t, f0, f1);
  REQUIRE(t.remove(fac));
  CHECK(t.featurePool().size() == 0);
  CHECK(t.captures<0>().size() == 0);
  CHECK(t.frame(f1) == nullptr);  // its only capture went, nothing constrains it
  CHECK(t.frame(f0) != nullptr);  // no capture ever hung from f0: not "left empty" by this removal
  CHECK(t.check().ok());
}

TEST_CASE("tree: dynamic parameters live in captures and a factor names the capture at each frame") {
  Tree t;
  auto f0 = t.addFrame(at(0)), f1 = t.addFrame(at(1));
  auto c0 = t.addCapture<2>(f0, at(0)), c1 = t.addCapture<2>(f1, at(1));
  auto feat = t.addFeature(Tree::ref(c1), Eigen::Vector4d::Zero(), Eigen::Matrix4d::Identity());
  // The wrong sensor's capture is refused, and nothing changes.
  auto other = t.addCapture<0>(f0, at(0));
  CHECK(t.addFactor<2>(feat, treefx::Drift{}, {.frames = {f0, f1}, .captures = {Tree::ref(other), Tree::ref(c1)}}).null());
  CHECK(t.check().ok());
  const NodeRef fac = Tree::ref(t.addFactor<2>(feat, treefx::Drift{}, {.frames = {f0, f1}, .captures = {Tree::ref(c0), Tree::ref(c1)}}));
  REQUIRE_FALSE(fac.null());
  CHECK(t.capture(c0)->blocks.active<key::Intrinsics<2>>());
  CHECK(t.capture(c0)->constrained_by == std::vector<NodeRef>{fac});
  CHECK(t.frame(f0)->blocks.active<key::P>());
  CHECK_FALSE(t.frame(f0)->blocks.active<key::O>());
  REQUIRE(t.remove(Tree::ref(c0)));  // a capture whose blocks a factor uses takes the factor along
  CHECK(t.factors<treefx::Drift>().size() == 0);
  CHECK(t.check().ok());
}

TEST_CASE("tree: thousands of random insertions and removals keep every link (check() after each)") {
  std::mt19937 rng(20261215);
  Tree t;
  std::vector<NodeRef> frames, captures, features, factors, landmarks;
  auto pick = [&](std::vector<NodeRef>& v) -> NodeRef {
    // Drop stale entries lazily; return a live one or null.
    while (!v.empty()) {
      std::uniform_int_distribution<std::size_t> d(0, v.size() - 1);
      const std::size_t i = d(rng);
      if (t.exists(v[i])) return v[i];
      v[i] = v.back();
      v.pop_back();
    }
    return {};
  };
  double clock = 0;
  int checks = 0, removals = 0, factors_made = 0;
  for (int cycle = 0; cycle < 3000; ++cycle) {
    t.pruneEmptyParents(cycle % 500 < 250);
    const int op = std::uniform_int_distribution<int>(0, 9)(rng);
    if (op <= 1) {
      frames.push_back(Tree::ref(t.addFrame(at(clock += 0.1))));
    } else if (op == 2) {
      landmarks.push_back(Tree::ref(t.addLandmark(treefx::Point{cycle})));
    } else if (op <= 5) {
      const NodeRef a = pick(frames), b = pick(frames);
      if (a.null() || b.null()) continue;
      const auto fa = a.as<Tree::FrameT>(), fb = b.as<Tree::FrameT>();
      const int kind = std::uniform_int_distribution<int>(0, 2)(rng);
      NodeRef made;
      if (kind == 0) {
        made = addBetween(t, fa, fb);
        captures.push_back(t.feature(t.factor(made.as<Tree::FactorT<treefx::Between>>())->feature)->capture);
      } else if (kind == 1) {
        const NodeRef lm = pick(landmarks);
        if (lm.null()) continue;
        auto cap = t.addCapture<1>(fb, t.frame(fb)->t);
        auto feat = t.addFeature(Tree::ref(cap), Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity());
        made = Tree::ref(t.addFactor<1>(feat, treefx::Observation{}, {.frames = {fb}, .landmark = lm}));
        captures.push_back(Tree::ref(cap));
      } else {
        auto ca = t.addCapture<2>(fa, t.frame(fa)->t), cb = t.addCapture<2>(fb, t.frame(fb)->t);
        auto feat = t.addFeature(Tree::ref(cb), Eigen::Vector4d::Zero(), Eigen::Matrix4d::Identity());
        made = Tree::ref(t.addFactor<2>(feat, treefx::Drift{}, {.frames = {fa, fb}, .captures = {Tree::ref(ca), Tree::ref(cb)}}));
        captures.push_back(Tree::ref(ca));
        captures.push_back(Tree::ref(cb));
      }
      REQUIRE_FALSE(made.null());
      ++factors_made;
      factors.push_back(made);
      t.visitFactor(made, [&](const auto& n) { features.push_back(Tree::ref(n.feature)); });
    } else {
      std::vector<NodeRef>* lists[] = {&frames, &captures, &features, &factors, &landmarks};
      const NodeRef victim = pick(*lists[std::uniform_int_distribution<int>(0, 4)(rng)]);
      if (victim.null()) continue;
      REQUIRE(t.remove(victim));
      CHECK_FALSE(t.exists(victim));
      ++removals;
    }
    const auto report = t.check();
    INFO("cycle " << cycle << "\n" << problems(report));
    REQUIRE(report.ok());
    ++checks;
  }
  CHECK(checks > 2500);
  CHECK(removals > 500);
  CHECK(factors_made > 500);
}

TEST_CASE("tree: check() reports a broken link") {
  Tree t;
  auto f0 = t.addFrame(at(0)), f1 = t.addFrame(at(1));
  addBetween(t, f0, f1);
  REQUIRE(t.check().ok());
  t.frame(f0)->constrained_by.clear();  // by hand, as no one should
  const auto report = t.check();
  REQUIRE_FALSE(report.ok());
  CHECK_THAT(report.problems.front(), Catch::Contains("does not list factor[0]"));
}

TEST_CASE("tree: frameNear and frameAtOrBefore find keyframes by time") {
  Tree t;
  auto f0 = t.addFrame(at(1.0)), f1 = t.addFrame(at(2.0));
  CHECK(t.frameNear(at(1.04), Duration::fromSeconds(0.05)) == f0);
  CHECK(t.frameNear(at(1.96), Duration::fromSeconds(0.05)) == f1);
  CHECK(t.frameNear(at(1.5), Duration::fromSeconds(0.05)).null());
  CHECK(t.frameAtOrBefore(at(1.5)) == f0);
  CHECK(t.frameAtOrBefore(at(0.5)).null());
  CHECK(t.firstFrame() == f0);
  CHECK(t.lastFrame() == f1);
}

}  // namespace wolfpack::test

namespace wolfpack::test {
TEST_CASE("tree: the frame-removal hook sees each keyframe once, with its last values, before it goes") {
  Tree t;
  std::vector<std::pair<std::int64_t, double>> seen;  // stamp, P.x at removal
  t.onFrameRemoval([&](const Tree::FrameT& f) {
    seen.emplace_back(f.t.ns(), f.blocks.state.get<key::P>().coeffs().x());
  });
  auto a = t.addFrame(at(1.0)), b = t.addFrame(at(2.0)), c = t.addFrame(at(3.0));
  static_cast<void>(addBetween(t, a, b));
  static_cast<void>(addBetween(t, b, c));
  t.frame(a)->blocks.state.get<key::P>().setValue(lie::R2d(Eigen::Vector2d(7.0, 0.0)));
  REQUIRE(t.remove(Tree::ref(a)));
  REQUIRE(seen.size() == 1);
  CHECK(seen[0] == std::pair<std::int64_t, double>(at(1.0).ns(), 7.0));
  CHECK_FALSE(t.remove(Tree::ref(a)));  // gone: not seen again
  REQUIRE(t.remove(Tree::ref(c)));
  CHECK(seen.size() == 2);
  t.onFrameRemoval({});  // no hook: removal still works
  REQUIRE(t.remove(Tree::ref(b)));
  CHECK(seen.size() == 2);
  CHECK(t.check().ok());
}
}  // namespace wolfpack::test
