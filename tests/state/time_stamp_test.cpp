#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

#include "wolfpack/state/time_stamp.hpp"
#include "wolfpack/state/time_stamp_io.hpp"

using wolfpack::Duration;
using wolfpack::TimeStamp;

namespace {
template <class T>
std::string printed(const T& x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

// Everything is constexpr.
static_assert(TimeStamp::fromSeconds(1.5).ns() == 1'500'000'000);
static_assert(TimeStamp::fromSeconds(1.5) - TimeStamp::fromSeconds(0.5) == Duration::fromSeconds(1.0));
static_assert(wolfpack::secondsText(TimeStamp::fromNanoseconds(-1)).view() == "-0.000000001");
}  // namespace

TEST_CASE("TimeStamp: from seconds rounds to the nearest nanosecond", "[state][time]") {
  CHECK(TimeStamp::fromSeconds(0.0).ns() == 0);
  CHECK(TimeStamp::fromSeconds(0.1).ns() == 100'000'000);
  CHECK(TimeStamp::fromSeconds(1.2345678904).ns() == 1'234'567'890);  // .4 ns down
  CHECK(TimeStamp::fromSeconds(1.2345678906).ns() == 1'234'567'891);  // .6 ns up
  CHECK(TimeStamp::fromSeconds(-1.2345678906).ns() == -1'234'567'891);  // symmetric for negatives
  CHECK(TimeStamp::fromSeconds(0.4e-9).ns() == 0);
  CHECK(TimeStamp::fromSeconds(0.6e-9).ns() == 1);
  CHECK(TimeStamp::fromSeconds(-0.6e-9).ns() == -1);
  CHECK(TimeStamp::fromSeconds(2.5e-9).ns() == 3);  // the double just above 2.5e-9: away from zero
}

TEST_CASE("TimeStamp: a Unix-time stamp keeps the nanoseconds the double holds", "[state][time]") {
  // 1700000000.123456789 is not representable; the nearest double is 1700000000.1234567165374755859375.
  const double s = 1700000000.123456789;
  CHECK(TimeStamp::fromSeconds(s).ns() == 1'700'000'000'123'456'717);
  // The naive product would land on a multiple of 256 ns away.
  CHECK(static_cast<std::int64_t>(s * 1e9) != 1'700'000'000'123'456'717);
  // Round trip seconds → ns → seconds returns the same double.
  CHECK(TimeStamp::fromSeconds(s).seconds() == s);
}

TEST_CASE("TimeStamp: nanoseconds are exact and seconds() converts both parts", "[state][time]") {
  const TimeStamp t = TimeStamp::fromNanoseconds(1'000'000'001);
  CHECK(t.ns() == 1'000'000'001);
  CHECK(t.seconds() == 1.000000001);
  CHECK(TimeStamp::fromNanoseconds(-2'500'000'000).seconds() == -2.5);
  CHECK(TimeStamp().ns() == 0);
}

TEST_CASE("TimeStamp: unrepresentable seconds are refused or saturated", "[state][time]") {
  CHECK_FALSE(TimeStamp::tryFromSeconds(std::nan("")).has_value());
  CHECK_FALSE(TimeStamp::tryFromSeconds(std::numeric_limits<double>::infinity()).has_value());
  CHECK_FALSE(TimeStamp::tryFromSeconds(1e10).has_value());
  CHECK_FALSE(Duration::tryFromSeconds(-1e10).has_value());
  REQUIRE(TimeStamp::tryFromSeconds(12.25).has_value());
  CHECK(TimeStamp::tryFromSeconds(12.25)->ns() == 12'250'000'000);
  CHECK(TimeStamp::fromSeconds(std::nan("")).ns() == 0);
  CHECK(TimeStamp::fromSeconds(1e12).ns() == std::numeric_limits<std::int64_t>::max());
  CHECK(TimeStamp::fromSeconds(-1e12).ns() == std::numeric_limits<std::int64_t>::min());
}

TEST_CASE("Duration: arithmetic, negative durations and comparisons", "[state][time]") {
  const TimeStamp t0 = TimeStamp::fromSeconds(10.0);
  const TimeStamp t1 = t0 + Duration::fromMilliseconds(250);
  CHECK((t1 - t0).ns() == 250'000'000);
  CHECK((t0 - t1).ns() == -250'000'000);
  CHECK((t0 - t1).seconds() == -0.25);
  CHECK(abs(t0 - t1) == t1 - t0);
  CHECK(-(t1 - t0) == t0 - t1);
  CHECK(t1 - Duration::fromMilliseconds(250) == t0);
  CHECK(Duration::fromMilliseconds(250) + t0 == t1);
  CHECK(Duration::fromMicroseconds(3) * 2 == Duration::fromNanoseconds(6000));
  CHECK(2 * Duration::fromMicroseconds(3) == Duration::fromNanoseconds(6000));
  CHECK(Duration::fromNanoseconds(7) / 2 == Duration::fromNanoseconds(3));  // truncates
  CHECK(Duration::fromSeconds(-0.5) < Duration());
  CHECK(t0 < t1);
  CHECK(t1 >= t0);
  CHECK(t0 != t1);
  TimeStamp t = t0;
  t += Duration::fromSeconds(1.0);
  t -= Duration::fromSeconds(0.5);
  CHECK(t == TimeStamp::fromSeconds(10.5));
  Duration d = Duration::fromSeconds(1.0);
  d -= Duration::fromSeconds(3.0);
  CHECK(d.ns() == -2'000'000'000);
}

// Stamps near ±9.2e18 ns and tolerances of ~1e10 s overflowed int64 in the tree's t ± tolerance
// (undefined behaviour, found under UBSan): every operation now saturates at the range's ends.
TEST_CASE("TimeStamp and Duration: arithmetic saturates at the int64 range instead of overflowing", "[state][time]") {
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
  const TimeStamp late = TimeStamp::fromNanoseconds(kMax - 10), early = TimeStamp::fromNanoseconds(kMin + 10);
  const Duration tolerance = Duration::fromSeconds(7.8e9);  // 7.8e18 ns: fits, but t + it does not
  CHECK((late + tolerance).ns() == kMax);
  CHECK((tolerance + late).ns() == kMax);
  CHECK((early - tolerance).ns() == kMin);
  CHECK((early + (-tolerance)).ns() == kMin);
  CHECK((late - early).ns() == kMax);
  CHECK((early - late).ns() == kMin);
  CHECK((late + Duration::fromNanoseconds(10)).ns() == kMax);  // exactly fits
  CHECK((late + Duration::fromNanoseconds(-10)).ns() == kMax - 20);  // unsaturated where it fits
  CHECK((tolerance * 2).ns() == kMax);
  CHECK((tolerance * -2).ns() == kMin);
  CHECK((-2 * tolerance).ns() == kMin);
  CHECK(Duration::fromMilliseconds(kMax / 1000).ns() == kMax);
  CHECK(Duration::fromMicroseconds(kMin / 10).ns() == kMin);
  CHECK((-Duration::fromNanoseconds(kMin)).ns() == kMax);
  CHECK(abs(Duration::fromNanoseconds(kMin)).ns() == kMax);
  CHECK((Duration::fromNanoseconds(kMin) / -1).ns() == kMax);
  CHECK((Duration::fromNanoseconds(5) / 0).ns() == kMax);
  CHECK((Duration::fromNanoseconds(-5) / 0).ns() == kMin);
  CHECK((Duration() / 0).ns() == 0);
  Duration d = Duration::fromNanoseconds(kMax);
  d += Duration::fromNanoseconds(1);
  CHECK(d.ns() == kMax);
  d = Duration::fromNanoseconds(kMin);
  d -= Duration::fromNanoseconds(1);
  CHECK(d.ns() == kMin);
  static_assert((TimeStamp::fromNanoseconds(kMax) + Duration::fromNanoseconds(1)).ns() == kMax);  // constexpr too
}

TEST_CASE("TimeStamp: printing is seconds with 9 decimals, from the integer", "[state][time]") {
  CHECK(printed(TimeStamp::fromSeconds(1.5)) == "1.500000000");
  CHECK(printed(TimeStamp()) == "0.000000000");
  CHECK(printed(TimeStamp::fromNanoseconds(1'700'000'000'123'456'789)) == "1700000000.123456789");
  CHECK(printed(TimeStamp::fromNanoseconds(-1)) == "-0.000000001");
  CHECK(printed(TimeStamp::fromNanoseconds(-2'500'000'000)) == "-2.500000000");
  CHECK(printed(Duration::fromMilliseconds(-250)) == "-0.250000000");
  CHECK(printed(TimeStamp::fromNanoseconds(std::numeric_limits<std::int64_t>::min())) == "-9223372036.854775808");
  CHECK(printed(TimeStamp::fromNanoseconds(std::numeric_limits<std::int64_t>::max())) == "9223372036.854775807");
  std::ostringstream os;
  os.precision(2);
  os << std::fixed << TimeStamp::fromSeconds(0.125);  // precision and floatfield do not apply
  CHECK(os.str() == "0.125000000");
}

TEST_CASE("Duration: secondsAs<S> is seconds() in S, in float within two roundings of it", "[state][time]") {
  for (const std::int64_t ns : {std::int64_t(0), std::int64_t(1), std::int64_t(-1), std::int64_t(5'000'000),
                                std::int64_t(14'285'714), std::int64_t(-250'000'000), std::int64_t(2'147'483'647),
                                std::int64_t(-2'147'483'648), std::int64_t(2'147'483'648), std::int64_t(86'400'000'000'123)}) {
    const Duration d = Duration::fromNanoseconds(ns);
    CAPTURE(ns);
    CHECK(d.secondsAs<double>() == d.seconds());
    // The int32 path rounds twice (ns to float, then the product): |error| ≤ 2 ulp of the result.
    const float f = d.secondsAs<float>(), exact = static_cast<float>(d.seconds());
    CHECK(std::abs(f - exact) <= 2 * std::numeric_limits<float>::epsilon() * std::abs(exact));
  }
}
