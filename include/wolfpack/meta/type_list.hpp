// wolfpack/meta/type_list.hpp — compile-time lists of types and the algorithms over them.
//
// What it is for
// --------------
// A `Problem` is a type built from lists of sensors, processors, factors and state keys; everything
// it needs (the union of the keys a frame carries, the index of a sensor, the kinds of factor) is
// computed from those lists by the algorithms below. The vocabulary follows Boost.Mp11:
//
//   * a *list* is `TypeList<Ts...>`; every algorithm takes its list as the **last** argument
//     (like `std::tuple_element<I, Tuple>`);
//   * a *metafunction* is a template `F<T>` naming a type (an alias template is fine);
//   * a *predicate* is a template `P<T>` with a `static constexpr bool value` (any std trait).
//
// Every algorithm has the same shape: a banner, an empty primary template (an error naming it
// means the argument that should have been a list is not a `TypeList`), one specialization doing
// the work with a fold or an `index_sequence` (never a recursive template), and a public alias.
//
// Minimal use
// -----------
//   using Keys = meta::TypeList<P, O>;
//   using More = meta::Union<Keys, meta::TypeList<O, V>>;        // TypeList<P, O, V>
//   static_assert(meta::IndexOf<V, More> == 2);
//   meta::forEach<More>([](auto t) { using K = typename decltype(t)::type; use<K>(); });
//
// Invariants
// ----------
//   * Indices are 0-based `std::size_t`.
//   * `Unique`, `Union` and `Filter` keep the order of first occurrence.
//   * Nothing here allocates, throws or includes more than <cstddef>, <type_traits>, <utility>
//     (embedded-safe).
//
// WARNING
// -------
//   * `Contains<T, List>` and `IndexOf<T, List>` compare with `std::is_same`: `const P` is not `P`.
//   * `IndexOf` of a type that appears twice is the index of its first occurrence; use
//     `IsUnique<List>` where a duplicate is a user error.
//   * `forEach` passes `std::type_identity<T>` values, not `T` values: recover the type with
//     `typename decltype(t)::type`.
//   * `Union<A, B>` also removes duplicates that were already inside `A`.
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>

namespace wolfpack::meta {

// ---------------------------------------------------------------------------------------------
// TypeList<Ts...>: the list. Empty on purpose: a list is only ever used as a type.
template <class... Ts>
struct TypeList {};

// ---------------------------------------------------------------------------------------------
// IsTypeList<T>: true when T is some TypeList<...>.
namespace detail {
template <class T>
struct IsTypeListImpl : std::false_type {};
template <class... Ts>
struct IsTypeListImpl<TypeList<Ts...>> : std::true_type {};
}  // namespace detail

template <class T>
inline constexpr bool IsTypeList = detail::IsTypeListImpl<T>::value;

// ---------------------------------------------------------------------------------------------
// Size<List>: the number of elements.
namespace detail {
template <class List>
struct SizeImpl;  // an error here means the argument of Size<List> is not a TypeList

template <class... Ts>
struct SizeImpl<TypeList<Ts...>> {
  static constexpr std::size_t value = sizeof...(Ts);
};
}  // namespace detail

template <class List>
inline constexpr std::size_t Size = detail::SizeImpl<List>::value;

// ---------------------------------------------------------------------------------------------
// Concat<Lists...>: all elements of all lists, in order. Concat<> is TypeList<>.
namespace detail {
template <class List>
struct ConcatBox {};  // carries a list through a fold expression; found by ADL in detail

template <class List>
struct ConcatCheck;  // an error here means an argument of Concat<Lists...> is not a TypeList

template <class... Ts>
struct ConcatCheck<TypeList<Ts...>> {
  using type = ConcatBox<TypeList<Ts...>>;
};

template <class... As, class... Bs>
ConcatBox<TypeList<As..., Bs...>> operator+(ConcatBox<TypeList<As...>>, ConcatBox<TypeList<Bs...>>);

template <class Box>
struct ConcatUnbox;
template <class List>
struct ConcatUnbox<ConcatBox<List>> {
  using type = List;
};

template <class... Lists>
struct ConcatImpl {
  using type = typename ConcatUnbox<decltype((ConcatBox<TypeList<>>{} + ... +
                                              typename ConcatCheck<Lists>::type{}))>::type;
};
}  // namespace detail

template <class... Lists>
using Concat = typename detail::ConcatImpl<Lists...>::type;

// ---------------------------------------------------------------------------------------------
// Contains<T, List>: true when T is an element of List.
namespace detail {
template <class T, class List>
struct ContainsImpl;  // an error here means the second argument of Contains<T, List> is not a TypeList

template <class T, class... Ts>
struct ContainsImpl<T, TypeList<Ts...>> {
  static constexpr bool value = (std::is_same_v<T, Ts> || ...);
};
}  // namespace detail

template <class T, class List>
inline constexpr bool Contains = detail::ContainsImpl<T, List>::value;

// ---------------------------------------------------------------------------------------------
// Unique<List>: List without repeated elements, first occurrences kept in order.
namespace detail {
template <class T>
struct UniqueItem {};

template <class List>
struct UniqueBox {};

// Appends U unless it is already there. Left fold: (((Box<> | U0) | U1) | ...).
template <class... Ts, class U>
UniqueBox<std::conditional_t<(std::is_same_v<Ts, U> || ...), TypeList<Ts...>, TypeList<Ts..., U>>>
operator|(UniqueBox<TypeList<Ts...>>, UniqueItem<U>);

template <class Box>
struct UniqueUnbox;
template <class List>
struct UniqueUnbox<UniqueBox<List>> {
  using type = List;
};

template <class List>
struct UniqueImpl;  // an error here means the argument of Unique<List> is not a TypeList

template <class... Ts>
struct UniqueImpl<TypeList<Ts...>> {
  using type = typename UniqueUnbox<decltype((UniqueBox<TypeList<>>{} | ... | UniqueItem<Ts>{}))>::type;
};
}  // namespace detail

template <class List>
using Unique = typename detail::UniqueImpl<List>::type;

// IsUnique<List>: true when no element appears twice.
template <class List>
inline constexpr bool IsUnique = Size<Unique<List>> == Size<List>;

// ---------------------------------------------------------------------------------------------
// Union<Lists...>: set union preserving the order of first occurrence, i.e. Unique<Concat<...>>.
template <class... Lists>
using Union = Unique<Concat<Lists...>>;

// ---------------------------------------------------------------------------------------------
// IndexOf<T, List>: the 0-based index of the first T in List; T must be in List.
namespace detail {
template <class T, class List>
struct IndexOfImpl;  // an error here means the second argument of IndexOf<T, List> is not a TypeList

template <class T, class... Ts>
struct IndexOfImpl<T, TypeList<Ts...>> {
  static constexpr std::size_t find() {
    constexpr bool kMatch[] = {std::is_same_v<T, Ts>..., false};  // trailing false: never empty
    std::size_t i = 0;
    while (i < sizeof...(Ts) && !kMatch[i]) ++i;
    return i;
  }
  static constexpr std::size_t value = find();
  // Not a fold over Ts: clang stops at 256 nested operands (-fbracket-depth), and lists are longer.
  static_assert(value < sizeof...(Ts), "wolfpack::meta::IndexOf<T, List>: T is not in List");
};
}  // namespace detail

template <class T, class List>
inline constexpr std::size_t IndexOf = detail::IndexOfImpl<T, List>::value;

// ---------------------------------------------------------------------------------------------
// At<I, List>: the element at 0-based index I; I must be < Size<List>.
namespace detail {
template <std::size_t I, class T>
struct AtSlot {
  using type = T;
};

template <class Indices, class... Ts>
struct AtSlots;
template <std::size_t... Is, class... Ts>
struct AtSlots<std::index_sequence<Is...>, Ts...> : AtSlot<Is, Ts>... {};

// Overload resolution picks the one base AtSlot<I, T> for the given I and deduces T: no recursion.
template <std::size_t I, class T>
AtSlot<I, T> atSelect(const AtSlot<I, T>&);

template <bool InRange, std::size_t I, class... Ts>
struct AtPick {
  using type = void;  // only reached after the static_assert below fired
};
template <std::size_t I, class... Ts>
struct AtPick<true, I, Ts...> {
  using type = typename decltype(atSelect<I>(
      std::declval<const AtSlots<std::index_sequence_for<Ts...>, Ts...>&>()))::type;
};

template <std::size_t I, class List>
struct AtImpl;  // an error here means the second argument of At<I, List> is not a TypeList

template <std::size_t I, class... Ts>
struct AtImpl<I, TypeList<Ts...>> {
  static_assert(I < sizeof...(Ts), "wolfpack::meta::At<I, List>: I is out of range (I >= Size<List>)");
  using type = typename AtPick<(I < sizeof...(Ts)), I, Ts...>::type;
};
}  // namespace detail

template <std::size_t I, class List>
using At = typename detail::AtImpl<I, List>::type;

// ---------------------------------------------------------------------------------------------
// Transform<F, List>: TypeList<F<Ts>...> for a metafunction F.
namespace detail {
template <template <class> class F, class List>
struct TransformImpl;  // an error here means the second argument of Transform<F, List> is not a TypeList

template <template <class> class F, class... Ts>
struct TransformImpl<F, TypeList<Ts...>> {
  using type = TypeList<F<Ts>...>;
};
}  // namespace detail

template <template <class> class F, class List>
using Transform = typename detail::TransformImpl<F, List>::type;

// ---------------------------------------------------------------------------------------------
// Filter<P, List>: the elements T of List for which P<T>::value is true, in order.
namespace detail {
template <template <class> class P, class List>
struct FilterImpl;  // an error here means the second argument of Filter<P, List> is not a TypeList

template <template <class> class P, class... Ts>
struct FilterImpl<P, TypeList<Ts...>> {
  using type = Concat<std::conditional_t<static_cast<bool>(P<Ts>::value), TypeList<Ts>, TypeList<>>...>;
};
}  // namespace detail

template <template <class> class P, class List>
using Filter = typename detail::FilterImpl<P, List>::type;

// ---------------------------------------------------------------------------------------------
// AllOf<P, List> / AnyOf<P, List> / NoneOf<P, List>: P<T>::value over every element.
// AllOf of an empty list is true, AnyOf of an empty list is false.
namespace detail {
template <template <class> class P, class List>
struct AllOfImpl;  // an error here means the second argument of AllOf<P, List> is not a TypeList

template <template <class> class P, class... Ts>
struct AllOfImpl<P, TypeList<Ts...>> {
  static constexpr bool value = (static_cast<bool>(P<Ts>::value) && ...);
};

template <template <class> class P, class List>
struct AnyOfImpl;  // an error here means the second argument of AnyOf<P, List> is not a TypeList

template <template <class> class P, class... Ts>
struct AnyOfImpl<P, TypeList<Ts...>> {
  static constexpr bool value = (static_cast<bool>(P<Ts>::value) || ...);
};
}  // namespace detail

template <template <class> class P, class List>
inline constexpr bool AllOf = detail::AllOfImpl<P, List>::value;

template <template <class> class P, class List>
inline constexpr bool AnyOf = detail::AnyOfImpl<P, List>::value;

template <template <class> class P, class List>
inline constexpr bool NoneOf = !AnyOf<P, List>;

// ---------------------------------------------------------------------------------------------
// Apply<Template, List>: Template<Ts...>, e.g. Apply<std::tuple, TypeList<A, B>> is std::tuple<A, B>
// (Mp11's mp_rename/mp_apply).
namespace detail {
template <template <class...> class Template, class List>
struct ApplyImpl;  // an error here means the second argument of Apply<Template, List> is not a TypeList

template <template <class...> class Template, class... Ts>
struct ApplyImpl<Template, TypeList<Ts...>> {
  using type = Template<Ts...>;
};
}  // namespace detail

template <template <class...> class Template, class List>
using Apply = typename detail::ApplyImpl<Template, List>::type;

// ---------------------------------------------------------------------------------------------
// forEach<List>(f): calls f(std::type_identity<T>{}) for every element T, in order, with a fold.
// Returns f (like std::for_each) so a stateful callable can carry a result out; constexpr.
namespace detail {
template <class List>
struct ForEachImpl;  // an error here means the template argument of forEach<List>(f) is not a TypeList

template <class... Ts>
struct ForEachImpl<TypeList<Ts...>> {
  template <class F>
  static constexpr void apply(F& f) {
    (static_cast<void>(f(std::type_identity<Ts>{})), ...);  // void: no overloaded comma
  }
};
}  // namespace detail

template <class List, class F>
constexpr F forEach(F f) {
  detail::ForEachImpl<List>::apply(f);
  return f;
}

}  // namespace wolfpack::meta

namespace wolfpack::meta {

// ---------------------------------------------------------------------------------------------
// withIndex<N>(i, f): calls f(std::integral_constant<std::size_t, I>{}) for the I == i (< N), with a
// fold of comparisons: run-time index → compile-time index, no table of function pointers, no
// virtual call. Does nothing when i >= N.
template <std::size_t N, class F>
constexpr void withIndex(std::size_t i, F&& f) {
  [&]<std::size_t... Is>(std::index_sequence<Is...>) {
    (static_cast<void>(i == Is ? (f(std::integral_constant<std::size_t, Is>{}), true) : false), ...);
  }(std::make_index_sequence<N>{});
}

}  // namespace wolfpack::meta
