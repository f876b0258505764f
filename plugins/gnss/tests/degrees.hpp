// plugins/gnss/tests/degrees.hpp — deg(d, m, s): degrees, minutes, seconds in radians, as the
// published geodetic examples write their angles.
#pragma once

#include <numbers>

namespace wolfpack::gnss::test {

inline double deg(double d, double m = 0, double s = 0) { return (d + m / 60 + s / 3600) * std::numbers::pi / 180; }

}  // namespace wolfpack::gnss::test
