// wolfpack/params/error.hpp — the one exception type of params/, with a stable id and a JSON path.
//
// What it is for
// --------------
// Every rejected parameter file ends in a `params::Error`, whose message names the thing, the rule
// and the value, always in the same shape:
//
//   [<id>] <where>: <rule>[, got <value>]
//
//   [wolfpack.param.range] /sensors/imu/acc_noise: must be > 0, got -1
//   [wolfpack.param.missing] /sensors/imu/gyro_noise: required key is missing
//   [wolfpack.param.unknown_key] /sensors/imu/acc_nosie: unknown key, did you mean "acc_noise"?
//   [wolfpack.param.file] /path/x.json: cannot open file
//
// <where> is the JSON pointer of the offending value (RFC 6901, "/" printed for the root), or the
// file name for `file` and `parse` errors. Tests and tools match on `kind()` / `id()`, never on the
// text; people read the text.
//
// Ids (stable; never renamed, only added):
//   wolfpack.param.unknown_key  a key that nothing read (misspelled, or not part of this type)
//   wolfpack.param.missing      a required key is absent
//   wolfpack.param.type         wrong JSON type or shape (number vs string, 1.5 for an integer,
//                               wrong number of elements)
//   wolfpack.param.range        a rule failed (positive, inRange, oneOf, …) or an integer overflows
//   wolfpack.param.file         the file cannot be opened
//   wolfpack.param.parse        the text is not JSON (with nlohmann's byte, line and column)
//
// WARNING
// -------
//   * `path()` is the raw JSON pointer: the root is "" there although the message prints "/".
//   * `value()` is the offending JSON value as compact JSON text, shortened to 60 characters; it is
//     empty for ids that have no value (missing, unknown_key, file, parse).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace wolfpack::params {

enum class ErrorKind { UnknownKey, Missing, Type, Range, File, Parse };

[[nodiscard]] constexpr std::string_view errorId(ErrorKind kind) noexcept {
  switch (kind) {
    case ErrorKind::UnknownKey: return "wolfpack.param.unknown_key";
    case ErrorKind::Missing: return "wolfpack.param.missing";
    case ErrorKind::Type: return "wolfpack.param.type";
    case ErrorKind::Range: return "wolfpack.param.range";
    case ErrorKind::File: return "wolfpack.param.file";
    case ErrorKind::Parse: return "wolfpack.param.parse";
  }
  return "wolfpack.param.unknown";
}

class Error : public std::runtime_error {
 public:
  // `where`: a JSON pointer ("" = root) or, for File/Parse, a file name.
  Error(ErrorKind kind, std::string where, std::string rule, std::string value = {})
      : std::runtime_error(format(kind, where, rule, value)),
        kind_(kind),
        path_(std::move(where)),
        rule_(std::move(rule)),
        value_(std::move(value)) {}

  [[nodiscard]] ErrorKind kind() const noexcept { return kind_; }
  [[nodiscard]] std::string_view id() const noexcept { return errorId(kind_); }
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] const std::string& rule() const noexcept { return rule_; }
  [[nodiscard]] const std::string& value() const noexcept { return value_; }

  // "[id] path: rule, got value" (src/params/reader.cpp: compiled once, not at every throw).
  [[nodiscard]] static std::string format(ErrorKind kind, std::string_view where, std::string_view rule,
                                          std::string_view value);

 private:
  ErrorKind kind_;
  std::string path_;
  std::string rule_;
  std::string value_;
};

}  // namespace wolfpack::params
