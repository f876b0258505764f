// The back-ends on the same window (issue 11): EuRoC V1_01 (real IMU, the imu_gnss example's
// default fixes, the rest prior) through a 10-keyframe marginalizing window, with the Problem on
// Ceres (imu_gnss::run), the same Problem on DenseBackend (imu_gnss::runDense) and solver/tiny/'s
// fixed-capacity window (imu_gnss::runTiny), all configured from imu_gnss.json with the window set to 10.
//   backends_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// One iteration is the whole 145 s run: Time and CPU are the run's (the data read once, before).
// Counters: solve_median_ms and solve_p99_ms, per keyframe (Ceres, dense: the solve after each new keyframe;
// tiny: addFix, i.e. the keyframe, the marginalization and the solve); online_m, leaving_m and
// heading_deg, the accuracy of that run, so that the speed is compared at equal accuracy.
#include "../examples/common/data_dir.hpp"
#include "../examples/imu_gnss/imu_gnss.hpp"

#include <benchmark/benchmark.h>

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

const Loaded& eurocWindow10() {
  static const Loaded loaded = [] {
    Loaded out;
    try {
      out.c = Case{ig::euroc(wolfpack::examples::dataDir() + "/euroc_v1_01_easy", "groundtruth_V1_01_easy_fullstate_20hz.csv"),
                   ig::loadParams(WOLFPACK_EXAMPLES_DIR "/imu_gnss/imu_gnss.json")};
      out.c->params.manager.window = 10;
    } catch (const std::exception& e) {
      out.error = e.what();
    }
    return out;
  }();
  return loaded;
}

enum class Backend { kCeres, kDense, kTiny };

template <Backend kBackend>
void WholeRun(benchmark::State& state) {
  const Loaded& data = eurocWindow10();
  if (!data.c) {
    state.SkipWithError(("EuRoC V1_01 not readable: " + data.error).c_str());
    return;
  }
  const Case* c = &*data.c;
  ig::Report r;
  for (auto _ : state) {
    r = kBackend == Backend::kTiny    ? ig::runTiny(c->inputs, c->params)
        : kBackend == Backend::kDense ? ig::runDense(c->inputs, c->params)
                                      : ig::run(c->inputs, c->params);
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
  benchmark::RegisterBenchmark("euroc_v1_01/window10/ceres", WholeRun<Backend::kCeres>)->Iterations(1)->Unit(ms);
  benchmark::RegisterBenchmark("euroc_v1_01/window10/dense", WholeRun<Backend::kDense>)->Iterations(1)->Unit(ms);
  benchmark::RegisterBenchmark("euroc_v1_01/window10/tiny", WholeRun<Backend::kTiny>)->Iterations(1)->Unit(ms);
  return true;
}();

}  // namespace
