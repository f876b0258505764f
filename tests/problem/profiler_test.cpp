// Profiler: exact statistics of known durations, what happens beyond capacity, ScopedTimer, the
// printed table, and no heap allocation when recording. This executable owns the global operator
// new (tests/support/counting_allocator.hpp).
#include "support/counting_allocator.hpp"  // this executable's global operator new (one TU only)

#include <wolfpack/problem/profiler.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace wolfpack::test {
namespace {

using std::chrono::microseconds;
using std::chrono::nanoseconds;

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

}  // namespace

TEST_CASE("profiler: known durations give exact count, total, mean, median, p99 and max") {
  Profiler prof(1000);
  const auto a = prof.add("a"), b = prof.add("b");
  CHECK(prof.add("empty").index == 2);  // handles are registration indices
  std::vector<int> us(100);
  std::iota(us.begin(), us.end(), 1);  // 1 … 100 µs, recorded shuffled
  std::shuffle(us.begin(), us.end(), std::mt19937(7));
  for (int u : us) prof.record(a, microseconds(u));
  prof.record(b, nanoseconds(7));

  const auto s = prof.summary();
  REQUIRE(s.size() == 3);
  CHECK(s[0].name == "a");
  CHECK(s[0].count == 100);
  CHECK(s[0].stored == 100);
  CHECK(s[0].total == microseconds(5050));
  CHECK(s[0].mean == nanoseconds(50500));
  CHECK(s[0].median == microseconds(50));  // nearest rank: the 50th smallest of 100
  CHECK(s[0].p99 == microseconds(99));     // the 99th smallest
  CHECK(s[0].max == microseconds(100));
  CHECK(s[1].count == 1);
  CHECK(s[1].median == nanoseconds(7));
  CHECK(s[1].p99 == nanoseconds(7));
  CHECK(s[1].max == nanoseconds(7));
  CHECK(s[2].name == "empty");
  CHECK(s[2].count == 0);
  CHECK(s[2].median == nanoseconds(0));
  CHECK(s[2].max == nanoseconds(0));

  // Nearest rank on an odd count and on a count where p99 is not the maximum.
  Profiler odd(1000);
  const auto o = odd.add("odd");
  for (int d : {5, 1, 3}) odd.record(o, nanoseconds(d));
  CHECK(odd.summary()[0].median == nanoseconds(3));
  CHECK(odd.summary()[0].p99 == nanoseconds(5));
  Profiler big(1000);
  const auto g = big.add("big");
  for (int d = 1000; d >= 1; --d) big.record(g, nanoseconds(d));
  CHECK(big.summary()[0].median == nanoseconds(500));
  CHECK(big.summary()[0].p99 == nanoseconds(990));
  CHECK(big.summary()[0].max == nanoseconds(1000));
}

TEST_CASE("profiler: beyond capacity count, total and max go on, median and p99 are of the stored durations") {
  Profiler prof(10);
  const auto s = prof.add("s");
  for (int d = 1; d <= 20; ++d) prof.record(s, nanoseconds(d));
  const auto st = prof.summary()[0];
  CHECK(st.count == 20);
  CHECK(st.stored == 10);
  CHECK(st.total == nanoseconds(210));
  CHECK(st.mean == nanoseconds(10));  // 210 / 20, truncated
  CHECK(st.max == nanoseconds(20));
  CHECK(st.median == nanoseconds(5));  // of 1 … 10
  CHECK(st.p99 == nanoseconds(10));
}

TEST_CASE("profiler: ScopedTimer records the time its scope took") {
  Profiler prof(10);
  const auto outer = prof.add("outer"), inner = prof.add("inner");
  {
    ScopedTimer t(prof, outer);
    {
      ScopedTimer u(prof, inner);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  const auto s = prof.summary();
  CHECK(s[0].count == 1);
  CHECK(s[1].count == 1);
  CHECK(s[1].max >= std::chrono::milliseconds(2));  // steady_clock: a sleep lasts at least its time
  CHECK(s[0].max >= s[1].max);                      // the outer scope contains the inner one
}

TEST_CASE("profiler: recording allocates nothing once sections are registered, within and beyond capacity") {
  Profiler prof(100);
  const auto a = prof.add("a"), b = prof.add("b");
  const auto before = heap::snapshot();
  for (int i = 0; i < 1000; ++i) {  // 10 × capacity
    prof.record(a, nanoseconds(i));
    ScopedTimer t(prof, b);
  }
  const auto d = heap::snapshot() - before;
  CHECK(d.allocations == 0);
  const auto s = prof.summary();
  CHECK(s[0].count == 1000);
  CHECK(s[0].stored == 100);
  CHECK(s[1].count == 1000);
}

TEST_CASE("profiler: print writes one row per section in µs, '*' where durations were dropped") {
  Profiler prof(2);
  const auto fast = prof.add("fast"), slow_section = prof.add("slow_section");
  prof.record(fast, nanoseconds(1500));
  prof.record(fast, nanoseconds(2500));
  for (int ms : {1, 2, 3}) prof.record(slow_section, std::chrono::milliseconds(ms));
  std::ostringstream os;
  os << std::setprecision(3);
  prof.print(os);
  CHECK(os.precision() == 3);  // the stream's format is restored
  std::istringstream in(os.str());
  std::string header, row1, row2, extra;
  REQUIRE(std::getline(in, header));
  REQUIRE(std::getline(in, row1));
  REQUIRE(std::getline(in, row2));
  CHECK_FALSE(std::getline(in, extra));
  CHECK(words(header) == std::vector<std::string>{"section", "count", "total", "µs", "mean", "µs", "median", "µs", "p99", "µs", "max", "µs"});
  CHECK(words(row1) == std::vector<std::string>{"fast", "2", "4.0", "2.0", "1.5", "2.5", "2.5"});
  CHECK(words(row2) == std::vector<std::string>{"slow_section", "3*", "6000.0", "2000.0", "1000.0", "2000.0", "3000.0"});
  CHECK(row1.size() == row2.size());  // columns line up
}

}  // namespace wolfpack::test
