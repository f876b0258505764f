// wolfpack/state/time_stamp.hpp — TimeStamp and Duration: time as integer nanoseconds.
//
// What it is for
// --------------
// Every capture, frame and state query carries a time. Frames are matched to captures within a
// tolerance, buffers are split at a keyframe's stamp, and two stamps that print the same must
// compare equal: so time is an exact integer count of nanoseconds (int64, ±292 years), never a
// double. `TimeStamp` is a point in time, `Duration` the signed difference of two.
//
// Minimal use
// -----------
//   TimeStamp t0 = TimeStamp::fromSeconds(1.5);          // 1'500'000'000 ns
//   TimeStamp t1 = t0 + Duration::fromMilliseconds(10);
//   Duration dt = t1 - t0;                                // 10 ms; t0 - t1 is -10 ms
//   double dt_s = dt.seconds();                           // 0.01, for the integrator
//   bool same = abs(t1 - t) <= tolerance;                 // stamps compare within a tolerance
//   std::cout << t1;                                      // "1.510000000" (state/time_stamp_io.hpp)
//   SecondsText text = secondsText(t1);                   // the same text, without iostream: text.view()
//
// Invariants
// ----------
//   * The value is exactly `ns()`; equality and order are those of the integer.
//   * `fromSeconds(s)` rounds to the nearest nanosecond, halves away from zero. It splits s into
//     whole and fractional seconds first, so a large stamp (1.7e9 s, Unix time) keeps every
//     nanosecond that the double holds rather than losing ~250 ns in `s * 1e9`.
//   * `seconds()` likewise converts whole and fractional parts separately.
//   * Text is seconds with exactly 9 decimals, the sign in front ("-0.500000000"), computed from
//     the integer (no floating point): what you read is the stored value.
//   * Embedded-safe: constexpr, no allocation, no exceptions, <cstdint>/<optional>/<string_view>.
//
// WARNING
// -------
//   * `fromSeconds` needs a finite s with |s| < 9.2e9 (the int64 range in ns). Untrusted input goes
//     through `tryFromSeconds`, which returns std::nullopt instead; `fromSeconds` saturates (NaN → 0).
//   * A double holds ~16 significant digits: a Unix-time stamp in seconds is only good to ~0.2 µs.
//     Keep sensor times in integer ns from the driver when you have them (`fromNanoseconds`).
//   * Arithmetic saturates at the int64 range (±292 years) instead of overflowing (which is
//     undefined behaviour): a stamp plus a tolerance of 1e10 s is the end of time, not a wrapped
//     past. Division by zero gives the saturated value of the dividend's sign (0 for 0).
//   * There is no "invalid" stamp; the default is 0 ns.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <type_traits>

namespace wolfpack {

namespace detail {
inline constexpr std::int64_t kNsPerSecond = 1'000'000'000;
// Largest |s| whose nanoseconds fit in int64 with margin: 9.2e9 s (int64 max is 9.223e18 ns).
inline constexpr double kMaxSeconds = 9.2e9;

// Round-half-away-from-zero of s·1e9 without the precision loss of the product (see header).
// Precondition: finite, |s| < kMaxSeconds.
constexpr std::int64_t secondsToNs(double s) noexcept {
  const auto whole = static_cast<std::int64_t>(s);  // truncates toward zero: exact
  const double frac_ns = (s - static_cast<double>(whole)) * 1e9;  // s - whole is exact, |frac| < 1
  const auto rounded = static_cast<std::int64_t>(frac_ns < 0 ? frac_ns - 0.5 : frac_ns + 0.5);
  return whole * kNsPerSecond + rounded;
}
constexpr double nsToSeconds(std::int64_t ns) noexcept {
  return static_cast<double>(ns / kNsPerSecond) + static_cast<double>(ns % kNsPerSecond) * 1e-9;
}
constexpr bool representableSeconds(double s) noexcept {
  return s == s && s < kMaxSeconds && s > -kMaxSeconds;  // s == s: not NaN (constexpr-friendly)
}
// int64 arithmetic that clamps to [min, max] where the exact result would not fit.
inline constexpr std::int64_t kMaxNs = std::numeric_limits<std::int64_t>::max();
inline constexpr std::int64_t kMinNs = std::numeric_limits<std::int64_t>::min();
constexpr std::int64_t saturatingAdd(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t r = 0;
  return __builtin_add_overflow(a, b, &r) ? (b > 0 ? kMaxNs : kMinNs) : r;
}
constexpr std::int64_t saturatingSub(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t r = 0;
  return __builtin_sub_overflow(a, b, &r) ? (b < 0 ? kMaxNs : kMinNs) : r;
}
constexpr std::int64_t saturatingMul(std::int64_t a, std::int64_t k) noexcept {
  std::int64_t r = 0;
  return __builtin_mul_overflow(a, k, &r) ? ((a < 0) != (k < 0) ? kMinNs : kMaxNs) : r;
}
constexpr std::int64_t saturatingDiv(std::int64_t a, std::int64_t k) noexcept {
  if (k == 0) return a > 0 ? kMaxNs : a < 0 ? kMinNs : 0;
  if (a == kMinNs && k == -1) return kMaxNs;
  return a / k;
}
constexpr std::int64_t saturatingNeg(std::int64_t a) noexcept { return a == kMinNs ? kMaxNs : -a; }

constexpr std::int64_t saturatingSecondsToNs(double s) noexcept {
  if (s != s) return 0;
  if (s >= kMaxSeconds) return kMaxNs;
  if (s <= -kMaxSeconds) return kMinNs;
  return secondsToNs(s);
}
}  // namespace detail

// ---------------------------------------------------------------------------------------------
// Duration: a signed time interval in integer nanoseconds.
class Duration {
 public:
  constexpr Duration() noexcept = default;  // zero

  [[nodiscard]] static constexpr Duration fromNanoseconds(std::int64_t ns) noexcept { return Duration(ns); }
  [[nodiscard]] static constexpr Duration fromMicroseconds(std::int64_t us) noexcept {
    return Duration(detail::saturatingMul(us, 1000));
  }
  [[nodiscard]] static constexpr Duration fromMilliseconds(std::int64_t ms) noexcept {
    return Duration(detail::saturatingMul(ms, 1'000'000));
  }
  // Nearest nanosecond; saturates outside ±9.2e9 s, NaN gives 0 (see WARNING).
  [[nodiscard]] static constexpr Duration fromSeconds(double s) noexcept {
    return Duration(detail::saturatingSecondsToNs(s));
  }
  [[nodiscard]] static constexpr std::optional<Duration> tryFromSeconds(double s) noexcept {
    if (!detail::representableSeconds(s)) return std::nullopt;
    return Duration(detail::secondsToNs(s));
  }

  [[nodiscard]] constexpr std::int64_t ns() const noexcept { return ns_; }
  [[nodiscard]] constexpr double seconds() const noexcept { return detail::nsToSeconds(ns_); }
  /// seconds() as S. In float a duration under ±2.1 s goes through int32 and one float multiply: on a
  /// float-only FPU (Cortex-M4F) the int64 division and double arithmetic of seconds() are library
  /// calls, ~190 instructions per IMU sample. Within one float rounding of S(seconds()).
  template <class S>
  [[nodiscard]] constexpr S secondsAs() const noexcept {
    if constexpr (std::is_same_v<S, float>) {
      if (ns_ >= std::numeric_limits<std::int32_t>::min() && ns_ <= std::numeric_limits<std::int32_t>::max())
        return static_cast<float>(static_cast<std::int32_t>(ns_)) * 1e-9f;
    }
    return static_cast<S>(seconds());
  }

  constexpr Duration& operator+=(Duration d) noexcept { ns_ = detail::saturatingAdd(ns_, d.ns_); return *this; }
  constexpr Duration& operator-=(Duration d) noexcept { ns_ = detail::saturatingSub(ns_, d.ns_); return *this; }
  constexpr Duration& operator*=(std::int64_t k) noexcept { ns_ = detail::saturatingMul(ns_, k); return *this; }
  constexpr Duration& operator/=(std::int64_t k) noexcept { ns_ = detail::saturatingDiv(ns_, k); return *this; }  // truncates
  [[nodiscard]] constexpr Duration operator-() const noexcept { return Duration(detail::saturatingNeg(ns_)); }
  [[nodiscard]] friend constexpr Duration operator+(Duration a, Duration b) noexcept { return a += b; }
  [[nodiscard]] friend constexpr Duration operator-(Duration a, Duration b) noexcept { return a -= b; }
  [[nodiscard]] friend constexpr Duration operator*(Duration a, std::int64_t k) noexcept { return a *= k; }
  [[nodiscard]] friend constexpr Duration operator*(std::int64_t k, Duration a) noexcept { return a *= k; }
  [[nodiscard]] friend constexpr Duration operator/(Duration a, std::int64_t k) noexcept { return a /= k; }
  [[nodiscard]] friend constexpr Duration abs(Duration d) noexcept { return d.ns_ < 0 ? -d : d; }  // ADL

  friend constexpr bool operator==(Duration, Duration) noexcept = default;
  friend constexpr auto operator<=>(Duration, Duration) noexcept = default;

 private:
  constexpr explicit Duration(std::int64_t ns) noexcept : ns_(ns) {}
  std::int64_t ns_ = 0;
};

// ---------------------------------------------------------------------------------------------
// TimeStamp: a point in time, integer nanoseconds since an epoch chosen by the data.
class TimeStamp {
 public:
  constexpr TimeStamp() noexcept = default;  // 0 ns

  [[nodiscard]] static constexpr TimeStamp fromNanoseconds(std::int64_t ns) noexcept { return TimeStamp(ns); }
  // Nearest nanosecond; saturates outside ±9.2e9 s, NaN gives 0 (see WARNING).
  [[nodiscard]] static constexpr TimeStamp fromSeconds(double s) noexcept {
    return TimeStamp(detail::saturatingSecondsToNs(s));
  }
  [[nodiscard]] static constexpr std::optional<TimeStamp> tryFromSeconds(double s) noexcept {
    if (!detail::representableSeconds(s)) return std::nullopt;
    return TimeStamp(detail::secondsToNs(s));
  }

  [[nodiscard]] constexpr std::int64_t ns() const noexcept { return ns_; }
  [[nodiscard]] constexpr double seconds() const noexcept { return detail::nsToSeconds(ns_); }

  constexpr TimeStamp& operator+=(Duration d) noexcept { ns_ = detail::saturatingAdd(ns_, d.ns()); return *this; }
  constexpr TimeStamp& operator-=(Duration d) noexcept { ns_ = detail::saturatingSub(ns_, d.ns()); return *this; }
  [[nodiscard]] friend constexpr TimeStamp operator+(TimeStamp t, Duration d) noexcept { return t += d; }
  [[nodiscard]] friend constexpr TimeStamp operator+(Duration d, TimeStamp t) noexcept { return t += d; }
  [[nodiscard]] friend constexpr TimeStamp operator-(TimeStamp t, Duration d) noexcept { return t -= d; }
  [[nodiscard]] friend constexpr Duration operator-(TimeStamp a, TimeStamp b) noexcept {
    return Duration::fromNanoseconds(detail::saturatingSub(a.ns_, b.ns_));
  }

  friend constexpr bool operator==(TimeStamp, TimeStamp) noexcept = default;
  friend constexpr auto operator<=>(TimeStamp, TimeStamp) noexcept = default;

 private:
  constexpr explicit TimeStamp(std::int64_t ns) noexcept : ns_(ns) {}
  std::int64_t ns_ = 0;
};

// ---------------------------------------------------------------------------------------------
// secondsText(t) / secondsText(d): seconds with 9 decimals ("1.500000000", "-0.000000001") in a
// small buffer, without iostream (firmware logs); the io header prints the same text.
struct SecondsText {
  char chars[24] = {};  // sign + 10 digits + '.' + 9 digits + '\0' fits
  std::size_t size = 0;
  [[nodiscard]] constexpr std::string_view view() const noexcept { return {chars, size}; }
};

namespace detail {
constexpr SecondsText formatSeconds(std::int64_t ns) noexcept {
  SecondsText text;
  // |ns| as unsigned: also right for INT64_MIN.
  const std::uint64_t magnitude = ns < 0 ? ~static_cast<std::uint64_t>(ns) + 1u : static_cast<std::uint64_t>(ns);
  std::uint64_t whole = magnitude / 1'000'000'000u;
  std::uint64_t frac = magnitude % 1'000'000'000u;
  char digits[20] = {};
  std::size_t n = 0;
  do {
    digits[n++] = static_cast<char>('0' + whole % 10u);
    whole /= 10u;
  } while (whole != 0u);
  if (ns < 0) text.chars[text.size++] = '-';
  while (n > 0) text.chars[text.size++] = digits[--n];
  text.chars[text.size++] = '.';
  for (int i = 8; i >= 0; --i) {
    text.chars[text.size + static_cast<std::size_t>(i)] = static_cast<char>('0' + frac % 10u);
    frac /= 10u;
  }
  text.size += 9;
  return text;
}
}  // namespace detail

[[nodiscard]] constexpr SecondsText secondsText(TimeStamp t) noexcept { return detail::formatSeconds(t.ns()); }
[[nodiscard]] constexpr SecondsText secondsText(Duration d) noexcept { return detail::formatSeconds(d.ns()); }

}  // namespace wolfpack
