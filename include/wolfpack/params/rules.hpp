// wolfpack/params/rules.hpp — value rules for params::Reader: positive(), nonNegative(),
// inRange(a, b), oneOf({...}) and rule(description, predicate).
//
// What it is for
// --------------
// A rule is a small object with `describe()` (the text after the path in the error: "must be > 0")
// and `holds(value)`. `Reader::required` and `Reader::optional` take any number of rules after the
// key and check them on the value read from JSON, failing with `wolfpack.param.range`:
//
//   p.acc_noise = r.required<double>("acc_noise", params::positive());
//   p.mode      = r.optional<std::string>("mode", "euler", params::oneOf({"euler", "rk4"}));
//   p.ratio     = r.required<double>("ratio", params::inRange(0.0, 1.0));
//   p.window    = r.required<int>("window", params::rule("must be even", [](int n) { return n % 2 == 0; }));
//
// Invariants
// ----------
//   * A rule that cannot take the whole value (a scalar rule on an Eigen vector, std::array or
//     std::vector) is checked on every element, and the error names the element (`/gravity/2`).
//   * Comparisons between integers of different signedness are exact (`std::cmp_less` …); between
//     an integer and a floating-point number they are done in `double`.
//
// WARNING
// -------
//   * Rules are checked only on values that are present in the JSON; the default of
//     `optional(key, default, rules...)` is the programmer's and is not checked.
//   * `inRange(a, b)` is closed: both ends are allowed. The bounds are printed as JSON numbers, so
//     `inRange(0.0, 1.0)` reads "must be in [0.0, 1.0]".
//   * `rule(description, predicate)` with a predicate on the whole value (e.g. an Eigen matrix)
//     is checked once on the whole value; with a predicate on a scalar it is checked per element.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace wolfpack::params {

namespace detail {
template <class A, class B>
constexpr bool lessEqual(const A& a, const B& b) {
  if constexpr (std::is_integral_v<A> && std::is_integral_v<B> && !std::is_same_v<A, bool> &&
                !std::is_same_v<B, bool>) {
    return std::cmp_less_equal(a, b);
  } else {
    return static_cast<double>(a) <= static_cast<double>(b);
  }
}
template <class A, class B>
constexpr bool less(const A& a, const B& b) {
  return !lessEqual(b, a);
}
template <class A, class B>
constexpr bool equal(const A& a, const B& b) {
  return lessEqual(a, b) && lessEqual(b, a);
}
template <class T>
concept Number = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;

// A number or a string as JSON prints it ("0.0", "1e+16", "\"rk4\""): compiled in wolfpack::json
// (src/params/reader.cpp), so that this header needs no JSON library.
std::string jsonNumberText(double v);
std::string jsonNumberText(std::int64_t v);
std::string jsonNumberText(std::uint64_t v);
std::string jsonStringText(std::string_view v);
template <class T>
std::string jsonText(const T& v) {
  if constexpr (std::is_floating_point_v<T>) {
    return jsonNumberText(static_cast<double>(v));
  } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
    return jsonNumberText(static_cast<std::int64_t>(v));
  } else if constexpr (std::is_integral_v<T>) {
    return jsonNumberText(static_cast<std::uint64_t>(v));
  } else {
    return jsonStringText(std::string_view(v));
  }
}
}  // namespace detail

// positive(): v > 0.
struct Positive {
  [[nodiscard]] std::string describe() const { return "must be > 0"; }
  template <detail::Number V>
  [[nodiscard]] bool holds(const V& v) const {
    return detail::less(0, v);
  }
};

// nonNegative(): v >= 0.
struct NonNegative {
  [[nodiscard]] std::string describe() const { return "must be >= 0"; }
  template <detail::Number V>
  [[nodiscard]] bool holds(const V& v) const {
    return detail::lessEqual(0, v);
  }
};

// standardDeviation(): a σ whose square and inverse square are normal doubles, 1e-150 <= v <= 1e150
// (a σ of 1e-200 is > 0, but σ² underflows to 0: its prior was dropped, or every solve failed).
struct StandardDeviation {
  [[nodiscard]] std::string describe() const { return "must be a standard deviation in [1e-150, 1e150]"; }
  template <detail::Number V>
  [[nodiscard]] bool holds(const V& v) const {
    return detail::lessEqual(1e-150, v) && detail::lessEqual(v, 1e150);
  }
};

// inRange(lo, hi): lo <= v <= hi.
template <detail::Number T>
struct InRange {
  T lo;
  T hi;
  [[nodiscard]] std::string describe() const {
    return "must be in [" + detail::jsonText(lo) + ", " + detail::jsonText(hi) + "]";
  }
  template <detail::Number V>
  [[nodiscard]] bool holds(const V& v) const {
    return detail::lessEqual(lo, v) && detail::lessEqual(v, hi);
  }
};

// oneOf({a, b, c}): v equals one of the listed values (numbers or strings).
template <class T>
struct OneOf {
  std::vector<T> allowed;
  [[nodiscard]] std::string describe() const {
    std::string text = "must be one of ";
    for (std::size_t i = 0; i < allowed.size(); ++i) {
      if (i > 0) text += ", ";
      text += detail::jsonText(allowed[i]);
    }
    return text;
  }
  template <class V>
    requires(std::is_same_v<T, std::string> ? std::is_convertible_v<const V&, std::string_view>
                                            : detail::Number<V>)
  [[nodiscard]] bool holds(const V& v) const {
    for (const T& a : allowed) {
      if constexpr (std::is_same_v<T, std::string>) {
        if (std::string_view(v) == a) return true;
      } else {
        if (detail::equal(v, a)) return true;
      }
    }
    return false;
  }
};

// rule(description, predicate): any predicate; `description` is the text of the error.
template <class Predicate>
struct Custom {
  std::string description;
  Predicate predicate;
  [[nodiscard]] std::string describe() const { return description; }
  template <class V>
    requires std::is_invocable_r_v<bool, const Predicate&, const V&>
  [[nodiscard]] bool holds(const V& v) const {
    return predicate(v);
  }
};

[[nodiscard]] inline Positive positive() { return {}; }
[[nodiscard]] inline NonNegative nonNegative() { return {}; }
[[nodiscard]] inline StandardDeviation standardDeviation() { return {}; }

template <detail::Number A, detail::Number B>
[[nodiscard]] auto inRange(A lo, B hi) {
  using T = std::common_type_t<A, B>;
  return InRange<T>{static_cast<T>(lo), static_cast<T>(hi)};
}

[[nodiscard]] inline OneOf<std::string> oneOf(std::initializer_list<std::string_view> allowed) {
  OneOf<std::string> r;
  for (std::string_view a : allowed) r.allowed.emplace_back(a);
  return r;
}
template <detail::Number T>
[[nodiscard]] OneOf<T> oneOf(std::initializer_list<T> allowed) {
  return OneOf<T>{std::vector<T>(allowed)};
}

template <class Predicate>
[[nodiscard]] Custom<std::decay_t<Predicate>> rule(std::string description, Predicate&& predicate) {
  return {std::move(description), std::forward<Predicate>(predicate)};
}

}  // namespace wolfpack::params
