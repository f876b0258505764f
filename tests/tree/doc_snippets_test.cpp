// The tree/ headers' "Minimal use" blocks, compiled and run: the text between the markers is the
// header's (cmake/check_doc_snippets.cmake compares them), the checks after it say what it promises.
#include "tree/tree_fixtures.hpp"

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/tree/pool.hpp>
#include <wolfpack/tree/tree.hpp>
#include <wolfpack/tree/tree_check.hpp>

#include <catch2/catch.hpp>

#include <cassert>
#include <iostream>
#include <string>

namespace tree_docs {
using namespace wolfpack;
using test::treefx::Between;
using test::treefx::C;

struct Item {
  double value;
  std::string name;
  bool seen = false;
  Item(double v, std::string n) : value(v), name(std::move(n)) {}
};
// factor/factor.hpp's block (the layer below the tree; the tree tests compile it).
// doc-snippet: include/wolfpack/factor/factor.hpp
struct AbsolutePosition : FactorOn<Space2d, 2, FrameBlock<key::P>> {
  Eigen::Vector2d z; Eigen::Matrix2d sqrt_info;
  bool operator()(const lie::Map<const lie::R2d>& p, Residual& r, Jacobian<lie::R2d>* J) const {
    r = sqrt_info * (p.coeffs() - z);
    if (J) *J = sqrt_info;
    return true;
  }
};
// doc-snippet-end
}  // namespace tree_docs

using namespace tree_docs;

TEST_CASE("doc snippet: factor/factor.hpp", "[tree][docs]") {
  AbsolutePosition f;
  f.z = Eigen::Vector2d(1.0, 2.0);
  f.sqrt_info = Eigen::Matrix2d::Identity() * 10.0;
  const double at_truth[2] = {1.0, 2.0}, off[2] = {1.1, 2.0};
  AbsolutePosition::Residual r;
  AbsolutePosition::Jacobian<lie::R2d> J;
  REQUIRE(f(lie::Map<const lie::R2d>(at_truth), r, &J));
  CHECK(r.norm() == 0.0);
  CHECK(J == f.sqrt_info);
  REQUIRE(f(lie::Map<const lie::R2d>(off), r, nullptr));
  CHECK(r.isApprox(Eigen::Vector2d(1.0, 0.0)));
}

TEST_CASE("doc snippet: tree/tree.hpp and tree/tree_check.hpp", "[tree][docs]") {
  const TimeStamp t0 = TimeStamp::fromSeconds(1.0), t1 = TimeStamp::fromSeconds(2.0);
  const Eigen::VectorXd z = Eigen::Vector3d(1.0, 0.0, 0.1);
  const Eigen::MatrixXd cov = Eigen::Matrix3d::Identity() * 0.01;
  // doc-snippet: include/wolfpack/tree/tree.hpp
  tree::Tree<C> tree;                                  // C: a Composition (problem/composition.hpp)
  auto kf0 = tree.addFrame(t0), kf1 = tree.addFrame(t1);
  auto cap = tree.addCapture<0>(kf1, t1);              // sensor 0's data at kf1
  auto feat = tree.addFeature(tree.ref(cap), z, cov);
  auto fac = tree.addFactor<0>(feat, Between{}, {.frames = {kf0, kf1}});   // Between: one of C's factors
  tree.remove(tree.ref(kf0));    // its captures, features, factors, and the factors constraining it
  assert(tree.check().ok());
  // doc-snippet-end
  CHECK_FALSE(fac.null());
  CHECK_FALSE(tree.exists(tree.ref(fac)));  // it constrained kf0
  CHECK(tree.exists(tree.ref(kf1)));
  CHECK(tree.exists(tree.ref(feat)));      // the feature stays: pruneEmptyParents is off
  // doc-snippet: include/wolfpack/tree/tree_check.hpp
  const tree::CheckReport r = tree.check();
  if (!r.ok()) for (const std::string& p : r.problems) std::cerr << p << '\n';
  // doc-snippet-end
  CHECK(r.ok());
}

TEST_CASE("doc snippet: tree/pool.hpp", "[tree][docs]") {
  // doc-snippet: include/wolfpack/tree/pool.hpp
  tree::Pool<Item> items;
  tree::Handle<Item> h = items.emplace(1.5, "a");   // constructs Item(1.5, "a") in place
  if (Item* it = items.get(h)) it->value = 2.0;     // nullptr once erased
  items.forEach([](tree::Handle<Item>, Item& it) { it.seen = true; });   // in slot order
  items.erase(h);                                   // h and its copies are stale now
  // doc-snippet-end
  CHECK(items.get(h) == nullptr);
  CHECK(items.size() == 0);
  const auto h2 = items.emplace(3.0, "b");
  REQUIRE(items.get(h2) != nullptr);
  CHECK_FALSE(items.get(h2)->seen);
  CHECK(items.get(h) == nullptr);  // the slot is reused, the old handle stays stale
}
