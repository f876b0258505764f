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
//   ImuNoiseParams readImu(const std::string& json_file) {
//     params::Reader root = params::Reader::fromFile(json_file);   // or Reader::fromText(text)
//     auto imu = root.child("sensors").required<ImuNoiseParams>("imu");
//     root.finish();  // throws [wolfpack.param.unknown_key] /sensors/imu/acc_nosie: unknown key, did you mean "acc_noise"?
//     return imu;
//   }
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
//   * This header does not include nlohmann-json (only its forward declarations): the document, the
//     walk and the final check are compiled once in wolfpack::json (src/params/reader.cpp); the
//     templates here (the decoders, the rules) call them. A TU that reads a whole Problem's parameters
//     paid 4.6 s of CPU and 214 MB at -O2 for the JSON library when it was inline (hello_wolfpack).
//     Code that wants the document itself (`json()`, `required<nlohmann::json>`) includes
//     <nlohmann/json.hpp>, or params/load.hpp for `parse`/`load`.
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

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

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

// What all readers of one document share: the document and, per opened object, the keys asked for
// (src/params/reader.cpp).
struct Session;

// A JSON integer as read: its sign decides which member holds it.
struct Integer {
  bool is_unsigned = false;
  std::uint64_t u = 0;
  std::int64_t i = 0;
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
  explicit Reader(nlohmann::json document);
  // The root reader of a JSON file or text (comments allowed); wolfpack.param.file / .parse errors.
  [[nodiscard]] static Reader fromFile(const std::filesystem::path& path);
  [[nodiscard]] static Reader fromText(std::string_view text, const std::string& source = "<string>");

  // --- values ---------------------------------------------------------------------------------
  // The value of `key`, which must be present; rules are checked on it.
  template <class T, class... Rules>
  [[nodiscard]] T required(std::string_view key, const Rules&... rules) const {
    return readAt<T>(at(key), nullptr, rules...);
  }

  // The value of `key` if present (rules checked), else `fallback` (not checked).
  template <class T, class... Rules>
  [[nodiscard]] T optional(std::string_view key, const T& fallback, const Rules&... rules) const {
    const std::optional<Reader> value = optionalMember(key);
    if (!value) return fallback;
    return readAt<T>(*value, &fallback, rules...);
  }

  // This reader's own value as a T (used by decoders; also for a document whose root is a value).
  template <class T, class... Rules>
  [[nodiscard]] T as(const Rules&... rules) const {
    return readAt<T>(*this, nullptr, rules...);
  }

  // The value under `key` as a reader of its own (required; asked for, not opened).
  [[nodiscard]] Reader at(std::string_view key) const;
  // Asks for `key` (it counts as known, present or not) and says whether it is present.
  [[nodiscard]] bool ask(std::string_view key) const;
  // Asks for `key` and fails with wolfpack.param.missing when it is absent.
  void require(std::string_view key) const;

  // --- structure ------------------------------------------------------------------------------
  // The object under `key` (required).
  [[nodiscard]] Reader child(std::string_view key) const;
  // The object under `key`, or nothing when the key is absent.
  [[nodiscard]] std::optional<Reader> optionalChild(std::string_view key) const;
  // The objects of the array under `key` (required; each element must be an object).
  [[nodiscard]] std::vector<Reader> children(std::string_view key) const;
  // A cursor onto element i of this array (type error if this is not an array or i is past its end).
  [[nodiscard]] Reader element(std::size_t i) const;

  // --- looking without reading ----------------------------------------------------------------
  [[nodiscard]] bool has(std::string_view key) const;
  [[nodiscard]] std::vector<std::string> keys() const;
  [[nodiscard]] const std::string& path() const noexcept { return path_; }  // JSON pointer, "" = root
  [[nodiscard]] const nlohmann::json& json() const noexcept { return *node_; }
  // This value as compact JSON text, shortened for messages (what errors show after "got").
  [[nodiscard]] std::string shortText() const;

  // --- the final check ------------------------------------------------------------------------
  // Throws wolfpack.param.unknown_key for the first key, in an object opened under this reader,
  // that nothing asked for.
  void finish() const;

  // --- for decoders ---------------------------------------------------------------------------
  // Type errors at this reader's path, with its value in the message.
  [[noreturn]] void failType(std::string rule) const;
  [[noreturn]] void failRange(std::string rule) const;
  void expectObject() const;
  void expectArray() const;
  void expectArraySize(std::size_t n, std::string_view what = "elements") const;
  // The number of elements of this array (type error if it is not one).
  [[nodiscard]] std::size_t arraySize() const;
  // Marks this object as read-through: its keys must all be asked for by the time of finish().
  void openObject() const;
  // This value as a scalar; a type error when it is not one of that JSON type.
  [[nodiscard]] bool boolean() const;
  [[nodiscard]] detail::Integer integer() const;
  [[nodiscard]] double number() const;
  [[nodiscard]] std::string string() const;

 private:
  Reader(std::shared_ptr<detail::Session> session, const nlohmann::json* node, std::string path)
      : session_(std::move(session)), node_(node), path_(std::move(path)) {}

  // The member `key` of this object (asked for), or nothing when absent.
  std::optional<Reader> optionalMember(std::string_view key) const;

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
  static bool decode(const Reader& node) { return node.boolean(); }
};

template <class T>
struct Decoder<T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>>> {
  static T decode(const Reader& node) {
    const detail::Integer j = node.integer();
    if (!(j.is_unsigned ? std::in_range<T>(j.u) : std::in_range<T>(j.i)))
      node.failRange("must be in [" + std::to_string(std::numeric_limits<T>::min()) + ", " +
                     std::to_string(std::numeric_limits<T>::max()) + "]");
    return j.is_unsigned ? static_cast<T>(j.u) : static_cast<T>(j.i);
  }
};

template <class T>
struct Decoder<T, std::enable_if_t<std::is_floating_point_v<T>>> {
  static T decode(const Reader& node) {
    const double v = node.number();
    if (std::abs(v) > static_cast<double>(std::numeric_limits<T>::max()))
      node.failRange("must be finite in " + std::string(sizeof(T) == sizeof(float) ? "float" : "double"));
    return static_cast<T>(v);
  }
};

template <>
struct Decoder<std::string> {
  static std::string decode(const Reader& node) { return node.string(); }
};

// The value as is (a copy of the document's node): the caller includes <nlohmann/json.hpp>.
template <>
struct Decoder<nlohmann::json> {
  static nlohmann::json decode(const Reader& node);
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
    const std::size_t n = node.arraySize();
    std::vector<E, A> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) out.push_back(node.element(i).template as<E>());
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
