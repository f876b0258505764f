// wolfpack/meta/fixed_string.hpp — string literals as template arguments.
//
// What it is for
// --------------
// Sensors, state keys and processors are named at compile time (`Sensor<"imu", …>`,
// `est.process<"imu">(…)`, the key `P` is named "P"). `FixedString<N>` is a structural literal
// type holding N characters, so it can be a class-type non-type template parameter (C++20), and
// two `Sensor<"imu">` spell the same type. Helpers check that the names of a list are distinct and
// find an element by name.
//
// Minimal use
// -----------
//   template <meta::FixedString Name> struct Sensor { static constexpr auto kName = Name; };
//   using Imu = Sensor<"imu">;
//   static_assert(Imu::kName == "imu" && Imu::kName.size() == 3);
//   static_assert(meta::UniqueNames<"imu", "gnss">);
//   using Sensors = meta::TypeList<Sensor<"imu">, Sensor<"gnss">>;
//   static_assert(meta::NamesUnique<Sensors> && meta::IndexOfName<"gnss", Sensors> == 1);
//
// Invariants
// ----------
//   * `chars_[N] == '\0'`; `view()` has exactly N characters (an embedded '\0' in a literal counts).
//   * Comparisons (`==`, `<=>`) are by content, across sizes and against `std::string_view`.
//   * Embedded-safe: no allocation, no exceptions; includes <string_view>, <compare>, <cstddef>.
//
// WARNING
// -------
//   * `chars_` is public only because a class used as a template argument must have public members;
//     do not write to it.
//   * The deduction guide drops the literal's terminating '\0': `FixedString("imu")` is
//     `FixedString<3>`. Spell the size yourself only with `FixedString<3>{"imu"}`.
//   * `NamesUnique<List>` and `IndexOfName<Name, List>` need every element to have a
//     `static constexpr FixedString kName` (check with the `Named` concept).
#pragma once

#include <compare>
#include <cstddef>
#include <string_view>

#include "wolfpack/meta/type_list.hpp"

namespace wolfpack::meta {

// ---------------------------------------------------------------------------------------------
// FixedString<N>: N characters and a terminating '\0', usable as a template argument.
template <std::size_t N>
struct FixedString {
  char chars_[N + 1] = {};  // public: required of a structural type (see WARNING)

  constexpr FixedString() noexcept = default;
  constexpr FixedString(const char (&literal)[N + 1]) noexcept {  // NOLINT: implicit on purpose
    for (std::size_t i = 0; i < N; ++i) chars_[i] = literal[i];
    chars_[N] = '\0';
  }

  [[nodiscard]] constexpr std::string_view view() const noexcept { return {chars_, N}; }
  [[nodiscard]] constexpr const char* c_str() const noexcept { return chars_; }
  [[nodiscard]] static constexpr std::size_t size() noexcept { return N; }
  [[nodiscard]] static constexpr bool empty() noexcept { return N == 0; }
  constexpr operator std::string_view() const noexcept { return view(); }  // NOLINT
};

template <std::size_t M>
FixedString(const char (&)[M]) -> FixedString<M - 1>;

template <std::size_t N, std::size_t M>
[[nodiscard]] constexpr bool operator==(const FixedString<N>& a, const FixedString<M>& b) noexcept {
  return a.view() == b.view();
}
template <std::size_t N, std::size_t M>
[[nodiscard]] constexpr std::strong_ordering operator<=>(const FixedString<N>& a,
                                                         const FixedString<M>& b) noexcept {
  return a.view() <=> b.view();
}
template <std::size_t N>
[[nodiscard]] constexpr bool operator==(const FixedString<N>& a, std::string_view b) noexcept {
  return a.view() == b;
}
template <std::size_t N>
[[nodiscard]] constexpr std::strong_ordering operator<=>(const FixedString<N>& a, std::string_view b) noexcept {
  return a.view() <=> b;
}

// ---------------------------------------------------------------------------------------------
// Named<T>: T has a `static constexpr FixedString<…> kName`.
namespace detail {
template <class T>
struct IsFixedStringImpl : std::false_type {};
template <std::size_t N>
struct IsFixedStringImpl<FixedString<N>> : std::true_type {};
}  // namespace detail

template <class T>
concept Named = detail::IsFixedStringImpl<std::remove_cvref_t<decltype(T::kName)>>::value;

// ---------------------------------------------------------------------------------------------
// allDistinct(names): true when no two of the K names are equal. O(K²), meant for constexpr use.
template <std::size_t K>
[[nodiscard]] constexpr bool allDistinct(const std::string_view (&names)[K]) noexcept {
  for (std::size_t i = 0; i < K; ++i)
    for (std::size_t j = i + 1; j < K; ++j)
      if (names[i] == names[j]) return false;
  return true;
}

// UniqueNames<Names...>: true when the literal names are pairwise distinct.
template <FixedString... Names>
inline constexpr bool UniqueNames = [] {
  if constexpr (sizeof...(Names) < 2) {
    return true;
  } else {
    const std::string_view names[] = {Names.view()...};
    return allDistinct(names);
  }
}();

// ---------------------------------------------------------------------------------------------
// NamesUnique<List>: true when the kName of the elements of List are pairwise distinct.
namespace detail {
template <class List>
struct NamesUniqueImpl;  // an error here means the argument of NamesUnique<List> is not a TypeList

template <class... Ts>
struct NamesUniqueImpl<TypeList<Ts...>> {
  static_assert((Named<Ts> && ...),
                "wolfpack::meta::NamesUnique<List>: every element of List needs a static constexpr FixedString "
                "kName");
  static constexpr bool compute() {
    if constexpr (!(Named<Ts> && ...) || sizeof...(Ts) < 2) {
      return true;
    } else {
      const std::string_view names[] = {Ts::kName.view()...};
      return allDistinct(names);
    }
  }
  static constexpr bool value = compute();
};
}  // namespace detail

template <class List>
inline constexpr bool NamesUnique = detail::NamesUniqueImpl<List>::value;

// ---------------------------------------------------------------------------------------------
// IndexOfName<Name, List> / ContainsName<Name, List> / AtName<Name, List>: lookup by kName.
namespace detail {
template <FixedString Name, class List>
struct FindNameImpl;  // an error here means the second argument of IndexOfName/ContainsName is not a TypeList

template <FixedString Name, class... Ts>
struct FindNameImpl<Name, TypeList<Ts...>> {
  static_assert((Named<Ts> && ...),
                "wolfpack::meta::IndexOfName<Name, List>: every element of List needs a static constexpr "
                "FixedString kName");
  static constexpr std::size_t find() {  // sizeof...(Ts) when absent
    if constexpr (!(Named<Ts> && ...) || sizeof...(Ts) == 0) {
      return sizeof...(Ts);
    } else {
      const std::string_view names[] = {Ts::kName.view()...};
      std::size_t i = 0;
      while (i < sizeof...(Ts) && names[i] != Name.view()) ++i;
      return i;
    }
  }
  static constexpr std::size_t value = find();
  static constexpr bool found = value < sizeof...(Ts);
};

template <FixedString Name, class List>
struct IndexOfNameImpl {
  static_assert(FindNameImpl<Name, List>::found,
                "wolfpack::meta::IndexOfName<Name, List>: no element of List has kName == Name");
  static constexpr std::size_t value = FindNameImpl<Name, List>::value;
};
}  // namespace detail

template <FixedString Name, class List>
inline constexpr bool ContainsName = detail::FindNameImpl<Name, List>::found;

template <FixedString Name, class List>
inline constexpr std::size_t IndexOfName = detail::IndexOfNameImpl<Name, List>::value;

template <FixedString Name, class List>
using AtName = At<IndexOfName<Name, List>, List>;

}  // namespace wolfpack::meta
