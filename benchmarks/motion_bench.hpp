// benchmarks/motion_bench.hpp — motion_bench: pre-integration, the motion factor and state queries
// (ARCHITECTURE.md §4):
//   motion_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Streams ("stream/<model>/<track>/<scalar>"): one iteration integrates 10⁶ pre-generated samples
// (realistic rates and magnitudes, see the generators), resetting the pre-integrator at a new origin
// each time its buffer of kCapacity samples fills — the reset is inside the timed region, as it is in
// a real processor at each keyframe. Time is in ms per 10⁶ samples, i.e. ns per sample; the
// "per_sample" counter says the same in seconds.
//   kAll:   Δ̄, its covariance Q_Δ and the calibration Jacobian J_Δ_c;   kDelta: Δ̄ only;
//   kDeltaCalib (delta_calib): Δ̄ and J_Δ_c, no covariance.
//   imu_generic: the IMU through the paper's dense pipeline (referenceStep), for the fused/generic ratio.
//   imu_dense15_heap: an external-style baseline — the same IMU Jacobians, then a heap-allocated
//     (Eigen::MatrixXd) 15×15 covariance propagation P ← F P Fᵀ + G Q Gᵀ over (Δ, b) per sample and a
//     heap 9×6 bias-Jacobian update, as GTSAM's combined IMU factor does; no buffer.
// Every stream, factor and query also prints "flop": the scalar arithmetic of one sample (one
// call), counted by running the same code on bench::Counted (flop_count.hpp), and "flop/s" at the
// measured time — the distance to the machine's limit (this VM exposes no hardware counters).
// Factor ("factor/imu/…"): one MotionFactor<Imu<double>>::residual, with all four Jacobians or none;
// "factor/imu_combined/…" the same for ImuCombined (15×15 whitening); "stream/imu/combined/…" its stream.
// Queries ("query/imu/…"): x_i ⊞ Δ̄ (state(x)) and the buffered-time query state(x, t, out) (binary
// search in a full buffer, then ⊞).
// This header is what the four TUs share (the streams, the IMU as configured, the flop count, the
// stream loop, the IMU factor's loop); motion_bench_imu.cpp, _odom.cpp, _factor.cpp and _combined.cpp
// compile side by side, where the one TU they were was the Release tree's longest compile and all of
// the -march=native build's wall time. The combined form (motion::ImuCombined) has a TU of its own:
// beside the plain IMU's benchmarks it changed GCC's inlining of those (measured: the plain factor
// 290 → 363 ns, the plain stream 150 → 169 ns, with the plain code unchanged).
#pragma once

#include <wolfpack/io/noise.hpp>
#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#include "flop_count.hpp"

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <random>
#include <vector>

namespace wolfpack::bench {

using motion::Track;

// motion_bench_linked (benchmarks/CMakeLists.txt) defines WOLFPACK_BENCH_LIBRARY_ROWS: it compiles only the
// rows whose code wolfpack::motion holds and counts no flops (motion_bench prints them), since anything
// else would compile motion_bench's header-only code a second time.
#ifdef WOLFPACK_BENCH_LIBRARY_ROWS
inline constexpr bool kCountFlops = false;
#else
inline constexpr bool kCountFlops = true;
#endif

constexpr std::size_t kSamples = 1'000'000;
constexpr std::size_t kCapacity = 1000;  // 5 s of IMU at 200 Hz between keyframes

template <class Data>
struct Sample {
  TimeStamp t;
  Data u;
};

template <class Data>
struct Stream {
  TimeStamp t0;
  std::vector<Sample<Data>> samples;
};

template <class Data>
Stream<Data> makeStream(double rate_hz, auto gen) {
  Stream<Data> s;
  s.t0 = TimeStamp::fromSeconds(10.0);
  s.samples.reserve(kSamples);
  const std::int64_t dt_ns = std::llround(1e9 / rate_hz);
  for (std::size_t k = 0; k < kSamples; ++k) {
    const double t = double(k + 1) / rate_hz;
    s.samples.push_back({s.t0 + Duration::fromNanoseconds(std::int64_t(k + 1) * dt_ns), gen(t, 1.0 / rate_hz)});
  }
  return s;
}

// --- realistic samples per model ---

/// 200 Hz IMU on a slowly turning, accelerating body: a_m = Rᵀ(a_w − g) + noise, ω_m = ω + noise.
inline const Stream<Eigen::Matrix<double, 6, 1>>& imuStream() {
  static const auto s = [] {
    std::mt19937 rng(1);
    std::normal_distribution<double> n(0.0, 1.0);
    lie::SO3d R = lie::SO3d::exp(Eigen::Vector3d(0.1, -0.05, 0.3));
    const Eigen::Vector3d g(0, 0, -9.81);
    return makeStream<Eigen::Matrix<double, 6, 1>>(200.0, [&, R](double t, double dt) mutable {
      const Eigen::Vector3d w(0.3 * std::sin(0.5 * t), 0.2 * std::cos(0.3 * t), 0.5 * std::sin(0.2 * t));
      const Eigen::Vector3d a_w(0.5 * std::sin(t), 0.3 * std::cos(0.7 * t), 0.1 * std::sin(1.3 * t));
      Eigen::Matrix<double, 6, 1> u;
      u << R.rotation().transpose() * (a_w - g) + 0.02 * wolfpack::io::drawVector<3>(n, rng),
          w + 0.002 * wolfpack::io::drawVector<3>(n, rng);
      R = R.compose(lie::SO3d::exp(w * dt));
      return u;
    });
  }();
  return s;
}

// --- models as used in the streams ---

template <class S>
motion::Imu<S> imuModel(bool mounted = true) {
  motion::ImuParams<double> p;  // EuRoC's ADIS16448 figures
  if (mounted)  // a mounted IMU (the slower branch); EuRoC's IMU frame is the body frame (R_b_s = I)
    p.R_b_s = lie::SO3d::exp(Eigen::Vector3d(0.01, -0.02, 1.57)).rotation();
  return motion::Imu<S>(p.template cast<S>());
}
template <class S>
Eigen::Matrix<S, 6, 1> imuBias() {
  return (Eigen::Matrix<double, 6, 1>() << 0.05, -0.02, 0.08, 0.002, -0.001, 0.003).finished().template cast<S>();
}

// --- the arithmetic of a sample ---


/// Scalar operations per integrated sample: the first 200 samples of the stream on Counted.
template <template <class> class M, Track kTrack, class Data>
double flopsPerSample(const M<Counted>& model, const Stream<Data>& stream, const typename M<Counted>::Calib& calib) {
  auto pre = std::make_unique<motion::Preintegrator<M, Counted, 256, kTrack>>(model);
  pre->reset(stream.t0, calib);
  constexpr int n = 200;
  bench::flops() = 0;
  for (int k = 0; k < n; ++k) {
    if (pre->integrate(stream.samples[k].t, stream.samples[k].u.template cast<Counted>()) != motion::Status::kOk) return 0;
  }
  return double(bench::flops()) / n;
}

/// "flop" (per sample or call) and "flop/s" (at the measured rate) beside the time.
inline void reportFlops(benchmark::State& state, double flop, double calls_per_iteration) {
  if (flop <= 0) return;
  state.counters["flop"] = flop;
  state.counters["flop/s"] = benchmark::Counter(flop * calls_per_iteration, benchmark::Counter::kIsIterationInvariantRate);
}

// --- the stream benchmark ---

template <class Pre, class Data>
void runStream(benchmark::State& state, const typename Pre::Model& model, const Stream<Data>& stream,
               const typename Pre::Calib& calib, double flop = 0) {
  auto pre = std::make_unique<Pre>(model);
  for (auto _ : state) {
    pre->reset(stream.t0, calib);
    for (const auto& s : stream.samples) {
      if (pre->size() == Pre::kCapacity) {  // a keyframe: the result goes to a factor, a new buffer starts
        benchmark::DoNotOptimize(pre->delta());
        benchmark::DoNotOptimize(pre->covariance());
        pre->reset(pre->last(), calib);
      }
      if (pre->integrate(s.t, s.u) != motion::Status::kOk) {
        state.SkipWithError("integrate refused a sample");
        return;
      }
    }
    benchmark::DoNotOptimize(pre->delta());
    benchmark::DoNotOptimize(pre->covariance());
    benchmark::DoNotOptimize(pre->jacobianCalib());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(kSamples));
  state.counters["per_sample"] = benchmark::Counter(double(kSamples), benchmark::Counter::kIsIterationInvariantRate |
                                                                          benchmark::Counter::kInvert);
  reportFlops(state, flop, double(kSamples));
}

template <template <class> class M, class S, Track kTrack>
using Pre = motion::Preintegrator<M, S, kCapacity, kTrack>;

/// One model's stream in double, and its "flop" from the same model on Counted: make(S{}) builds
/// the model M<S>, so both come from one expression.
template <template <class> class M, Track kTrack, class Data, class Make>
void runModelStream(benchmark::State& state, Make make, const Stream<Data>& stream,
                    const typename M<double>::Calib& calib) {
  double flop = 0;
  if constexpr (kCountFlops) flop = flopsPerSample<M, kTrack>(make(Counted{}), stream, calib.template cast<Counted>());
  runStream<Pre<M, double, kTrack>>(state, make(double{}), stream, calib, flop);
}

/// The IMU without its fused steps: the pre-integrator falls back to referenceStep (dense products).
template <class S>
struct ImuGeneric : motion::Imu<S> {
  using motion::Imu<S>::Imu;
  template <class... A>
  void step(A&&...) const = delete;
  template <class... A>
  void stepCombined(A&&...) const = delete;
};

// --- the IMU factor (motion_bench_factor.cpp; the combined form's in motion_bench_combined.cpp) ---

using ImuPre = Pre<motion::Imu, double, Track::kAll>;

/// A full buffer (kCapacity samples, 5 s) of the IMU stream, for model M (Imu or ImuCombined).
template <template <class> class M = motion::Imu>
const Pre<M, double, Track::kAll>& fullImuBuffer() {
  static const auto pre = [] {
    auto p = std::make_unique<Pre<M, double, Track::kAll>>(M<double>(imuModel<double>()));
    p->reset(imuStream().t0, imuBias<double>());
    for (std::size_t k = 0; k < kCapacity; ++k)
      if (p->integrate(imuStream().samples[k].t, imuStream().samples[k].u) != motion::Status::kOk) std::abort();
    return p;
  }();
  return *pre;
}

/// A ring of 16 inputs near the solution, so that nothing folds or caches (inline: the TUs share it).
struct FactorInputs {
  static constexpr int kN = 16;
  motion::NavState<double> x_i[kN], x_j[kN];
  Eigen::Matrix<double, 6, 1> b_i[kN], b_j[kN];
  explicit FactorInputs(const ImuPre& pre = fullImuBuffer()) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    auto tangent = [&](double scale) {
      Eigen::Matrix<double, 9, 1> t;
      for (int k = 0; k < 9; ++k) t[k] = scale * u(rng);
      return t;
    };
    for (int k = 0; k < kN; ++k) {
      x_i[k] = motion::NavState<double>::identity().plus(tangent(1.0));
      x_j[k] = pre.state(x_i[k]).plus(tangent(0.01));
      b_i[k] = imuBias<double>() + 0.01 * tangent(1.0).head<6>();
      b_j[k] = b_i[k] + 0.001 * tangent(1.0).head<6>();
    }
  }
};

/// One MotionFactor<M<double>>::residual per iteration, with all four Jacobians (kJac) or none.
template <bool kJac, template <class> class M>
void runImuFactor(benchmark::State& state) {
  using F = motion::MotionFactor<M<double>>;
  const auto& pre = fullImuBuffer<M>();
  const F f(pre.model(), pre.result());
  if (!f.valid()) {
    state.SkipWithError("invalid factor");
    return;
  }
  const FactorInputs in;  // a combined model's delta is the plain one's, bit for bit
  typename F::J_res_state J_xi, J_xj;
  typename F::J_res_calib J_ci, J_cj;
  double flop = 0;
  if constexpr (kCountFlops) {  // the arithmetic of one call, on Counted
    using FC = motion::MotionFactor<M<Counted>>;
    const FC fc = f.cast(M<Counted>(imuModel<Counted>()));
    typename FC::J_res_state Jc_xi, Jc_xj;
    typename FC::J_res_calib Jc_ci, Jc_cj;
    const auto xi = in.x_i[0].cast<Counted>(), xj = in.x_j[0].cast<Counted>();
    const Eigen::Matrix<Counted, 6, 1> bi = in.b_i[0].cast<Counted>(), bj = in.b_j[0].cast<Counted>();
    bench::flops() = 0;
    if (kJac) benchmark::DoNotOptimize(fc.residual(xi, xj, bi, bj, &Jc_xi, &Jc_xj, &Jc_ci, &Jc_cj));
    else benchmark::DoNotOptimize(fc.residual(xi, xj, bi, bj));
    flop = double(bench::flops());
  }
  int i = 0;
  for (auto _ : state) {
    const int k = i++ & 15;
    auto r = kJac ? f.residual(in.x_i[k], in.x_j[k], in.b_i[k], in.b_j[k], &J_xi, &J_xj, &J_ci, &J_cj)
                  : f.residual(in.x_i[k], in.x_j[k], in.b_i[k], in.b_j[k]);
    benchmark::DoNotOptimize(r);
    if constexpr (kJac) {
      benchmark::DoNotOptimize(J_xi);
      benchmark::DoNotOptimize(J_xj);
      benchmark::DoNotOptimize(J_ci);
      benchmark::DoNotOptimize(J_cj);
    }
  }
  reportFlops(state, flop, 1.0);
}

}  // namespace wolfpack::bench
