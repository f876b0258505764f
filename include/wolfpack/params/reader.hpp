// wolfpack/params/reader.hpp — a declarative reader from JSON into plain parameter structs.
//
// What it is for
// --------------
// JSON carries only parameters (noise, tolerances, priors, options); the structure of an estimator
// is its type. A `params::Reader` walks a JSON document by JSON pointer, reads typed values with
// defaults and rules, and at the end (`finish()`) rejects every key that nothing read — a
// misspelled key, a sensor the type does not have — suggesting the nearest known key.
//
// Minimal use
// -----------
//   struct ImuNoiseParams { double acc_noise = 0, gyro_noise = 0, acc_drift = 1e-4, gyro_drift = 1e-5; };
//
//   // Found by ADL: lets `required<ImuNoiseParams>(key)` / `optional(key, fallback)` read the struct.
//   void readParams(params::Reader& r, ImuNoiseParams& p) {
//     p.acc_noise  = r.required<double>("acc_noise", params::positive());
//     p.gyro_noise = r.required<double>("gyro_noise", params::positive());
//     p.acc_drift  = r.optional("acc_drift", p.acc_drift, params::nonNegative());   // default: as declared
//     p.gyro_drift = r.optional("gyro_drift", p.gyro_drift, params::nonNegative());
//   }
//
//   params::Reader root(params::load("estimator.json"));
//   auto imu = root.child("sensors").required<ImuNoiseParams>("imu");
//   root.finish();  // throws [wolfpack.param.unknown_key] /sensors/imu/acc_nosie: unknown key, did you mean "acc_noise"?
//
// What can be read (`Decoder<T>`; specialize it for your own value types):
//   bool (JSON true/false only) · integers (JSON integers only: 1.5 and 2.0 are rejected; checked
//   against the range of T) · float/double (any JSON number; strings rejected) · std::string ·
//   nlohmann::json (as is) · std::array<E, N> and fixed-size Eigen vectors (an array of exactly N)
//   · fixed-size Eigen matrices (an array of rows) · std::vector<E> · any struct with
//   `readParams(Reader&, T&)` (a JSON object).
//
// Invariants
// ----------
//   * Readers are cheap handles onto one shared document (which they keep alive); a child reader
//     shares the record of what was read with its root.
//   * A key counts as *known* in an object as soon as anything asked for it (`required`,
//     `optional` — present or not —, `child`, `optionalChild`, `children`); `finish()` reports the
//     first present key that is not known, walking the opened objects in path order and keys in
//     alphabetical order (nlohmann keeps objects sorted).
//   * Errors are `params::Error` with the JSON pointer of the value (see error.hpp).
//
// WARNING
// -------
//   * Call `finish()` on the root once everything is read: without it misspelled keys are silently
//     ignored (a destructor cannot report them).
//   * `null` is a value, not an absence: `"acc_drift": null` is a type error, not "use the default".
//   * `optional(key, fallback)` deduces T from the fallback: `optional("n", 3)` reads an int even if
//     the field is a double — write `optional<double>("n", 3)` or pass the field itself.
//   * `has(key)` and `keys()` only look; they do not mark keys as known.
//   * Duplicate keys in a JSON object are not detected (nlohmann keeps the last one).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "wolfpack/params/error.hpp"
#include "wolfpack/params/rules.hpp"

namespace wolfpack::params {

class Reader;

// Decoder<T>: `static T decode(const Reader& node)` turns the JSON value under `node` into a T.
// The primary template handles the built-in types listed above; specialize it for your own types.
template <class T, class Enable = void>
struct Decoder;

namespace detail {

// RFC 6901 escaping of one reference token.
inline std::string escapePointerToken(std::string_view key) {
  std::string out;
  out.reserve(key.size());
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

// A key as error messages show it: whole up to 60 bytes, else its start and its length (a 2 MB
// misspelled key was echoed whole).
inline std::string shownKey(std::string_view key) {
  constexpr std::size_t kMax = 60;
  if (key.size() <= kMax) return std::string(key);
  return std::string(key.substr(0, 40)) + "... (" + std::to_string(key.size()) + " bytes)";
}

// Writes compact JSON text of j into out until out holds `budget` characters. Recursion ends with
// the budget (each level writes at least one character), so a value nested 100000 deep costs what a
// short one does; json::dump() recursed through all of it and overflowed the stack.
inline void dumpUpTo(const nlohmann::json& j, std::string& out, std::size_t budget) {
  if (out.size() >= budget) return;
  if (j.is_object() || j.is_array()) {
    out += j.is_object() ? '{' : '[';
    bool first = true;
    for (const auto& item : j.items()) {
      if (out.size() >= budget) return;
      if (!first) out += ',';
      first = false;
      if (j.is_object()) out += nlohmann::json(shownKey(item.key())).dump() + ':';
      dumpUpTo(item.value(), out, budget);
    }
    out += j.is_object() ? '}' : ']';
  } else {
    out += j.dump();  // a scalar: a string's dump is as long as the string, cut below
  }
}

// Compact JSON text of a value, shortened for messages.
inline std::string shortDump(const nlohmann::json& j) {
  constexpr std::size_t kMax = 60;
  std::string text;
  dumpUpTo(j, text, kMax + 1);
  if (text.size() > kMax) text = text.substr(0, kMax - 3) + "...";
  return text;
}

// Optimal-string-alignment distance: Levenshtein plus adjacent transpositions ("nosie" → "noise" is 1).
inline std::size_t editDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::size_t> d((n + 1) * (m + 1));
  auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= m; ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
    }
  }
  return at(n, m);
}

// The known key nearest to `key`, if it is near enough to be a plausible typo.
inline std::optional<std::string> nearestKey(std::string_view key, const std::set<std::string, std::less<>>& known) {
  const std::size_t limit = key.size() <= 3 ? 1 : key.size() <= 8 ? 2 : 3;
  std::optional<std::string> best;
  std::size_t bestDistance = limit + 1;
  for (const std::string& k : known) {
    // The distance is at least the length difference: skip what cannot be near before paying
    // |key|·|k| (a 2 MB key cost 690 MB and 35 s).
    const std::size_t gap = key.size() > k.size() ? key.size() - k.size() : k.size() - key.size();
    if (gap >= bestDistance) continue;
    const std::size_t dist = editDistance(key, k);
    if (dist < bestDistance) {
      bestDistance = dist;
      best = k;
    }
  }
  return best;
}

// What all readers of one document share: the document and, per opened object, the keys asked for.
struct Session {
  explicit Session(nlohmann::json doc) : document(std::move(doc)) {}
  struct Opened {
    const nlohmann::json* node = nullptr;
    std::set<std::string, std::less<>> known;
  };
  nlohmann::json document;
  std::map<std::string, Opened, std::less<>> opened;  // by JSON pointer

  Opened& open(const std::string& path, const nlohmann::json* node) {
    Opened& o = opened[path];
    o.node = node;
    return o;
  }
};

template <class T>
struct IsStdArray : std::false_type {};
template <class E, std::size_t N>
struct IsStdArray<std::array<E, N>> : std::true_type {};

template <class T>
struct IsStdVector : std::false_type {};
template <class E, class A>
struct IsStdVector<std::vector<E, A>> : std::true_type {};

template <class T>
concept FixedEigen = std::is_base_of_v<Eigen::MatrixBase<T>, T> && T::RowsAtCompileTime != Eigen::Dynamic &&
                     T::ColsAtCompileTime != Eigen::Dynamic;

template <class T>
concept DynamicEigen = std::is_base_of_v<Eigen::MatrixBase<T>, T> &&
                       (T::RowsAtCompileTime == Eigen::Dynamic || T::ColsAtCompileTime == Eigen::Dynamic);

template <class T>
concept HasReadParams = requires(Reader& r, T& t) { readParams(r, t); };

template <class>
inline constexpr bool kAlwaysFalse = false;

}  // namespace detail

// ---------------------------------------------------------------------------------------------
class Reader {
 public:
  // The root reader; it owns (a move of) the document.
  explicit Reader(nlohmann::json document)
      : session_(std::make_shared<detail::Session>(std::move(document))), node_(&session_->document) {}

  // --- values ---------------------------------------------------------------------------------
  // The value of `key`, which must be present; rules are checked on it.
  template <class T, class... Rules>
  [[nodiscard]] T required(std::string_view key, const Rules&... rules) const {
    const nlohmann::json* value = lookup(key);
    if (value == nullptr) throw Error(ErrorKind::Missing, memberPath(key), "required key is missing");
    return readAt<T>(Reader(session_, value, memberPath(key)), nullptr, rules...);
  }

  // The value of `key` if present (rules checked), else `fallback` (not checked).
  template <class T, class... Rules>
  [[nodiscard]] T optional(std::string_view key, const T& fallback, const Rules&... rules) const {
    const nlohmann::json* value = lookup(key);
    if (value == nullptr) return fallback;
    return readAt<T>(Reader(session_, value, memberPath(key)), &fallback, rules...);
  }

  // This reader's own value as a T (used by decoders; also for a document whose root is a value).
  template <class T, class... Rules>
  [[nodiscard]] T as(const Rules&... rules) const {
    return readAt<T>(*this, nullptr, rules...);
  }

  // --- structure ------------------------------------------------------------------------------
  // The object under `key` (required).
  [[nodiscard]] Reader child(std::string_view key) const {
    const nlohmann::json* value = lookup(key);
    if (value == nullptr) throw Error(ErrorKind::Missing, memberPath(key), "required key is missing");
    Reader r(session_, value, memberPath(key));
    r.openObject();
    return r;
  }

  // The object under `key`, or nothing when the key is absent.
  [[nodiscard]] std::optional<Reader> optionalChild(std::string_view key) const {
    const nlohmann::json* value = lookup(key);
    if (value == nullptr) return std::nullopt;
    Reader r(session_, value, memberPath(key));
    r.openObject();
    return r;
  }

  // The objects of the array under `key` (required; each element must be an object).
  [[nodiscard]] std::vector<Reader> children(std::string_view key) const {
    const nlohmann::json* value = lookup(key);
    if (value == nullptr) throw Error(ErrorKind::Missing, memberPath(key), "required key is missing");
    const Reader array(session_, value, memberPath(key));
    array.expectArray();
    std::vector<Reader> out;
    out.reserve(value->size());
    for (std::size_t i = 0; i < value->size(); ++i) {
      out.push_back(array.element(i));
      out.back().openObject();
    }
    return out;
  }

  // A cursor onto element i of this array (type error if this is not an array or i is past its end).
  [[nodiscard]] Reader element(std::size_t i) const {
    expectArray();
    if (i >= node_->size())
      throw Error(ErrorKind::Type, path_, "must have more than " + std::to_string(i) + " elements",
                  std::to_string(node_->size()));
    return Reader(session_, &(*node_)[i], path_ + "/" + std::to_string(i));
  }

  // --- looking without reading ----------------------------------------------------------------
  [[nodiscard]] bool has(std::string_view key) const {
    return node_->is_object() && node_->find(key) != node_->end();
  }
  [[nodiscard]] std::vector<std::string> keys() const {
    std::vector<std::string> out;
    if (node_->is_object())
      for (const auto& item : node_->items()) out.push_back(item.key());
    return out;
  }
  [[nodiscard]] const std::string& path() const noexcept { return path_; }  // JSON pointer, "" = root
  [[nodiscard]] const nlohmann::json& json() const noexcept { return *node_; }

  // --- the final check ------------------------------------------------------------------------
  // Throws wolfpack.param.unknown_key for the first key, in an object opened under this reader,
  // that nothing asked for.
  void finish() const {
    for (const auto& [objectPath, opened] : session_->opened) {
      const bool inside = objectPath == path_ || (objectPath.size() > path_.size() &&
                                                   objectPath.compare(0, path_.size(), path_) == 0 &&
                                                   objectPath[path_.size()] == '/');
      if (!inside) continue;
      for (const auto& item : opened.node->items()) {
        if (opened.known.find(item.key()) != opened.known.end()) continue;
        throw Error(ErrorKind::UnknownKey, objectPath + "/" + detail::escapePointerToken(detail::shownKey(item.key())),
                    unknownKeyRule(item.key(), opened.known));
      }
    }
  }

  // --- for decoders ---------------------------------------------------------------------------
  // Type errors at this reader's path, with its value in the message.
  [[noreturn]] void failType(std::string rule) const {
    throw Error(ErrorKind::Type, path_, std::move(rule), detail::shortDump(*node_));
  }
  [[noreturn]] void failRange(std::string rule) const {
    throw Error(ErrorKind::Range, path_, std::move(rule), detail::shortDump(*node_));
  }
  void expectObject() const {
    if (!node_->is_object()) failType("must be an object");
  }
  void expectArray() const {
    if (!node_->is_array()) failType("must be an array");
  }
  void expectArraySize(std::size_t n, std::string_view what = "elements") const {
    expectArray();
    if (node_->size() != n)
      throw Error(ErrorKind::Type, path_, "must have " + std::to_string(n) + " " + std::string(what),
                  std::to_string(node_->size()));
  }
  // Marks this object as read-through: its keys must all be asked for by the time of finish().
  void openObject() const {
    expectObject();
    session_->open(path_, node_);
  }

 private:
  Reader(std::shared_ptr<detail::Session> session, const nlohmann::json* node, std::string path)
      : session_(std::move(session)), node_(node), path_(std::move(path)) {}

  std::string memberPath(std::string_view key) const { return path_ + "/" + detail::escapePointerToken(key); }

  // Records `key` as known in this object and returns its value, or nullptr when absent.
  const nlohmann::json* lookup(std::string_view key) const {
    openObject();
    session_->opened[path_].known.emplace(key);
    const auto it = node_->find(key);
    return it == node_->end() ? nullptr : &*it;
  }

  static std::string unknownKeyRule(const std::string& key, const std::set<std::string, std::less<>>& known) {
    if (known.empty()) return "unknown key, nothing is read here";
    if (auto near = detail::nearestKey(key, known)) return "unknown key, did you mean \"" + *near + "\"?";
    std::string rule = "unknown key, expected one of ";
    bool first = true;
    for (const std::string& k : known) {
      if (!first) rule += ", ";
      rule += '"' + k + '"';
      first = false;
    }
    return rule;
  }

  template <class T, class... Rules>
  static T readAt(const Reader& node, const T* fallback, const Rules&... rules);

  template <class T, class Rule>
  static void checkRule(const Reader& node, const T& value, const Rule& rule);

  std::shared_ptr<detail::Session> session_;
  const nlohmann::json* node_ = nullptr;
  std::string path_;
};

// ---------------------------------------------------------------------------------------------
// Decoders for the built-in types.
template <class T, class Enable>
struct Decoder {
  static T decode(const Reader& node) {
    if constexpr (detail::DynamicEigen<T>) {
      static_assert(detail::kAlwaysFalse<T>,
                    "wolfpack::params::Decoder<T>: dynamic-size Eigen types are not read; use a fixed size");
    } else if constexpr (detail::HasReadParams<T>) {
      node.openObject();
      T value{};
      Reader r = node;
      readParams(r, value);
      return value;
    } else {
      static_assert(detail::kAlwaysFalse<T>,
                    "wolfpack::params::Decoder<T>: T cannot be read from JSON; provide `void "
                    "readParams(wolfpack::params::Reader&, T&)` next to T, or specialize Decoder<T>");
    }
  }
};

template <>
struct Decoder<bool> {
  static bool decode(const Reader& node) {
    if (!node.json().is_boolean()) node.failType("must be a boolean");
    return node.json().get<bool>();
  }
};

template <class T>
struct Decoder<T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>>> {
  static T decode(const Reader& node) {
    const nlohmann::json& j = node.json();
    if (!j.is_number_integer()) node.failType("must be an integer");  // also true for unsigned
    const bool fits = j.is_number_unsigned() ? std::in_range<T>(j.get<std::uint64_t>())
                                             : std::in_range<T>(j.get<std::int64_t>());
    if (!fits)
      node.failRange("must be in [" + std::to_string(std::numeric_limits<T>::min()) + ", " +
                     std::to_string(std::numeric_limits<T>::max()) + "]");
    return j.is_number_unsigned() ? static_cast<T>(j.get<std::uint64_t>()) : static_cast<T>(j.get<std::int64_t>());
  }
};

template <class T>
struct Decoder<T, std::enable_if_t<std::is_floating_point_v<T>>> {
  static T decode(const Reader& node) {
    const nlohmann::json& j = node.json();
    if (!j.is_number()) node.failType("must be a number");
    const double v = j.get<double>();
    if (std::abs(v) > static_cast<double>(std::numeric_limits<T>::max()))
      node.failRange("must be finite in " + std::string(sizeof(T) == sizeof(float) ? "float" : "double"));
    return static_cast<T>(v);
  }
};

template <>
struct Decoder<std::string> {
  static std::string decode(const Reader& node) {
    if (!node.json().is_string()) node.failType("must be a string");
    return node.json().get<std::string>();
  }
};

template <>
struct Decoder<nlohmann::json> {
  static nlohmann::json decode(const Reader& node) { return node.json(); }
};

template <class E, std::size_t N>
struct Decoder<std::array<E, N>> {
  static std::array<E, N> decode(const Reader& node) {
    node.expectArraySize(N);
    std::array<E, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = node.element(i).template as<E>();
    return out;
  }
};

template <class E, class A>
struct Decoder<std::vector<E, A>> {
  static std::vector<E, A> decode(const Reader& node) {
    node.expectArray();
    std::vector<E, A> out;
    out.reserve(node.json().size());
    for (std::size_t i = 0; i < node.json().size(); ++i) out.push_back(node.element(i).template as<E>());
    return out;
  }
};

template <class T>
struct Decoder<T, std::enable_if_t<detail::FixedEigen<T>>> {
  static T decode(const Reader& node) {
    using Scalar = typename T::Scalar;
    constexpr int kRows = T::RowsAtCompileTime;
    constexpr int kCols = T::ColsAtCompileTime;
    T out;
    if constexpr (kRows == 1 || kCols == 1) {  // a vector: a flat array
      node.expectArraySize(static_cast<std::size_t>(kRows * kCols));
      for (int i = 0; i < kRows * kCols; ++i)
        out(i) = node.element(static_cast<std::size_t>(i)).template as<Scalar>();
    } else {  // a matrix: an array of rows
      node.expectArraySize(static_cast<std::size_t>(kRows), "rows");
      for (int r = 0; r < kRows; ++r) {
        const Reader row = node.element(static_cast<std::size_t>(r));
        row.expectArraySize(static_cast<std::size_t>(kCols));
        for (int c = 0; c < kCols; ++c) out(r, c) = row.element(static_cast<std::size_t>(c)).template as<Scalar>();
      }
    }
    return out;
  }
};

// ---------------------------------------------------------------------------------------------
template <class T, class... Rules>
T Reader::readAt(const Reader& node, const T* fallback, const Rules&... rules) {
  T value = [&] {
    if constexpr (detail::HasReadParams<T>) {
      if (fallback != nullptr) {  // an optional struct: start from the fallback, read what is there
        node.openObject();
        T v = *fallback;
        Reader r = node;
        readParams(r, v);
        return v;
      }
    }
    return Decoder<T>::decode(node);
  }();
  (checkRule(node, value, rules), ...);
  return value;
}

template <class T, class Rule>
void Reader::checkRule(const Reader& node, const T& value, const Rule& rule) {
  if constexpr (requires { { rule.holds(value) } -> std::convertible_to<bool>; }) {
    if (!rule.holds(value)) node.failRange(rule.describe());
  } else if constexpr (detail::IsStdArray<T>::value || detail::IsStdVector<T>::value) {
    for (std::size_t i = 0; i < value.size(); ++i) checkRule(node.element(i), value[i], rule);
  } else if constexpr (detail::FixedEigen<T>) {
    if constexpr (T::RowsAtCompileTime == 1 || T::ColsAtCompileTime == 1) {
      for (Eigen::Index i = 0; i < value.size(); ++i)
        checkRule(node.element(static_cast<std::size_t>(i)), value(i), rule);
    } else {
      for (Eigen::Index r = 0; r < value.rows(); ++r)
        for (Eigen::Index c = 0; c < value.cols(); ++c)
          checkRule(node.element(static_cast<std::size_t>(r)).element(static_cast<std::size_t>(c)), value(r, c),
                    rule);
    }
  } else {
    static_assert(detail::kAlwaysFalse<T>,
                  "wolfpack::params::Reader::required<T>(key, rules...): a rule does not apply to T nor to its "
                  "elements");
  }
}

}  // namespace wolfpack::params
