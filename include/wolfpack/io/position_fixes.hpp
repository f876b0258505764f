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
//   auto synthesized = io::synthesizeFixes(truth, 5.0, 0.2, lever, 42);   // from a ground truth (t, p, q)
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

#include <wolfpack/io/detail/io_inline.hpp>
#include <wolfpack/io/detail/text_lines.hpp>
#include <wolfpack/io/error.hpp>
#include <wolfpack/state/time_stamp.hpp>
#include <wolfpack/io/noise.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <optional>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace wolfpack::io {

struct PositionFix {
  TimeStamp t;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // [m], local frame
  double sigma = 1.0;                           // [m], per axis
};

/// The fixes in `path`: `t_ns,x,y,z,sigma` lines, time stamps strictly increasing, sigma > 0.
WOLFPACK_IO_INLINE std::vector<PositionFix> readPositionFixes(const std::string& path);
/// Writes `# t_ns,x,y,z,sigma` and one line per fix (the shortest text of each double).
WOLFPACK_IO_INLINE void writePositionFixes(std::ostream& out, const std::vector<PositionFix>& fixes,
                                           const std::string& name = "stream");
WOLFPACK_IO_INLINE void writePositionFixes(const std::string& path, const std::vector<PositionFix>& fixes);

/// Fixes of an antenna at `lever` (body frame) on a ground truth (elements with t, p, q: io::EurocState):
/// on the grid t0 + k/rate_hz, each at the first truth stamp at or after its grid time (1 ms early is
/// still on time: truth stamps jitter by microseconds), with white noise σ per axis from
/// std::mt19937(seed). Throws std::invalid_argument for a rate that is not > 0 or rounds to a 0 ns period.
template <class Truth>
std::vector<PositionFix> synthesizeFixes(const std::vector<Truth>& truth, double rate_hz, double sigma,
                                         const Eigen::Vector3d& lever, std::uint32_t seed) {
  std::vector<PositionFix> fixes;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const Duration period = Duration::fromSeconds(1.0 / rate_hz), early = Duration::fromSeconds(1e-3);
  if (!(rate_hz > 0) || period <= Duration())  // 1e10 Hz rounds to a 0 ns period: the grid never advanced
    throw std::invalid_argument("fix rate " + std::to_string(rate_hz) + " Hz: must be > 0 with a period of at least 1 ns");
  std::optional<TimeStamp> next;
  for (const auto& x : truth) {
    if (next && x.t + early < *next) continue;
    const Eigen::Vector3d antenna = x.p + x.q * lever;
    fixes.push_back({x.t, antenna + sigma * drawVector<3>(n, rng), sigma});
    next = next ? *next + period : x.t + period;
    // The first grid time after x.t + early, in one step (a loop of period steps took 1e8 of them at 1e9 Hz).
    if (*next <= x.t + early) *next += period * ((x.t + early - *next).ns() / period.ns() + 1);
  }
  return fixes;
}

#if WOLFPACK_IO_DEFINITIONS  // io/detail/io_inline.hpp

WOLFPACK_IO_INLINE std::vector<PositionFix> readPositionFixes(const std::string& path) {
  return detail::readRows<5, PositionFix>(path, detail::Separator::kComma, detail::kNanoseconds,
                                          [](TimeStamp t, const double (&v)[4], const std::string& where) {
    if (!(v[3] > 0)) throw ReadError("wolfpack.io.parse", where, "sigma must be > 0, got " + std::to_string(v[3]));
    return PositionFix{t, Eigen::Vector3d(v[0], v[1], v[2]), v[3]};
  }, "t_ns,x,y,z,sigma");
}

WOLFPACK_IO_INLINE void writePositionFixes(std::ostream& out, const std::vector<PositionFix>& fixes, const std::string& name) {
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

WOLFPACK_IO_INLINE void writePositionFixes(const std::string& path, const std::vector<PositionFix>& fixes) {
  detail::writeFileOrThrow(path, [&](std::ostream& out, const std::string& name) { writePositionFixes(out, fixes, name); });
}

#endif  // WOLFPACK_IO_DEFINITIONS

}  // namespace wolfpack::io
