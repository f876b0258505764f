// JoinQueue: time order, the oldest giving way, the four waits, and fn re-entering the queue.
#include <wolfpack/problem/join_queue.hpp>

#include <catch2/catch.hpp>

#include <vector>

namespace {

using wolfpack::Duration;
using wolfpack::JoinQueue;
using wolfpack::TimeStamp;

TimeStamp at(double s) { return TimeStamp::fromSeconds(s); }

std::vector<int> values(const JoinQueue<int, 4>& q) {
  std::vector<int> v;
  for (const auto& e : q.entries()) v.push_back(e.value);
  return v;
}

}  // namespace

TEST_CASE("join queue: entries in time order, equal stamps in arrival order", "[problem][join]") {
  JoinQueue<int, 4> q;
  CHECK_FALSE(q.push(at(2.0), 2));
  CHECK_FALSE(q.push(at(1.0), 1));
  CHECK_FALSE(q.push(at(2.0), 3));
  CHECK_FALSE(q.push(at(1.5), 4));
  CHECK(q.full());
  CHECK(values(q) == std::vector<int>{1, 4, 2, 3});
}

TEST_CASE("join queue: when full the oldest gives way, and push says so", "[problem][join]") {
  JoinQueue<int, 4> q;
  for (int i = 0; i < 4; ++i) CHECK_FALSE(q.push(at(i), i));
  CHECK(q.push(at(10.0), 10));
  CHECK(q.size() == 4);
  CHECK(values(q) == std::vector<int>{1, 2, 3, 10});
  // A datum older than everything waiting still enters: the oldest before it gave way.
  CHECK(q.push(at(0.5), 5));
  CHECK(values(q) == std::vector<int>{5, 2, 3, 10});
}

TEST_CASE("join queue: takeNear joins what lies within the tolerance, oldest first", "[problem][join]") {
  JoinQueue<int, 4> q;
  q.push(at(0.99), 1);
  q.push(at(1.00), 2);
  q.push(at(1.02), 3);
  q.push(at(2.00), 4);
  std::vector<int> joined;
  CHECK(q.takeNear(at(1.0), Duration::fromSeconds(0.01), [&](const auto& e) { joined.push_back(e.value); }) == 2);
  CHECK(joined == std::vector<int>{1, 2});
  CHECK(values(q) == std::vector<int>{3, 4});
  CHECK(q.takeNear(at(5.0), Duration::fromSeconds(0.01), [](const auto&) { FAIL("nothing is near 5 s"); }) == 0);
}

TEST_CASE("join queue: takeThrough releases everything at or before a stamp", "[problem][join]") {
  JoinQueue<int, 4> q;
  q.push(at(3.0), 3);
  q.push(at(1.0), 1);
  q.push(at(2.0), 2);
  std::vector<int> closed;
  CHECK(q.takeThrough(at(2.0), [&](const auto& e) { closed.push_back(e.value); }) == 2);
  CHECK(closed == std::vector<int>{1, 2});
  CHECK(values(q) == std::vector<int>{3});
}

TEST_CASE("join queue: fn may push and take again (each entry leaves before fn sees it)", "[problem][join]") {
  JoinQueue<int, 4> q;
  q.push(at(1.0), 1);
  q.push(at(2.0), 2);
  std::vector<int> seen;
  const std::size_t n = q.takeThrough(at(1.5), [&](const auto& e) {
    seen.push_back(e.value);
    CHECK(q.size() == 1);  // already removed
    if (e.value == 1) q.push(at(1.2), 12);  // re-entrant: stamped within reach, so taken too
  });
  CHECK(n == 2);
  CHECK(seen == std::vector<int>{1, 12});
  CHECK(values(q) == std::vector<int>{2});
}

TEST_CASE("join queue: dropIf and dropUnjoinable remove what no keyframe will join", "[problem][join]") {
  JoinQueue<int, 4> q;
  q.push(at(1.0), 1);
  q.push(at(2.0), 2);
  q.push(at(3.0), 3);
  CHECK(q.dropIf([](const auto& e) { return e.value == 2; }) == 1);
  CHECK(values(q) == std::vector<int>{1, 3});

  // The tree's part of the rule: its newest keyframe, and whether a keyframe lies near a stamp.
  struct Frame {
    TimeStamp t;
  };
  struct FakeTree {
    std::vector<Frame> frames;
    int lastFrame() const { return static_cast<int>(frames.size()) - 1; }
    const Frame* frame(int i) const { return i < 0 ? nullptr : &frames[static_cast<std::size_t>(i)]; }
    bool frameNear(TimeStamp t, Duration tol) const {
      for (const Frame& f : frames)
        if (abs(f.t - t) <= tol) return true;
      return false;
    }
  };
  const Duration tol = Duration::fromSeconds(0.01);
  CHECK(q.dropUnjoinable(FakeTree{}, tol) == 0);  // no keyframe yet: everything may still be joined
  // A keyframe at 1.0 exists (another processor's, of a tighter tolerance): that datum is not dropped.
  CHECK(q.dropUnjoinable(FakeTree{{Frame{at(1.0)}, Frame{at(2.5)}}}, tol) == 0);
  CHECK(q.dropUnjoinable(FakeTree{{Frame{at(2.5)}}}, tol) == 1);  // 1.0: older than 2.5 − tol, nothing near
  CHECK(values(q) == std::vector<int>{3});  // 3.0 lies ahead of the newest keyframe: it waits
}

// The header's "Minimal use" block, compiled and run (cmake/check_doc_snippets.cmake compares them).
TEST_CASE("doc snippet: problem/join_queue.hpp", "[problem][join][docs]") {
  using Measurement = double;
  const TimeStamp t = at(1.001), t_kf = at(1.0);
  const Measurement m = 4.2;
  const Duration tol = Duration::fromSeconds(0.005);
  const int kf = 7;
  std::size_t late = 0, joined = 0;
  std::vector<std::pair<int, Measurement>> factors;
  const auto join = [&](int frame, TimeStamp, Measurement value) { factors.emplace_back(frame, value); };
  // doc-snippet: include/wolfpack/problem/join_queue.hpp
  JoinQueue<Measurement, 16> waiting;
  if (waiting.push(t, m)) ++late;                        // full: the oldest waiting datum gave way
  joined += waiting.takeNear(t_kf, tol, [&](const auto& e) { join(kf, e.t, e.value); });
  // doc-snippet-end
  CHECK(late == 0);
  CHECK(joined == 1);
  CHECK(factors == std::vector<std::pair<int, Measurement>>{{7, 4.2}});
  CHECK(waiting.empty());
}
