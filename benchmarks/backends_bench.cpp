// The back-ends on the same window (issue 11): EuRoC V1_01 (real IMU, the imu_gnss example's
// default fixes, the rest prior) through a 10-keyframe marginalizing window, with the Problem on
// Ceres (imu_gnss::run), the same Problem on EigenBackend (imu_gnss::runEigen) and solver/tiny/'s
// fixed-capacity window (imu_gnss::runTiny), all configured from imu_gnss.json with the window set to 10;
// and Ceres against the Eigen back-end at the example's window of 60.
//   backends_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// One iteration is the whole 145 s run: Time and CPU are the run's (the data read once, before).
// Counters: solve_median_ms and solve_p99_ms, per keyframe (Ceres, Eigen: the solve after each new keyframe;
// tiny: addFix, i.e. the keyframe, the marginalization and the solve); online_m, leaving_m and
// heading_deg, the accuracy of that run, so that the speed is compared at equal accuracy.
#include "../examples/common/data_dir.hpp"
#include "../examples/imu_gnss/imu_gnss.hpp"

#include <benchmark/benchmark.h>

#include <cstddef>
#include <exception>
#include <optional>
#include <string>

namespace {
namespace ig = wolfpack::examples::imu_gnss;

struct Case {
  ig::Inputs inputs;
  ig::Estimator::Params params;
};

struct Loaded {
  std::optional<Case> c;
  std::string error;
};

const Loaded& eurocV101() {
  static const Loaded loaded = [] {
    Loaded out;
    try {
      out.c = Case{ig::euroc(wolfpack::examples::dataDir() + "/euroc_v1_01_easy", "groundtruth_V1_01_easy_fullstate_20hz.csv"),
                   ig::loadParams(WOLFPACK_EXAMPLES_DIR "/imu_gnss/imu_gnss.json")};
    } catch (const std::exception& e) {
      out.error = e.what();
    }
    return out;
  }();
  return loaded;
}

enum class Backend { kCeres, kEigen, kTiny };

template <Backend kBackend, std::size_t kWindow>
void WholeRun(benchmark::State& state) {
  const Loaded& data = eurocV101();
  if (!data.c) {
    state.SkipWithError(("EuRoC V1_01 not readable: " + data.error).c_str());
    return;
  }
  const ig::Inputs& inputs = data.c->inputs;
  ig::Estimator::Params params = data.c->params;
  params.manager.window = kWindow;
  ig::Report r;
  for (auto _ : state) {
    r = kBackend == Backend::kTiny    ? ig::runTiny(inputs, params)
        : kBackend == Backend::kEigen ? ig::runEigen(inputs, params)
                                      : ig::run(inputs, params);
    benchmark::DoNotOptimize(r.online.n);
  }
  if (r.failed_solves != 0) state.SkipWithError("a solve failed");
  state.counters["solve_median_ms"] = r.solve_ms.median;
  state.counters["solve_p99_ms"] = r.solve_ms.p99;
  state.counters["online_m"] = r.online.rmse();
  state.counters["leaving_m"] = r.at_exit.rmse();
  state.counters["heading_deg"] = r.online_yaw_deg.rmse();
  state.counters["keyframes"] = static_cast<double>(r.keyframes);
}

[[maybe_unused]] const bool registered = [] {
  constexpr auto ms = benchmark::kMillisecond;
  benchmark::RegisterBenchmark("euroc_v1_01/window10/ceres", WholeRun<Backend::kCeres, 10>)->Iterations(1)->Unit(ms);
  benchmark::RegisterBenchmark("euroc_v1_01/window10/eigen", WholeRun<Backend::kEigen, 10>)->Iterations(1)->Unit(ms);
  benchmark::RegisterBenchmark("euroc_v1_01/window10/tiny", WholeRun<Backend::kTiny, 10>)->Iterations(1)->Unit(ms);
  // The example's own window (imu_gnss.json): the tiny one has room for 10 only.
  benchmark::RegisterBenchmark("euroc_v1_01/window60/ceres", WholeRun<Backend::kCeres, 60>)->Iterations(1)->Unit(ms);
  benchmark::RegisterBenchmark("euroc_v1_01/window60/eigen", WholeRun<Backend::kEigen, 60>)->Iterations(1)->Unit(ms);
  return true;
}();

}  // namespace
