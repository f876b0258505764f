// wolfpack/io/detail/text_lines.hpp — the line parser shared by the text dataset readers (EuRoC CSV,
// TUM trajectories). Not API: the readers in io/*.hpp are.
//
// What: readRows<N, Row>(path, separator, stamp format, make) reads every data line of a text file of
// N numbers per line — a time stamp first, then N−1 finite doubles — and returns make(t, values,
// where) for each. Lines that are empty or whose first non-blank character is '#' are comments;
// every other line is data and must parse, or io::ReadError names the file and the line:
//   [wolfpack.io.parse] data.csv:3: expected 7 comma-separated numbers, got 6
//   [wolfpack.io.parse] data.csv:3: field 3 is not a finite number: "abc"
//   [wolfpack.io.parse] data.csv:3: field 1 is not a time stamp in ns: "2e3"
//   [wolfpack.io.parse] data.csv:3: time stamp 1000 does not increase
// Fields are checked in order, so the first bad field is reported before a wrong field count.
//
// Invariants: stamps strictly increase, or do not decrease where the reader says so (the message
// quotes the stamp as written in the file);
// a trailing '\r' (CRLF files) and blanks around comma-separated fields are accepted; a '\r' inside
// a line (CR-only line ends) is an error; a reader may name its column-name header line, skipped.
//   * StampFormat kNanoseconds: a decimal integer (no sign, exponent or point rules beyond
//     std::from_chars of int64).
//   * StampFormat kSeconds: decimal seconds; plain decimal text ("1403715273.262142976") converts
//     exactly to integer ns (a 10th decimal rounds, half away from zero); exponent notation
//     ("1.536e+09") goes through a double and keeps only its ~16 significant digits.
//
// WARNING
//  * Separator::kCommaOrWhitespace decides per line: a line containing a ',' is comma-separated,
//    otherwise fields are runs of non-blank characters. Mixed "1, 2 3" is therefore 2 fields.
#pragma once

#include <wolfpack/io/error.hpp>
#include <wolfpack/state/time_stamp.hpp>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace wolfpack::io::detail {

inline std::string baseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

inline std::ifstream openOrThrow(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ReadError("wolfpack.io.file", path, "cannot open file");
  return in;
}

/// Writes a whole file's text to `out` (a file named `name` in messages) and flushes, or throws.
inline void writeAllOrThrow(std::ostream& out, const std::string& text, const std::string& name) {
  out << text;
  out.flush();
  if (!out) throw WriteError("wolfpack.io.file", name, "write failed");
}

/// write(out, name) on `path`, created or truncated; io::WriteError when it cannot be created.
template <class Write>
void writeFileOrThrow(const std::string& path, Write&& write) {
  std::ofstream out(path);
  if (!out) throw WriteError("wolfpack.io.file", path, "cannot create file");
  write(out, baseName(path));
}

inline bool isComment(std::string_view line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string_view::npos || line[first] == '#';
}

inline bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

inline std::string_view trim(std::string_view tok) {
  while (!tok.empty() && isBlank(tok.front())) tok.remove_prefix(1);
  while (!tok.empty() && isBlank(tok.back())) tok.remove_suffix(1);
  return tok;
}

/// A finite double, the whole token (strtod: from_chars for double is not in every libstdc++ 12
/// build path).
inline bool parseFinite(std::string_view tok, double& value) {
  if (tok.empty()) return false;
  const std::string s(tok);
  char* stop = nullptr;
  errno = 0;
  value = std::strtod(s.c_str(), &stop);
  return stop == s.c_str() + s.size() && errno == 0 && std::isfinite(value);
}

/// A decimal int64, the whole token.
inline bool parseNanoseconds(std::string_view tok, std::int64_t& ns) {
  if (tok.empty()) return false;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), ns);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size();
}

/// Decimal seconds → ns: exact for plain decimal text, through a double for exponent notation.
inline bool parseSeconds(std::string_view tok, std::int64_t& ns) {
  std::size_t i = 0;
  const bool negative = !tok.empty() && tok[0] == '-';
  if (!tok.empty() && (tok[0] == '-' || tok[0] == '+')) ++i;
  std::int64_t whole = 0, frac = 0;
  int whole_digits = 0, frac_digits = 0;
  bool round_up = false, too_large = false;
  auto digit = [&](std::size_t k) { return k < tok.size() && tok[k] >= '0' && tok[k] <= '9'; };
  for (; digit(i); ++i, ++whole_digits) {
    whole = whole * 10 + (tok[i] - '0');
    if (whole >= 9'200'000'000) too_large = true;  // TimeStamp's range (time_stamp.hpp), no overflow below
    if (too_large) whole = 9'200'000'000;
  }
  if (i < tok.size() && tok[i] == '.') {
    for (++i; digit(i); ++i, ++frac_digits) {
      if (frac_digits < 9) frac = frac * 10 + (tok[i] - '0');
      if (frac_digits == 9) round_up = tok[i] >= '5';
    }
  }
  if (i == tok.size() && whole_digits + frac_digits > 0) {  // plain decimal text: exact
    if (too_large) return false;
    for (int k = frac_digits; k < 9; ++k) frac *= 10;
    const std::int64_t magnitude = whole * 1'000'000'000 + frac + (round_up ? 1 : 0);
    ns = negative ? -magnitude : magnitude;
    return true;
  }
  double s = 0;
  if (!parseFinite(tok, s)) return false;
  const auto t = TimeStamp::tryFromSeconds(s);
  if (!t) return false;
  ns = t->ns();
  return true;
}

struct StampFormat {
  bool (*parse)(std::string_view, std::int64_t&);
  const char* description;  // "field 1 is not a <description>"
};
inline constexpr StampFormat kNanoseconds{parseNanoseconds, "time stamp in ns"};
inline constexpr StampFormat kSeconds{parseSeconds, "time stamp in s"};

enum class Separator { kComma, kWhitespace, kCommaOrWhitespace };

/// Calls field(k, token) for each field of the line (k from 0, tokens trimmed); returns the count.
template <class Field>
int forEachField(std::string_view line, Separator sep, Field&& field) {
  int count = 0;
  if (sep == Separator::kComma) {
    for (std::size_t pos = 0; pos <= line.size();) {
      std::size_t end = line.find(',', pos);
      if (end == std::string_view::npos) end = line.size();
      field(count++, trim(line.substr(pos, end - pos)));
      pos = end + 1;
    }
    return count;
  }
  for (std::size_t pos = 0;;) {
    while (pos < line.size() && isBlank(line[pos])) ++pos;
    if (pos == line.size()) return count;
    std::size_t end = pos;
    while (end < line.size() && !isBlank(line[end])) ++end;
    field(count++, line.substr(pos, end - pos));
    pos = end;
  }
}

/// Splits a line into exactly N numbers: the stamp (in `stamp_format`) and N−1 finite doubles.
/// Returns the stamp's text as written.
template <int N>
std::string parseLine(std::string_view line, const std::string& where, Separator sep, StampFormat stamp_format,
                      std::int64_t& stamp, double (&values)[N - 1]) {
  if (sep == Separator::kCommaOrWhitespace)
    sep = line.find(',') != std::string_view::npos ? Separator::kComma : Separator::kWhitespace;
  std::string stamp_text;
  const int count = forEachField(line, sep, [&](int field, std::string_view tok) {
    if (field >= N) return;
    const bool ok = field == 0 ? stamp_format.parse(tok, stamp) : parseFinite(tok, values[field - 1]);
    if (!ok)
      throw ReadError("wolfpack.io.parse", where,
                      "field " + std::to_string(field + 1) + " is not a " +
                          (field == 0 ? stamp_format.description : "finite number") + ": \"" + std::string(tok) +
                          "\"");
    if (field == 0) stamp_text = tok;
  });
  if (count != N)
    throw ReadError("wolfpack.io.parse", where,
                    "expected " + std::to_string(N) + (sep == Separator::kComma ? " comma" : " space") +
                        "-separated numbers, got " + std::to_string(count));
  return stamp_text;
}

/// Whether a file's stamps must strictly increase (one sample per stamp) or may repeat (several
/// records of one instant, e.g. MRCLAM's sightings of one image).
enum class StampOrder { kIncreasing, kNonDecreasing };

/// Every data line of a text file of N numbers per line → make(t, values, where), stamps strictly
/// increasing (or non-decreasing, by `order`). `where` ("file:line") is for make's own checks.
/// `header`, when given, is the format's column-name line (e.g. "t_ns,x,y,z,sigma"): as the first
/// non-comment line, blanks ignored, it is skipped, as a '#' line is; anything else there is data.
template <int N, class Row, class Make>
std::vector<Row> readRows(const std::string& path, Separator sep, StampFormat stamp_format, Make make,
                          std::string_view header = {}, StampOrder order = StampOrder::kIncreasing) {
  std::ifstream in = openOrThrow(path);
  std::vector<Row> rows;
  std::string line;
  const std::string name = baseName(path);
  bool first_data_line = true;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = name + ":" + std::to_string(number);
    // A '\r' before the end: CR-only line ends, where the whole file is one line (a '#' first made
    // it one comment, and the file read as empty).
    if (const auto cr = line.find('\r'); cr != std::string::npos && line.find_first_not_of("\r", cr) != std::string::npos)
      throw ReadError("wolfpack.io.parse", where, "carriage return inside a line: CR-only line ends? (use LF or CRLF)");
    if (isComment(line)) continue;
    if (first_data_line && !header.empty()) {
      first_data_line = false;
      std::string compact;
      for (char c : line)
        if (!isBlank(c)) compact += c;
      if (compact == header) continue;
    }
    first_data_line = false;
    std::int64_t stamp = 0;
    double values[N - 1];
    const std::string stamp_text = parseLine<N>(line, where, sep, stamp_format, stamp, values);
    const TimeStamp t = TimeStamp::fromNanoseconds(stamp);
    if (!rows.empty() && (t < rows.back().t || (t == rows.back().t && order == StampOrder::kIncreasing)))
      throw ReadError("wolfpack.io.parse", where,
                      "time stamp " + stamp_text + (t == rows.back().t ? " does not increase" : " goes back"));
    rows.push_back(make(t, values, where));
  }
  if (in.bad()) throw ReadError("wolfpack.io.file", path, "read error");
  return rows;
}

}  // namespace wolfpack::io::detail
