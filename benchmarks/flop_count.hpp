// benchmarks/flop_count.hpp — the arithmetic of a step, counted by running it on a scalar that counts.
//
// What: bench::Counted is a double that increments bench::flops() at every +, −, ×, ÷ and at every
// call of a math function (sqrt, sin, cos, atan2, exp, …: each one operation, and also counted in
// bench::calls()); comparisons and copies are free. The motion models are written for any scalar S
// (they run on ceres::Jet), so Model<Counted> performs exactly the scalar operations the double
// build asks for; the benchmarks divide the count by the samples and print it beside the time
// (issue 13: this VM exposes no hardware counters to perf stat).
//
// Minimal use:
//   bench::flops() = 0;
//   pre.integrate(t, u);                      // pre: Preintegrator<Imu, bench::Counted, …>
//   std::uint64_t per_step = bench::flops();
//
// WARNING
//  * A count of the source's arithmetic, not of the instructions the compiler emits: a vectorized
//    build does the same operations in fewer instructions, a fused multiply-add counts 2.
//  * Math functions count 1 each; their real cost is tens of operations (calls() says how many).
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace wolfpack::bench {

inline std::uint64_t& flops() {
  static std::uint64_t n = 0;
  return n;
}
inline std::uint64_t& calls() {
  static std::uint64_t n = 0;
  return n;
}

struct Counted {
  double v = 0;
  Counted() = default;
  template <class T>
    requires std::is_arithmetic_v<T>
  Counted(T x) : v(static_cast<double>(x)) {}  // NOLINT: implicit, as a double literal is
  template <class T>
    requires std::is_arithmetic_v<T>
  explicit operator T() const { return static_cast<T>(v); }

  Counted& operator+=(Counted o) { ++flops(); v += o.v; return *this; }
  Counted& operator-=(Counted o) { ++flops(); v -= o.v; return *this; }
  Counted& operator*=(Counted o) { ++flops(); v *= o.v; return *this; }
  Counted& operator/=(Counted o) { ++flops(); v /= o.v; return *this; }
  friend Counted operator+(Counted a, Counted b) { return a += b; }
  friend Counted operator-(Counted a, Counted b) { return a -= b; }
  friend Counted operator*(Counted a, Counted b) { return a *= b; }
  friend Counted operator/(Counted a, Counted b) { return a /= b; }
  friend Counted operator-(Counted a) { ++flops(); return Counted(-a.v); }
  friend Counted operator+(Counted a) { return a; }
  friend bool operator<(Counted a, Counted b) { return a.v < b.v; }
  friend bool operator>(Counted a, Counted b) { return a.v > b.v; }
  friend bool operator<=(Counted a, Counted b) { return a.v <= b.v; }
  friend bool operator>=(Counted a, Counted b) { return a.v >= b.v; }
  friend bool operator==(Counted a, Counted b) { return a.v == b.v; }
  friend bool operator!=(Counted a, Counted b) { return a.v != b.v; }
};

namespace detail {
inline Counted call(double x) {
  ++flops();
  ++calls();
  return Counted(x);
}
}  // namespace detail

// Found by argument-dependent lookup, as ceres::Jet's are.
inline Counted sqrt(Counted x) { return detail::call(std::sqrt(x.v)); }
inline Counted sin(Counted x) { return detail::call(std::sin(x.v)); }
inline Counted cos(Counted x) { return detail::call(std::cos(x.v)); }
inline Counted tan(Counted x) { return detail::call(std::tan(x.v)); }
inline Counted asin(Counted x) { return detail::call(std::asin(x.v)); }
inline Counted acos(Counted x) { return detail::call(std::acos(x.v)); }
inline Counted atan(Counted x) { return detail::call(std::atan(x.v)); }
inline Counted atan2(Counted y, Counted x) { return detail::call(std::atan2(y.v, x.v)); }
inline Counted exp(Counted x) { return detail::call(std::exp(x.v)); }
inline Counted log(Counted x) { return detail::call(std::log(x.v)); }
inline Counted pow(Counted x, Counted y) { return detail::call(std::pow(x.v, y.v)); }
inline Counted hypot(Counted x, Counted y) { return detail::call(std::hypot(x.v, y.v)); }
inline Counted abs(Counted x) { return Counted(std::abs(x.v)); }   // a sign bit: free
inline Counted fabs(Counted x) { return Counted(std::abs(x.v)); }
inline Counted floor(Counted x) { return Counted(std::floor(x.v)); }
inline Counted ceil(Counted x) { return Counted(std::ceil(x.v)); }
inline Counted fmin(Counted a, Counted b) { return a < b ? a : b; }
inline Counted fmax(Counted a, Counted b) { return a > b ? a : b; }
inline bool isfinite(Counted x) { return std::isfinite(x.v); }
inline bool isnan(Counted x) { return std::isnan(x.v); }
inline bool isinf(Counted x) { return std::isinf(x.v); }

}  // namespace wolfpack::bench

namespace std {
template <>
struct numeric_limits<wolfpack::bench::Counted> : numeric_limits<double> {
  static wolfpack::bench::Counted epsilon() { return numeric_limits<double>::epsilon(); }
  static wolfpack::bench::Counted min() { return numeric_limits<double>::min(); }
  static wolfpack::bench::Counted max() { return numeric_limits<double>::max(); }
  static wolfpack::bench::Counted lowest() { return numeric_limits<double>::lowest(); }
  static wolfpack::bench::Counted infinity() { return numeric_limits<double>::infinity(); }
  static wolfpack::bench::Counted quiet_NaN() { return numeric_limits<double>::quiet_NaN(); }
};
}  // namespace std

namespace Eigen {
template <>
struct NumTraits<wolfpack::bench::Counted> : NumTraits<double> {
  using Real = wolfpack::bench::Counted;
  using NonInteger = wolfpack::bench::Counted;
  using Nested = wolfpack::bench::Counted;
  using Literal = wolfpack::bench::Counted;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 1, MulCost = 1 };
  static Real epsilon() { return NumTraits<double>::epsilon(); }
  static Real dummy_precision() { return NumTraits<double>::dummy_precision(); }
  static Real highest() { return NumTraits<double>::highest(); }
  static Real lowest() { return NumTraits<double>::lowest(); }
  static int digits10() { return NumTraits<double>::digits10(); }
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<wolfpack::bench::Counted, double, BinaryOp> {
  using ReturnType = wolfpack::bench::Counted;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, wolfpack::bench::Counted, BinaryOp> {
  using ReturnType = wolfpack::bench::Counted;
};
}  // namespace Eigen
