#include <catch2/catch.hpp>

#include <string>
#include <typeinfo>
#include <vector>

#include "wolfpack/meta/type_list.hpp"

namespace {
using wolfpack::meta::TypeList;
using wolfpack::meta::forEach;

template <class T>
struct Tag;
template <>
struct Tag<int> {
  static constexpr const char* kName = "int";
};
template <>
struct Tag<double> {
  static constexpr const char* kName = "double";
};
template <>
struct Tag<char> {
  static constexpr const char* kName = "char";
};
}  // namespace

TEST_CASE("meta::forEach visits every type once, in list order", "[meta][type_list]") {
  std::vector<std::string> seen;
  forEach<TypeList<int, double, char, int>>([&](auto t) { seen.emplace_back(Tag<typename decltype(t)::type>::kName); });
  CHECK(seen == std::vector<std::string>{"int", "double", "char", "int"});
}

TEST_CASE("meta::forEach over an empty list never calls the function", "[meta][type_list]") {
  int calls = 0;
  forEach<TypeList<>>([&](auto) { ++calls; });
  CHECK(calls == 0);
}

namespace {
struct Counter {
  std::size_t bytes = 0;
  int calls = 0;
  template <class T>
  void operator()(std::type_identity<T>) {
    bytes += sizeof(T);
    ++calls;
  }
};
}  // namespace

TEST_CASE("meta::forEach passes std::type_identity and returns the callable", "[meta][type_list]") {
  const Counter c = forEach<TypeList<char, double>>(Counter{});
  CHECK(c.calls == 2);
  CHECK(c.bytes == sizeof(char) + sizeof(double));
}
