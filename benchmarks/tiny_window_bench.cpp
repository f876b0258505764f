// solver::tiny::ImuFixWindow per fix: a keyframe, the marginalization of the oldest, one Gauss–Newton
// solve (issue 11 item 3, issue 13 item 4), in double and float, windows of 10 and 20.
//   tiny_window_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// The data: tests/support/closed_form_flight.hpp's flight, 200 Hz IMU (pre-generated, exact but for
// constant biases) and 5 Hz fixes with 0.1 m noise. The window is filled first (30 s) so every
// measured fix marginalizes; one iteration is one fix cycle, timed around addFix() only
// (UseManualTime), the 40 IMU samples before it not counted. "iterations" counts Gauss–Newton steps per
// solve. Both back-ends (this one and the Problem on Ceres) on the same EuRoC window: backends_bench.
#include <wolfpack/solver/tiny/imu_fix_window.hpp>
#include <wolfpack/io/noise.hpp>

#include <benchmark/benchmark.h>

#include <chrono>
#include <random>
#include <vector>

#include "support/closed_form_flight.hpp"

namespace {
using namespace wolfpack;
namespace flight = wolfpack::test::flight;
constexpr int kSamplesPerFix = 40;
constexpr double kDt = 0.005;

template <class S>
struct Stream {
  std::vector<Eigen::Matrix<S, 6, 1>> imu;  // sample k at (k + 1) dt, applied over (k dt, (k + 1) dt]
  std::vector<Eigen::Matrix<S, 3, 1>> fixes;  // fix j at (j + 1) · 40 dt
};

template <class S>
const Stream<S>& stream() {
  static const Stream<S> s = [] {
    Stream<S> out;
    std::mt19937 rng(5);
    std::normal_distribution<double> n;
    const int fixes = 2000;  // 400 s, reused cyclically
    for (int k = 0; k < fixes * kSamplesPerFix; ++k) out.imu.push_back(flight::imuAt<S>((k + 0.5) * kDt));
    for (int j = 0; j < fixes; ++j) {
      const double t = (j + 1) * kSamplesPerFix * kDt;
      out.fixes.push_back((flight::position(t) + flight::rotation(t) * flight::kLever +
                           0.1 * wolfpack::io::drawVector<3>(n, rng)).cast<S>());
    }
    return out;
  }();
  return s;
}

template <class S, std::size_t N>
void PerFix(benchmark::State& state) {
  using W = solver::tiny::ImuFixWindow<S, N, 64>;
  typename W::Params p;
  p.lever = flight::kLever.cast<S>();
  static W w(p);  // static: ~7 KB per keyframe, not for the benchmark thread's stack
  const TimeStamp t0 = TimeStamp::fromSeconds(100.0);
  const motion::NavState<S> x0(flight::position(0).cast<S>(), flight::velocity(0).cast<S>(),
                               lie::SO3<S>(Eigen::Quaternion<S>(flight::rotation(0).cast<S>())));
  w.start(t0, x0, Eigen::Matrix<S, 6, 1>::Zero());
  const Stream<S>& s = stream<S>();
  std::size_t fix = 0;
  double iterations = 0;
  std::int64_t measured = 0;
  const auto cycle = [&](bool timed) {
    const std::size_t j = fix % s.fixes.size();
    if (j == 0 && fix > 0) {  // the stream restarts: so does the window
      w.start(t0, x0, Eigen::Matrix<S, 6, 1>::Zero());
    }
    const std::int64_t base = std::int64_t(j) * kSamplesPerFix;
    for (int i = 1; i <= kSamplesPerFix; ++i)
      if (w.addImu(t0 + Duration::fromSeconds((base + i) * kDt), s.imu[std::size_t(base + i - 1)]) != motion::Status::kOk)
        state.SkipWithError("an IMU sample was refused");
    const auto a = std::chrono::steady_clock::now();
    const auto r = w.addFix(t0 + Duration::fromSeconds((base + kSamplesPerFix) * kDt), s.fixes[j], S(0.1));
    const auto b = std::chrono::steady_clock::now();
    if (r != solver::tiny::FixResult::kOk) state.SkipWithError(solver::tiny::toString(r));
    ++fix;
    if (timed) {
      state.SetIterationTime(std::chrono::duration<double>(b - a).count());
      iterations += w.lastSolve().iterations;
      ++measured;
    }
  };
  while (fix < 150) cycle(false);  // 30 s: the window is full and the biases settled
  for (auto _ : state) cycle(true);
  state.counters["iterations"] = measured ? iterations / double(measured) : 0.0;
}

[[maybe_unused]] const bool registered = [] {
  using benchmark::RegisterBenchmark;
  constexpr auto us = benchmark::kMicrosecond;
  RegisterBenchmark("tiny_window/fix/window10/double", PerFix<double, 10>)->UseManualTime()->Unit(us);
  RegisterBenchmark("tiny_window/fix/window10/float", PerFix<float, 10>)->UseManualTime()->Unit(us);
  RegisterBenchmark("tiny_window/fix/window20/double", PerFix<double, 20>)->UseManualTime()->Unit(us);
  return true;
}();

}  // namespace
