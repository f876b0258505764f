// The whole Problem (ARCHITECTURE.md §4): IMU + absolute pose, the Ceres back-end, a sliding
// window of 10 keyframes — per-sample cost against the bare pre-integrator, per-keyframe cost,
// solve time and heap traffic per keyframe.
//   problem_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// The data: tests/problem/imu_pose.hpp's IMU at rest with a known bias (200 Hz), pre-generated
// (no RNG in a measured region), and one pose fix at each keyframe. The IMU votes a keyframe every
// 200 samples (1 s). One iteration is one such keyframe cycle: 199 plain samples, the keyframe
// sample, the fix, backend().update(tree), and a solve every kSolveEvery cycles (not measured
// except in "solve"). Times are taken with steady_clock around each part (UseManualTime); the
// Time column is the part named by the benchmark, per cycle; counters give it per sample.
//   imu/samples            all 200 IMU samples of a cycle through the Problem (incl. the keyframe one);
//                          bare_ns: the same samples through a bare Preintegrator of the same model
//                          and capacity, reset every 200 samples; ratio = problem_ns / bare_ns.
//   imu/non_keyframe       only the 199 samples that make no keyframe: the per-sample overhead of
//                          the Problem (dispatch, vote, pending list) over the bare pre-integrator.
//   keyframe/sample        the keyframe-making sample: keyframe, initial guess, broadcast, the
//                          window's removal of the oldest keyframe, capture + feature + factor;
//                          bare_us: the bare pre-integrator's last sample, result() and reset().
//   keyframe/pose_fix      the fix joining that keyframe (capture + feature + factor).
//   keyframe/backend_update  backend().update(tree): the tree's change log into solver operations.
//   solve/window10         a synchronous solve after each new keyframe of the 10-keyframe window;
//                          median_us is the median of one repetition's solves.
//   memory/keyframe        heap traffic per keyframe cycle in steady state (counting allocator):
//                          allocations and bytes of the keyframe sample, of the update, of a whole
//                          cycle with its solve; live_growth the bytes still held at the end minus
//                          at the start; pool_growth the pools' slots added (frames, captures,
//                          features, factors) — both 0 when memory is flat.
#include "problem/imu_pose.hpp"
#include "support/counting_allocator.hpp"  // this executable's global operator new (one TU only)
#include "support/pool_capacity.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

namespace {

using namespace wolfpack;
using E = test::imupose::Estimator<SlidingWindow>;
using Bare = ImuProcessor::Preintegrator;
using Clock = std::chrono::steady_clock;

constexpr std::int64_t kPerKeyframe = 200;  // 1 s at 200 Hz
constexpr std::int64_t kSolveEvery = 50;    // cycles between (unmeasured) solves outside "solve/…"
constexpr std::size_t kSamples = 200 * kPerKeyframe;  // pre-generated, then reused cyclically

double ns(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::nano>(b - a).count(); }

E::Params params() {
  E::Params p = test::imupose::params<E>(double(kPerKeyframe) / 200.0);
  p.manager.window = 10;
  return p;
}

/// The Problem and the bare pre-integrator fed the same samples, one keyframe cycle at a time.
struct Rig {
  test::imupose::AtRest imu;
  std::vector<test::imupose::Vector6d> u = imu.samples(kSamples);
  PoseMeasurement<Space3d> fix = test::imupose::fixAtOrigin();
  std::unique_ptr<E> est = std::make_unique<E>(params());
  std::unique_ptr<Bare> bare;
  std::int64_t k = 0;  // the last sample's index
  std::int64_t cycles = 0;
  const std::int64_t period_ns = imu.stamp(1).ns();

  struct Times {
    double plain = 0, keyframe = 0, fix = 0, update = 0, bare_plain = 0, bare_keyframe = 0;
  };

  Rig() {
    const auto& proc = std::get<0>(est->params().processors);
    bare = std::make_unique<Bare>(proc.model, proc.preintegrator);
    bare->reset(imu.stamp(0), Bare::Calib::Zero());
    if (est->process<"imu">(imu.stamp(0), u[0]) != motion::Status::kOk) std::abort();
  }
  const test::imupose::Vector6d& data(std::int64_t i) const { return u[static_cast<std::size_t>(i) % kSamples]; }
  TimeStamp at(std::int64_t i) const { return TimeStamp::fromNanoseconds(i * period_ns); }

  /// One keyframe cycle; false if a sample was refused or the keyframe did not come on time.
  bool cycle(Times& t, bool solve_now = false) {
    const std::size_t made = est->keyframesMade();
    bool ok = true;
    const auto t0 = Clock::now();
    for (std::int64_t i = 1; i < kPerKeyframe; ++i) ok &= est->process<"imu">(at(k + i), data(k + i)) == motion::Status::kOk;
    const auto t1 = Clock::now();
    ok &= est->process<"imu">(at(k + kPerKeyframe), data(k + kPerKeyframe)) == motion::Status::kOk;
    const auto t2 = Clock::now();
    ok &= est->process<"pose">(at(k + kPerKeyframe), fix) == motion::Status::kOk;
    const auto t3 = Clock::now();
    est->backend().update(est->tree());
    const auto t4 = Clock::now();
    for (std::int64_t i = 1; i < kPerKeyframe; ++i) ok &= bare->integrate(at(k + i), data(k + i)) == motion::Status::kOk;
    const auto t5 = Clock::now();
    ok &= bare->integrate(at(k + kPerKeyframe), data(k + kPerKeyframe)) == motion::Status::kOk;
    benchmark::DoNotOptimize(bare->result());  // what a keyframe takes from the buffer
    bare->reset(bare->last(), bare->calibration());
    const auto t6 = Clock::now();
    t = {ns(t0, t1), ns(t1, t2), ns(t2, t3), ns(t3, t4), ns(t4, t5), ns(t5, t6)};
    k += kPerKeyframe;
    ++cycles;
    if (solve_now || cycles % kSolveEvery == 0) ok &= est->solve().solved;
    return ok && est->keyframesMade() == made + 1;
  }
};

enum class Part { kSamples, kNonKeyframe, kKeyframeSample, kPoseFix, kUpdate };

template <Part kPart>
void PerSample(benchmark::State& state) {
  Rig rig;
  Rig::Times t;
  for (int w = 0; w < 20; ++w)  // warm-up: fill the window, reach the steady state
    if (!rig.cycle(t)) return state.SkipWithError("warm-up cycle failed");
  double problem = 0, bare = 0, part = 0, bare_keyframe = 0;
  for (auto _ : state) {
    if (!rig.cycle(t)) return state.SkipWithError("a sample was refused or no keyframe was made");
    const double p = kPart == Part::kSamples ? t.plain + t.keyframe : t.plain;
    const double b = kPart == Part::kSamples ? t.bare_plain + t.bare_keyframe : t.bare_plain;
    problem += p;
    bare += b;
    bare_keyframe += t.bare_keyframe;
    switch (kPart) {
      case Part::kSamples:
      case Part::kNonKeyframe: part = p; break;
      case Part::kKeyframeSample: part = t.keyframe; break;
      case Part::kPoseFix: part = t.fix; break;
      case Part::kUpdate: part = t.update; break;
    }
    state.SetIterationTime(part * 1e-9);
  }
  const double n = double(state.iterations()) * double(kPart == Part::kSamples ? kPerKeyframe : kPerKeyframe - 1);
  if constexpr (kPart == Part::kSamples || kPart == Part::kNonKeyframe) {
    state.counters["problem_ns"] = problem / n;
    state.counters["bare_ns"] = bare / n;
    state.counters["ratio"] = problem / bare;
  }
  if constexpr (kPart == Part::kKeyframeSample)  // the bare pre-integrator's keyframe: result() and reset()
    state.counters["bare_us"] = bare_keyframe * 1e-3 / double(state.iterations());
}

void SolveWindow(benchmark::State& state) {
  Rig rig;
  Rig::Times t;
  for (int w = 0; w < 20; ++w)
    if (!rig.cycle(t, true)) return state.SkipWithError("warm-up cycle failed");
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(state.max_iterations));
  std::size_t residuals = 0;
  for (auto _ : state) {
    if (!rig.cycle(t)) return state.SkipWithError("a sample was refused or no keyframe was made");
    const auto t0 = Clock::now();
    const SolveReport r = rig.est->solve();
    const auto t1 = Clock::now();
    if (!r.solved) return state.SkipWithError(r.brief.c_str());
    residuals = r.residuals;
    us.push_back(ns(t0, t1) * 1e-3);
    state.SetIterationTime(ns(t0, t1) * 1e-9);
  }
  std::nth_element(us.begin(), us.begin() + static_cast<std::ptrdiff_t>(us.size() / 2), us.end());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["keyframes"] = double(rig.est->tree().numFrames());
  state.counters["residuals"] = double(residuals);
}

void MemoryPerKeyframe(benchmark::State& state) {
  Rig rig;
  Rig::Times t;
  for (int w = 0; w < 2 * int(kSolveEvery); ++w)  // two solve periods: the solver's buffers at their size
    if (!rig.cycle(t)) return state.SkipWithError("warm-up cycle failed");
  const test::PoolCapacity pools0 = test::poolCapacity(rig.est->tree());
  const test::heap::Snapshot start = test::heap::snapshot();
  test::heap::Snapshot kf{}, update{};
  std::int64_t non_keyframe_allocs = 0;
  for (auto _ : state) {
    // The same cycle as Rig::cycle, with the allocator read around each part.
    const auto c0 = Clock::now();
    for (std::int64_t i = 1; i < kPerKeyframe; ++i) {
      const auto a = test::heap::snapshot();
      if (rig.est->process<"imu">(rig.at(rig.k + i), rig.data(rig.k + i)) != motion::Status::kOk)
        return state.SkipWithError("a sample was refused");
      non_keyframe_allocs += (test::heap::snapshot() - a).allocations;
    }
    rig.k += kPerKeyframe;
    const auto a = test::heap::snapshot();
    if (rig.est->process<"imu">(rig.at(rig.k), rig.data(rig.k)) != motion::Status::kOk)
      return state.SkipWithError("a sample was refused");
    const auto b = test::heap::snapshot();
    if (rig.est->process<"pose">(rig.at(rig.k), rig.fix) != motion::Status::kOk) return state.SkipWithError("fix refused");
    const auto c = test::heap::snapshot();
    rig.est->backend().update(rig.est->tree());
    const auto d = test::heap::snapshot();
    kf = kf + (b - a);
    update = update + (d - c);
    if (++rig.cycles % kSolveEvery == 0 && !rig.est->solve().solved) return state.SkipWithError("solve failed");
    state.SetIterationTime(ns(c0, Clock::now()) * 1e-9);
  }
  // Compare at the same phase of the solve period: run on to the next solve.
  while (rig.cycles % kSolveEvery != 0)
    if (!rig.cycle(t)) return state.SkipWithError("cycle failed");
  const test::heap::Snapshot all = test::heap::snapshot() - start;
  const test::PoolCapacity pools1 = test::poolCapacity(rig.est->tree());
  const double n = double(rig.cycles) - 2.0 * double(kSolveEvery);
  const double it = double(state.iterations());
  state.counters["non_kf_allocs"] = double(non_keyframe_allocs);
  state.counters["kf_allocs"] = double(kf.allocations) / it;
  state.counters["kf_bytes"] = double(kf.bytes_allocated) / it;
  state.counters["update_allocs"] = double(update.allocations) / it;
  state.counters["update_bytes"] = double(update.bytes_allocated) / it;
  state.counters["cycle_allocs"] = double(all.allocations) / n;  // with the fix and the amortized solve
  state.counters["cycle_bytes"] = double(all.bytes_allocated) / n;
  state.counters["live_growth"] = double(all.live());
  state.counters["pool_growth"] = double(pools1.total()) - double(pools0.total());
  state.counters["pool_slots"] = double(pools1.total());
}

[[maybe_unused]] const bool registered = [] {
  using benchmark::RegisterBenchmark;
  const auto us = benchmark::kMicrosecond;
  RegisterBenchmark("problem/imu/samples", PerSample<Part::kSamples>)->UseManualTime()->Unit(us)->Iterations(4000);
  RegisterBenchmark("problem/imu/non_keyframe", PerSample<Part::kNonKeyframe>)->UseManualTime()->Unit(us)->Iterations(4000);
  RegisterBenchmark("problem/keyframe/sample", PerSample<Part::kKeyframeSample>)->UseManualTime()->Unit(us)->Iterations(4000);
  RegisterBenchmark("problem/keyframe/pose_fix", PerSample<Part::kPoseFix>)->UseManualTime()->Unit(us)->Iterations(4000);
  RegisterBenchmark("problem/keyframe/backend_update", PerSample<Part::kUpdate>)->UseManualTime()->Unit(us)->Iterations(4000);
  RegisterBenchmark("problem/solve/window10", SolveWindow)->UseManualTime()->Unit(us)->Iterations(300);
  RegisterBenchmark("problem/memory/keyframe", MemoryPerKeyframe)->UseManualTime()->Unit(us)->Iterations(1000);
  return true;
}();

}  // namespace
