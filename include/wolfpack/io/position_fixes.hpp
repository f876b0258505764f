// wolfpack/io/position_fixes.hpp — position fixes as CSV: `t_ns,x,y,z,sigma` per line.
//
// What: readPositionFixes() reads fixes in a local metric frame (the GNSS example's ENU frame):
// integer nanoseconds, the position [m] and one isotropic standard deviation [m];
// writePositionFixes() writes a file that reads back bit for bit. This is the exchange format that
// lets another tool's fix set (or this library's synthesized one) be replayed exactly.
//
// Minimal use:
//   io::writePositionFixes(path, fixes);   // "# t_ns,x,y,z,sigma" + one line each
//   std::vector<io::PositionFix> back = io::readPositionFixes(path);   // == fixes
//
// Invariants: as every reader here (io/detail/text_lines.hpp): '#' lines and empty lines are
// comments, and so is a first line `t_ns,x,y,z,sigma` (the column names); any other line has
// exactly 5 comma-separated finite numbers, stamps strictly increase, sigma > 0, or io::ReadError
// names the file and the line. Nothing is skipped silently; a file of no fix reads as empty.
//
// WARNING: a file is one sensor's clean record, so NaN values or stamps out of order are errors of
// the file here; the estimator's own rules for such data (refuse and count) apply to data handed to
// Problem::process, not to this reader.
#pragma once

#include <wolfpack/io/detail/text_lines.hpp>
#include <wolfpack/io/error.hpp>
#include <wolfpack/state/time_stamp.hpp>

#include <Eigen/Core>

#include <charconv>
#include <cmath>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace wolfpack::io {

struct PositionFix {
  TimeStamp t;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // [m], local frame
  double sigma = 1.0;                           // [m], per axis
};

inline std::vector<PositionFix> readPositionFixes(const std::string& path) {
  return detail::readRows<5, PositionFix>(path, detail::Separator::kComma, detail::kNanoseconds,
                                          [](TimeStamp t, const double (&v)[4], const std::string& where) {
    if (!(v[3] > 0)) throw ReadError("wolfpack.io.parse", where, "sigma must be > 0, got " + std::to_string(v[3]));
    return PositionFix{t, Eigen::Vector3d(v[0], v[1], v[2]), v[3]};
  }, "t_ns,x,y,z,sigma");
}

/// Writes `# t_ns,x,y,z,sigma` and one line per fix (the shortest text of each double).
inline void writePositionFixes(std::ostream& out, const std::vector<PositionFix>& fixes, const std::string& name = "stream") {
  std::string text = "# t_ns,x,y,z,sigma\n";
  for (std::size_t k = 0; k < fixes.size(); ++k) {
    const std::string where = name + ":" + std::to_string(k + 2);
    const PositionFix& f = fixes[k];
    if (!f.p.allFinite() || !(f.sigma > 0) || !std::isfinite(f.sigma))
      throw WriteError("wolfpack.io.value", where, "fix " + std::to_string(k) + " is not finite or has sigma <= 0");
    if (k > 0 && f.t <= fixes[k - 1].t)
      throw WriteError("wolfpack.io.value", where, "time stamp " + std::to_string(f.t.ns()) + " does not increase");
    text += std::to_string(f.t.ns());
    for (double v : {f.p.x(), f.p.y(), f.p.z(), f.sigma}) {
      char buf[32];
      text += ',';
      text.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    }
    text += '\n';
  }
  detail::writeAllOrThrow(out, text, name);
}

inline void writePositionFixes(const std::string& path, const std::vector<PositionFix>& fixes) {
  detail::writeFileOrThrow(path, [&](std::ostream& out, const std::string& name) { writePositionFixes(out, fixes, name); });
}

}  // namespace wolfpack::io
