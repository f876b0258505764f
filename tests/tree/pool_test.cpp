// tree::Pool: stable addresses, stale handles refused, random insert/remove cycles consistent with a
// reference model, flat memory under a sliding use.
#include <wolfpack/state/state_block.hpp>
#include <wolfpack/lie/so3.hpp>
#include <wolfpack/tree/pool.hpp>

#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <vector>

using namespace wolfpack;

namespace {
struct Node {
  int id;
  StateBlock<lie::SO3d> block;  // neither copyable nor movable: the pool must construct it in place
  explicit Node(int i) : id(i) {}
};
}  // namespace

TEST_CASE("tree: pool handles resolve until erased, addresses never move", "[tree][pool]") {
  tree::Pool<Node, 4> pool;
  std::vector<tree::Handle<Node>> hs;
  std::vector<const Node*> addresses;
  for (int i = 0; i < 10; ++i) {
    hs.push_back(pool.emplace(i));
    addresses.push_back(pool.get(hs.back()));
  }
  CHECK(pool.size() == 10);
  for (int i = 0; i < 10; ++i) CHECK(pool.get(hs[i]) == addresses[i]);  // 3 chunks later: same place
  CHECK(pool.erase(hs[3]));
  CHECK_FALSE(pool.erase(hs[3]));  // twice: refused
  CHECK(pool.get(hs[3]) == nullptr);
  const auto h_new = pool.emplace(99);  // reuses slot 3 with a new generation
  CHECK(h_new.index == hs[3].index);
  CHECK(pool.get(hs[3]) == nullptr);  // the stale handle does not reach the new node
  CHECK(pool.get(h_new)->id == 99);
  CHECK(pool.get(tree::Handle<Node>{}) == nullptr);
  CHECK(pool.size() == 10);
  int visited = 0;
  pool.forEach([&](tree::Handle<Node> h, Node& n) {
    CHECK(pool.get(h) == &n);
    ++visited;
  });
  CHECK(visited == 10);
  pool.clear();
  CHECK(pool.empty());
  CHECK(pool.get(h_new) == nullptr);
}

TEST_CASE("tree: pool random insert/erase cycles agree with a reference map", "[tree][pool]") {
  tree::Pool<Node, 16> pool;
  std::map<int, tree::Handle<Node>> live;  // id → handle
  std::vector<tree::Handle<Node>> dead;
  std::mt19937 rng(5);
  int next = 0;
  for (int step = 0; step < 20000; ++step) {
    if (live.empty() || rng() % 3 != 0) {
      live[next] = pool.emplace(next);
      ++next;
    } else {
      auto it = live.begin();
      std::advance(it, rng() % live.size());
      REQUIRE(pool.erase(it->second));
      dead.push_back(it->second);
      live.erase(it);
    }
    if (step % 1000 == 0) {
      REQUIRE(pool.size() == live.size());
      for (auto& [id, h] : live) REQUIRE(pool.get(h)->id == id);
      for (auto& h : dead) REQUIRE(pool.get(h) == nullptr);
    }
  }
}

TEST_CASE("tree: pool memory stays flat under a sliding window of 1e5 nodes", "[tree][pool]") {
  tree::Pool<Node> pool;
  std::vector<tree::Handle<Node>> window;
  for (int i = 0; i < 100000; ++i) {
    window.push_back(pool.emplace(i));
    if (window.size() > 10) {
      REQUIRE(pool.erase(window.front()));
      window.erase(window.begin());
    }
  }
  CHECK(pool.size() == 10);
  CHECK(pool.capacity() <= 64);  // one chunk: freed slots are reused
}
