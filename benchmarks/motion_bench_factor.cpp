// motion_bench (motion_bench.hpp): the IMU factor with and without its Jacobians, and the state queries.
#include "motion_bench.hpp"

#include <wolfpack/motion/motion_factor.hpp>

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <random>

namespace {

using namespace wolfpack;
using namespace wolfpack::bench;
using motion::Track;

// --- the IMU factor and the state queries (fullImuBuffer, FactorInputs, runImuFactor: motion_bench.hpp) ---

template <bool kJac>
void FactorImu(benchmark::State& state) {
  runImuFactor<kJac, motion::Imu>(state);
}

void QueryImuLast(benchmark::State& state) {
  const ImuPre& pre = fullImuBuffer();
  const FactorInputs in(pre);
  double flop = 0;
#ifndef WOLFPACK_BENCH_LIBRARY_ROWS
  const motion::Imu<Counted> model = imuModel<Counted>();
  const auto D = pre.delta().cast<Counted>();
  const auto x0 = in.x_i[0].cast<Counted>();
  bench::flops() = 0;
  benchmark::DoNotOptimize(model.plus(x0, D, Counted(pre.duration())));  // what state(x) computes
  flop = double(bench::flops());
#endif
  int i = 0;
  for (auto _ : state) {
    auto x = pre.state(in.x_i[i++ & 15]);
    benchmark::DoNotOptimize(x);
  }
  reportFlops(state, flop, 1.0);
}

void QueryImuAtTime(benchmark::State& state) {
  const ImuPre& pre = fullImuBuffer();
  const FactorInputs in(pre);
  TimeStamp ts[16];
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::int64_t> u(pre.origin().ns(), pre.last().ns());
  for (auto& t : ts) t = TimeStamp::fromNanoseconds(u(rng));
  motion::NavState<double> x;
  int i = 0;
  for (auto _ : state) {
    const int k = i++ & 15;
    if (pre.state(in.x_i[k], ts[k], x) != motion::Status::kOk) {
      state.SkipWithError("state query refused");
      return;
    }
    benchmark::DoNotOptimize(x);
  }
}

[[maybe_unused]] const bool registered = [] {
  using benchmark::RegisterBenchmark;
  RegisterBenchmark("factor/imu/J", FactorImu<true>);
  RegisterBenchmark("factor/imu", FactorImu<false>);
  RegisterBenchmark("query/imu/state(x)", QueryImuLast);
  RegisterBenchmark("query/imu/state(x,t)", QueryImuAtTime);
  return true;
}();

}  // namespace
