// motion_bench (motion_bench.hpp): the combined form (motion::ImuCombined: the biases' walk inside the buffer,
// the factor whitened by the 15×15 covariance of (Δ, b_j − b_i)) — its fused and generic streams and its factor.
#include "motion_bench.hpp"

#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/motion/motion_model.hpp>

#include <benchmark/benchmark.h>

namespace {

using namespace wolfpack;
using namespace wolfpack::bench;
using motion::Track;

#ifndef WOLFPACK_BENCH_LIBRARY_ROWS  // the generic pipeline: header-only code
template <class S>
using ImuGenericCombined = motion::Combined<ImuGeneric<S>>;
static_assert(!motion::HasFusedCombinedStep<ImuGenericCombined<double>> &&
              motion::HasFusedCombinedStep<motion::ImuCombined<double>>);
#endif

void StreamImuCombined(benchmark::State& s) {
  runModelStream<motion::ImuCombined, Track::kAll>(
      s, [](auto x) { return motion::ImuCombined<decltype(x)>(imuModel<decltype(x)>()); }, imuStream(), imuBias<double>());
}
#ifndef WOLFPACK_BENCH_LIBRARY_ROWS
void StreamImuGenericCombined(benchmark::State& s) {
  runModelStream<ImuGenericCombined, Track::kAll>(
      s, [](auto x) { return ImuGenericCombined<decltype(x)>(ImuGeneric<decltype(x)>(imuModel<decltype(x)>().params())); },
      imuStream(), imuBias<double>());
}
#endif
template <bool kJac>
void FactorImuCombined(benchmark::State& state) {
  runImuFactor<kJac, motion::ImuCombined>(state);
}

[[maybe_unused]] const bool registered = [] {
  using benchmark::RegisterBenchmark;
  const auto ms = benchmark::kMillisecond;
  RegisterBenchmark("stream/imu/combined/double", StreamImuCombined)->Unit(ms);
#ifndef WOLFPACK_BENCH_LIBRARY_ROWS
  RegisterBenchmark("stream/imu_generic/combined/double", StreamImuGenericCombined)->Unit(ms);
#endif
  RegisterBenchmark("factor/imu_combined/J", FactorImuCombined<true>);
  RegisterBenchmark("factor/imu_combined", FactorImuCombined<false>);
  return true;
}();

}  // namespace
