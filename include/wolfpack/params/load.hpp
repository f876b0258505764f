// wolfpack/params/load.hpp — reading a parameter file or string into a JSON document.
//
// What it is for
// --------------
// The two entry points of params/: `load(path)` reads a file, `parse(text)` a string; both return
// the nlohmann::json document to hand to a `params::Reader` (or to an estimator's constructor), and
// both fail with a `params::Error`:
//
//   [wolfpack.param.file] /path/x.json: cannot open file
//   [wolfpack.param.parse] /path/x.json: invalid JSON at byte 7: parse error at line 1, column 7: …
//
// Minimal use
// -----------
//   params::Reader root(params::load(json_file));
//   params::Reader inline_(params::parse(R"({"acc_noise": 0.01})"));
//
// Invariants
// ----------
//   * `//` and `/* */` comments are accepted (parameter files are written by people); nothing else
//     beyond RFC 8259 JSON is.
//   * The parse message keeps nlohmann's own text (byte offset, line, column, last read) after its
//     "[json.exception.parse_error.N] " prefix. Every exception of the parser becomes a
//     params::Error (a number beyond double's range, 1e400, too).
//
// WARNING
// -------
//   * `parse(text, source)` uses `source` only in messages; the default is "<string>".
//   * A directory, an unreadable file and a missing file all give `wolfpack.param.file`.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "wolfpack/params/error.hpp"

namespace wolfpack::params {

namespace detail {
// nlohmann's text without its "[json.exception.<kind>.<id>] " prefix.
inline std::string withoutPrefix(const nlohmann::json::exception& e) {
  std::string text = e.what();
  const std::size_t prefixEnd = text.find("] ");
  if (text.rfind("[json.exception.", 0) == 0 && prefixEnd != std::string::npos) text.erase(0, prefixEnd + 2);
  return text;
}
inline Error parseError(const nlohmann::json::parse_error& e, const std::string& source) {
  return Error(ErrorKind::Parse, source, "invalid JSON at byte " + std::to_string(e.byte) + ": " + withoutPrefix(e));
}
// Anything else the parser throws is a parse error too: a number too large for a double (1e400,
// out_of_range.406) reached callers that catch params::Error as nlohmann's exception.
inline Error parseError(const nlohmann::json::exception& e, const std::string& source) {
  return Error(ErrorKind::Parse, source, "invalid JSON: " + withoutPrefix(e));
}

template <class Parse>
nlohmann::json parseOrThrow(Parse&& parse, const std::string& source) {
  try {
    return parse();
  } catch (const nlohmann::json::parse_error& e) {
    throw parseError(e, source);
  } catch (const nlohmann::json::exception& e) {
    throw parseError(e, source);
  }
}
}  // namespace detail

// The JSON document in `text`; `source` names it in error messages.
[[nodiscard]] inline nlohmann::json parse(std::string_view text, const std::string& source = "<string>") {
  return detail::parseOrThrow(
      [&] {
        return nlohmann::json::parse(text.begin(), text.end(), /*cb=*/nullptr, /*allow_exceptions=*/true,
                                     /*ignore_comments=*/true);
      },
      source);
}

// The JSON document in the file at `path`.
[[nodiscard]] inline nlohmann::json load(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(ErrorKind::File, name, "cannot open file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::File, name, "cannot open file");
  return detail::parseOrThrow(
      [&] { return nlohmann::json::parse(in, /*cb=*/nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true); },
      name);
}

}  // namespace wolfpack::params
