// wolfpack/state/time_stamp_io.hpp — printing TimeStamp and Duration (not embedded-safe: <ostream>).
//
// What it is for: logs, the tree printer and TUM trajectories print times as seconds with exactly
// nine decimals, computed from the integer nanoseconds (never through a double):
//
//   std::cout << TimeStamp::fromSeconds(1.5);              // 1.500000000
//   std::cout << Duration::fromNanoseconds(-1);            // -0.000000001
//
// Invariants: the text is `secondsText(x).view()` (state/time_stamp.hpp); it honours the stream's
// width and fill like any string, and ignores precision and floatfield.
//
// WARNING:
//   * Include this header only where iostreams are allowed (not in meta/lie/state/motion headers).
//   * Duration prints without a unit, like TimeStamp.
#pragma once

#include <ostream>

#include "wolfpack/state/time_stamp.hpp"

namespace wolfpack {

inline std::ostream& operator<<(std::ostream& os, TimeStamp t) { return os << secondsText(t).view(); }
inline std::ostream& operator<<(std::ostream& os, Duration d) { return os << secondsText(d).view(); }

}  // namespace wolfpack
