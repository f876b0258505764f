// Compile-time checks of every algorithm of meta/type_list.hpp: this TU compiling is the test.
// (A Catch2 case at the end makes the checks visible in ctest.)
#include <catch2/catch.hpp>

#include <tuple>
#include <type_traits>

#include "wolfpack/meta/type_list.hpp"

namespace {
using namespace wolfpack::meta;
struct A {};
struct B {};
struct C {};
struct D {};
using L0 = TypeList<>;
using LAB = TypeList<A, B>;
using LABC = TypeList<A, B, C>;

// IsTypeList
static_assert(IsTypeList<L0> && IsTypeList<LABC>);
static_assert(!IsTypeList<int> && !IsTypeList<std::tuple<A>>);

// Size
static_assert(Size<L0> == 0);
static_assert(Size<LABC> == 3);
static_assert(Size<TypeList<A, A>> == 2);

// Concat
static_assert(std::is_same_v<Concat<>, L0>);
static_assert(std::is_same_v<Concat<L0>, L0>);
static_assert(std::is_same_v<Concat<LAB>, LAB>);
static_assert(std::is_same_v<Concat<LAB, TypeList<C>>, LABC>);
static_assert(std::is_same_v<Concat<TypeList<A>, L0, TypeList<B>, TypeList<C, A>>, TypeList<A, B, C, A>>);

// Contains
static_assert(Contains<B, LABC>);
static_assert(!Contains<D, LABC>);
static_assert(!Contains<A, L0>);
static_assert(!Contains<const A, LABC>);  // is_same: cv-qualified is another type

// Unique / IsUnique
static_assert(std::is_same_v<Unique<L0>, L0>);
static_assert(std::is_same_v<Unique<LABC>, LABC>);
static_assert(std::is_same_v<Unique<TypeList<A, B, A, C, B, A>>, LABC>);  // first occurrences, in order
static_assert(std::is_same_v<Unique<TypeList<C, C, C>>, TypeList<C>>);
static_assert(IsUnique<LABC> && IsUnique<L0>);
static_assert(!IsUnique<TypeList<A, B, A>>);

// Union
static_assert(std::is_same_v<Union<LAB, TypeList<B, C>>, LABC>);
static_assert(std::is_same_v<Union<TypeList<C>, LAB, TypeList<A, D>>, TypeList<C, A, B, D>>);
static_assert(std::is_same_v<Union<L0, L0>, L0>);
static_assert(std::is_same_v<Union<TypeList<A, A>>, TypeList<A>>);  // duplicates inside one list go too

// IndexOf
static_assert(IndexOf<A, LABC> == 0);
static_assert(IndexOf<C, LABC> == 2);
static_assert(IndexOf<B, TypeList<A, B, B>> == 1);  // first occurrence

// At
static_assert(std::is_same_v<At<0, LABC>, A>);
static_assert(std::is_same_v<At<2, LABC>, C>);
static_assert(std::is_same_v<At<1, TypeList<int, const int&, int>>, const int&>);

// Transform
template <class T>
using Ptr = T*;
static_assert(std::is_same_v<Transform<Ptr, LAB>, TypeList<A*, B*>>);
static_assert(std::is_same_v<Transform<std::add_const_t, L0>, L0>);
static_assert(std::is_same_v<Transform<std::add_const_t, TypeList<int, A>>, TypeList<const int, const A>>);

// Filter
static_assert(std::is_same_v<Filter<std::is_integral, TypeList<int, A, long, B, char>>, TypeList<int, long, char>>);
static_assert(std::is_same_v<Filter<std::is_integral, LABC>, L0>);
static_assert(std::is_same_v<Filter<std::is_class, LABC>, LABC>);
static_assert(std::is_same_v<Filter<std::is_class, L0>, L0>);

// AllOf / AnyOf / NoneOf
static_assert(AllOf<std::is_class, LABC>);
static_assert(!AllOf<std::is_class, TypeList<A, int>>);
static_assert(AllOf<std::is_integral, L0>);  // vacuous truth
static_assert(AnyOf<std::is_integral, TypeList<A, int>>);
static_assert(!AnyOf<std::is_integral, LABC>);
static_assert(!AnyOf<std::is_integral, L0>);
static_assert(NoneOf<std::is_integral, LABC>);
static_assert(!NoneOf<std::is_class, LABC>);

// Apply
static_assert(std::is_same_v<Apply<std::tuple, LAB>, std::tuple<A, B>>);
static_assert(std::is_same_v<Apply<std::tuple, L0>, std::tuple<>>);

// forEach is constexpr: count the elements and sum their sizes at compile time.
struct SizeSum {
  std::size_t count = 0;
  std::size_t bytes = 0;
  template <class T>
  constexpr void operator()(std::type_identity<T>) {
    ++count;
    bytes += sizeof(T);
  }
};
static_assert(forEach<TypeList<char, int, double>>(SizeSum{}).count == 3);
static_assert(forEach<TypeList<char, int, double>>(SizeSum{}).bytes == sizeof(char) + sizeof(int) + sizeof(double));
static_assert(forEach<L0>(SizeSum{}).count == 0);

// A long list goes through without recursion-depth trouble (folds, not recursion).
template <std::size_t I>
struct N {};
template <class Seq>
struct MakeLong;
template <std::size_t... Is>
struct MakeLong<std::index_sequence<Is...>> {
  using type = TypeList<N<Is>...>;
};
using Long = typename MakeLong<std::make_index_sequence<600>>::type;
static_assert(Size<Long> == 600);
static_assert(IndexOf<N<599>, Long> == 599);
static_assert(std::is_same_v<At<512, Long>, N<512>>);
static_assert(Size<Concat<Long, Long>> == 1200);
}  // namespace

TEST_CASE("meta: the static_asserts of every type-list algorithm compiled", "[meta][type_list]") {
  // Runtime echo of two of the compile-time results, so the case is not empty.
  CHECK(Size<Union<LAB, TypeList<C, A>>> == 3);
  CHECK(IndexOf<C, Union<LAB, TypeList<C, A>>> == 2);
}
