// io::play: streams merged by stamp, ties in the order the streams are given, groups of one stamp
// handed at once, nothing dropped, and a false from the callback stopping the replay.
#include <wolfpack/io/mrclam.hpp>
#include <wolfpack/io/player.hpp>

#include <catch2/catch.hpp>

#include <string>
#include <type_traits>
#include <vector>

using namespace wolfpack;

namespace {
struct A {
  TimeStamp t;
  int v;
};
struct B {
  TimeStamp t;
  char c;
};
TimeStamp ms(int m) { return TimeStamp::fromNanoseconds(m * 1'000'000LL); }
}  // namespace

TEST_CASE("io: play merges streams by stamp, ties in stream order", "[io][player]") {
  const std::vector<A> a{{ms(1), 1}, {ms(3), 3}, {ms(5), 5}};
  const std::vector<B> b{{ms(0), 'x'}, {ms(3), 'y'}, {ms(9), 'z'}};
  std::string order;
  io::play([&](const auto& r) {
    if constexpr (std::is_same_v<std::decay_t<decltype(r)>, A>) order += std::to_string(r.v);
    else order += r.c;
  }, a, b);
  CHECK(order == "x13y5z");  // at 3 ms: a's record first, a is given first
  order.clear();
  io::play([&](const auto& r) {
    if constexpr (std::is_same_v<std::decay_t<decltype(r)>, A>) order += std::to_string(r.v);
    else order += r.c;
  }, b, a);
  CHECK(order == "x1y35z");
}

TEST_CASE("io: play hands a group of one stamp at once, and stops on false", "[io][player]") {
  const std::vector<io::MrclamSighting> s{{ms(2), 10, 1.0, 0.0}, {ms(2), 11, 2.0, 0.1}, {ms(4), 12, 3.0, 0.2}};
  const std::vector<A> a{{ms(1), 1}, {ms(2), 2}, {ms(6), 6}};
  std::vector<std::size_t> sizes;
  int seen_a = 0;
  io::play([&](const auto& r) {
    if constexpr (std::is_same_v<std::decay_t<decltype(r)>, A>) ++seen_a;
    else sizes.push_back(r.size());
  }, a, io::groups(s));
  CHECK(sizes == std::vector<std::size_t>{2, 1});
  CHECK(seen_a == 3);
  int calls = 0;
  io::play([&](const auto& r) {
    ++calls;
    if constexpr (std::is_same_v<std::decay_t<decltype(r)>, A>) return r.t < ms(2);
    else return true;
  }, a, io::groups(s));
  CHECK(calls == 2);  // a at 1 ms, a at 2 ms (false): the group at 2 ms is not reached
  io::play([&](const auto&) { FAIL("nothing to play"); }, std::vector<A>{}, io::groups(std::vector<io::MrclamSighting>{}));
}
