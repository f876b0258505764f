// compare_output — the numeric comparison of wolfpack_add_firmware_test (cmake/WolfpackFirmware.cmake).
//
//   compare_output <reference> <actual> <rtol> <atol>
//
// Both files are a program's stdout: the host build's (reference, usually in double) and the board's
// (usually in float). Lines starting with '#' and blank lines are notes and are skipped. The remaining
// lines must correspond one to one, and each line must have the same words with its numbers replaced
// by a placeholder; every number must satisfy |actual - reference| <= atol + rtol * |reference|.
// At least one number must be compared. Exit status 0 when everything matches, 1 otherwise (with the offending lines), 2 on usage errors.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

namespace {

struct Line {
  int number;           // 1-based line number in its file
  std::string text;     // as printed
  std::string shape;    // text with every number replaced by '@'
  std::vector<double> values;
};

bool readLines(const char* path, std::vector<Line>& out) {
  std::ifstream in(path);
  if (!in) return false;
  // A number: optional sign, digits with optional fraction (or a bare fraction), optional exponent;
  // also inf/nan as printed by printf, so that a diverging run is reported as a mismatch.
  static const std::regex kNumber(R"([-+]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|inf|nan))",
                                  std::regex::icase);
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos || text[first] == '#') continue;
    Line line{n, text, {}, {}};
    std::string::const_iterator from = text.cbegin();
    for (std::sregex_iterator it(text.cbegin(), text.cend(), kNumber), end; it != end; ++it) {
      line.shape.append(from, (*it)[0].first);
      line.shape += '@';
      line.values.push_back(std::strtod(it->str().c_str(), nullptr));
      from = (*it)[0].second;
    }
    line.shape.append(from, text.cend());
    out.push_back(std::move(line));
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: compare_output <reference> <actual> <rtol> <atol>\n";
    return 2;
  }
  const double rtol = std::strtod(argv[3], nullptr), atol = std::strtod(argv[4], nullptr);
  std::vector<Line> ref, act;
  if (!readLines(argv[1], ref) || !readLines(argv[2], act)) {
    std::cerr << "compare_output: cannot read " << argv[1] << " or " << argv[2] << '\n';
    return 2;
  }
  int failures = 0;
  std::size_t count = 0;
  double max_abs = 0, max_rel = 0;
  if (ref.size() != act.size()) {
    std::cerr << "compare_output: " << ref.size() << " result lines on the host, " << act.size()
              << " on the board\n";
    ++failures;
  }
  for (std::size_t i = 0; i < std::min(ref.size(), act.size()); ++i) {
    const Line& r = ref[i];
    const Line& a = act[i];
    if (r.shape != a.shape || r.values.size() != a.values.size()) {
      std::cerr << "line " << a.number << " has another form than the host's line " << r.number << ":\n  host:  "
                << r.text << "\n  board: " << a.text << '\n';
      ++failures;
      continue;
    }
    for (std::size_t k = 0; k < r.values.size(); ++k) {
      ++count;
      const double diff = std::fabs(a.values[k] - r.values[k]);
      const bool finite = std::isfinite(a.values[k]) && std::isfinite(r.values[k]);
      if (finite) {
        max_abs = std::max(max_abs, diff);
        if (r.values[k] != 0) max_rel = std::max(max_rel, diff / std::fabs(r.values[k]));
      }
      if (!finite || !(diff <= atol + rtol * std::fabs(r.values[k]))) {
        std::cerr << "line " << a.number << ", number " << k + 1 << ": board " << a.values[k] << ", host "
                  << r.values[k] << " (|diff| " << diff << " > " << atol << " + " << rtol << "*|host|)\n  host:  "
                  << r.text << "\n  board: " << a.text << '\n';
        ++failures;
      }
    }
  }
  if (count == 0) {
    std::cerr << "compare_output: no numbers to compare (a firmware test must print its results)\n";
    ++failures;
  }
  std::printf("compare_output: %zu numbers on %zu lines, max |diff| %.3g, max rel %.3g (rtol %g, atol %g): %s\n",
              count, act.size(), max_abs, max_rel, rtol, atol, failures ? "MISMATCH" : "match");
  return failures ? 1 : 0;
}
