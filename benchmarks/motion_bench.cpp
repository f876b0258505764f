// Motion pre-integration, the motion factor and state queries (ARCHITECTURE.md §4).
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
// Factor ("factor/imu/…"): one MotionFactor<Imu<double>>::residual, with all four Jacobians or none.
// Queries ("query/imu/…"): x_i ⊞ Δ̄ (state(x)) and the buffered-time query state(x, t, out) (binary
// search in a full buffer, then ⊞).
#include <wolfpack/motion/models/diffdrive.hpp>
#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/motion/models/odom2d.hpp>
#include <wolfpack/motion/models/odom3d.hpp>
#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#include "flop_count.hpp"

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <vector>

namespace {

using namespace wolfpack;
using motion::Track;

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
const Stream<Eigen::Matrix<double, 6, 1>>& imuStream() {
  static const auto s = [] {
    std::mt19937 rng(1);
    std::normal_distribution<double> n(0.0, 1.0);
    lie::SO3d R = lie::SO3d::exp(Eigen::Vector3d(0.1, -0.05, 0.3));
    const Eigen::Vector3d g(0, 0, -9.81);
    return makeStream<Eigen::Matrix<double, 6, 1>>(200.0, [&, R](double t, double dt) mutable {
      const Eigen::Vector3d w(0.3 * std::sin(0.5 * t), 0.2 * std::cos(0.3 * t), 0.5 * std::sin(0.2 * t));
      const Eigen::Vector3d a_w(0.5 * std::sin(t), 0.3 * std::cos(0.7 * t), 0.1 * std::sin(1.3 * t));
      Eigen::Matrix<double, 6, 1> u;
      u << R.rotation().transpose() * (a_w - g) + 0.02 * Eigen::Vector3d(n(rng), n(rng), n(rng)),
          w + 0.002 * Eigen::Vector3d(n(rng), n(rng), n(rng));
      R = R.compose(lie::SO3d::exp(w * dt));
      return u;
    });
  }();
  return s;
}

const Stream<Eigen::Matrix<float, 6, 1>>& imuStreamFloat() {
  static const auto s = [] {
    Stream<Eigen::Matrix<float, 6, 1>> f;
    f.t0 = imuStream().t0;
    f.samples.reserve(kSamples);
    for (const auto& x : imuStream().samples) f.samples.push_back({x.t, x.u.cast<float>()});
    return f;
  }();
  return s;
}

/// 100 Hz planar odometry increments of a robot at ~0.5 m/s, turning slowly.
const Stream<Eigen::Vector3d>& odom2dStream() {
  static const auto s = makeStream<Eigen::Vector3d>(100.0, [](double t, double dt) {
    const double v = 0.5 + 0.2 * std::sin(0.1 * t), w = 0.3 * std::sin(0.05 * t);
    return Eigen::Vector3d(v * dt, 0.001 * v * dt * std::cos(t), w * dt);
  });
  return s;
}

/// 70 Hz twist (v, ω), as MRCLAM's robots log it.
const Stream<Eigen::Vector2d>& twistStream() {
  static const auto s = makeStream<Eigen::Vector2d>(70.0, [](double t, double) {
    return Eigen::Vector2d(0.5 + 0.2 * std::sin(0.1 * t), 0.3 * std::sin(0.05 * t));
  });
  return s;
}

/// 100 Hz 3D odometry increments (dp, dθ).
const Stream<Eigen::Matrix<double, 6, 1>>& odom3dStream() {
  static const auto s = makeStream<Eigen::Matrix<double, 6, 1>>(100.0, [](double t, double dt) {
    Eigen::Matrix<double, 6, 1> u;
    u << 0.5 * dt, 0.02 * std::sin(t) * dt, 0.01 * std::cos(0.3 * t) * dt,  //
        0.05 * std::sin(0.2 * t) * dt, 0.03 * std::cos(0.4 * t) * dt, 0.3 * std::sin(0.05 * t) * dt;
    return u;
  });
  return s;
}

/// 100 Hz wheel angle increments (Δφ_L, Δφ_R) of 0.1 m wheels, 0.5 m apart.
const Stream<Eigen::Vector2d>& wheelStream() {
  static const auto s = makeStream<Eigen::Vector2d>(100.0, [](double t, double dt) {
    const double v = 0.5 + 0.2 * std::sin(0.1 * t), w = 0.3 * std::sin(0.05 * t);
    return Eigen::Vector2d((v - 0.25 * w) / 0.1 * dt, (v + 0.25 * w) / 0.1 * dt);
  });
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

/// The IMU without its fused step(): the pre-integrator falls back to referenceStep (dense products).
template <class S>
struct ImuGeneric : motion::Imu<S> {
  using motion::Imu<S>::Imu;
  template <class... A>
  void step(A&&...) const = delete;
};
static_assert(!motion::HasFusedStep<ImuGeneric<double>> && motion::HasFusedStep<motion::Imu<double>>);

// --- the arithmetic of a sample ---

using bench::Counted;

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
void reportFlops(benchmark::State& state, double flop, double calls_per_iteration) {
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

template <Track kTrack>
void StreamImu(benchmark::State& s) {
  runStream<Pre<motion::Imu, double, kTrack>>(s, imuModel<double>(), imuStream(), imuBias<double>(),
                                              flopsPerSample<motion::Imu, kTrack>(imuModel<Counted>(), imuStream(), imuBias<Counted>()));
}
template <Track kTrack>
void StreamImuBodyFrame(benchmark::State& s) {
  runStream<Pre<motion::Imu, double, kTrack>>(
      s, imuModel<double>(false), imuStream(), imuBias<double>(),
      flopsPerSample<motion::Imu, kTrack>(imuModel<Counted>(false), imuStream(), imuBias<Counted>()));
}
template <Track kTrack>
void StreamImuFloat(benchmark::State& s) {
  runStream<Pre<motion::Imu, float, kTrack>>(s, imuModel<float>(), imuStreamFloat(), imuBias<float>());
}
template <Track kTrack>
void StreamImuGeneric(benchmark::State& s) {
  runStream<Pre<ImuGeneric, double, kTrack>>(
      s, ImuGeneric<double>(imuModel<double>().params()), imuStream(), imuBias<double>(),
      flopsPerSample<ImuGeneric, kTrack>(ImuGeneric<Counted>(imuModel<Counted>().params()), imuStream(), imuBias<Counted>()));
}
template <Track kTrack>
void StreamOdom2d(benchmark::State& s) {
  runStream<Pre<motion::Odom2d, double, kTrack>>(s, motion::Odom2d<double>(), odom2dStream(), {},
                                                 flopsPerSample<motion::Odom2d, kTrack>(motion::Odom2d<Counted>(), odom2dStream(), {}));
}
template <Track kTrack>
void StreamOdom2dTwist(benchmark::State& s) {
  runStream<Pre<motion::Odom2dTwist, double, kTrack>>(
      s, motion::Odom2dTwist<double>(), twistStream(), {},
      flopsPerSample<motion::Odom2dTwist, kTrack>(motion::Odom2dTwist<Counted>(), twistStream(), {}));
}
template <Track kTrack>
void StreamOdom3d(benchmark::State& s) {
  runStream<Pre<motion::Odom3d, double, kTrack>>(s, motion::Odom3d<double>(), odom3dStream(), {},
                                                 flopsPerSample<motion::Odom3d, kTrack>(motion::Odom3d<Counted>(), odom3dStream(), {}));
}
template <Track kTrack>
void StreamDiffDrive(benchmark::State& s) {
  runStream<Pre<motion::DiffDrive, double, kTrack>>(
      s, motion::DiffDrive<double>(), wheelStream(), Eigen::Vector3d(0.1, 0.1, 0.5),
      flopsPerSample<motion::DiffDrive, kTrack>(motion::DiffDrive<Counted>(), wheelStream(),
                                                Eigen::Vector3d(0.1, 0.1, 0.5).cast<Counted>()));
}

/// The external-style baseline: fixed-size model Jacobians, then dense heap products over 15 states.
void StreamImuDense15Heap(benchmark::State& state) {
  using M = motion::Imu<double>;
  using T_ = motion::ModelTypes<M>;
  const M m = imuModel<double>();
  const auto& stream = imuStream();
  const M::Calib c = imuBias<double>();
  const double va = m.params().acc_noise * m.params().acc_noise, vg = m.params().gyro_noise * m.params().gyro_noise;
  const double vba = m.params().acc_drift * m.params().acc_drift, vbg = m.params().gyro_drift * m.params().gyro_drift;
  for (auto _ : state) {
    M::Delta D = M::Delta::identity();
    Eigen::MatrixXd P = Eigen::MatrixXd::Zero(15, 15), J = Eigen::MatrixXd::Zero(9, 6);
    TimeStamp t_last = stream.t0;
    std::size_t n = 0;
    for (const auto& s : stream.samples) {
      if (n++ == kCapacity) {
        benchmark::DoNotOptimize(P.data());
        D = M::Delta::identity();
        P.setZero();
        J.setZero();
        n = 1;
      }
      const double dt = (s.t - t_last).seconds();
      t_last = s.t;
      T_::J_v_u J_v_u;
      T_::J_v_c J_v_c;
      T_::J_delta_v J_d_v;
      T_::J_delta_delta J_D_D, J_D_d;
      const auto v = m.calibrate(s.u, c, &J_v_u, &J_v_c);
      const auto d = m.delta(v, dt, &J_d_v);
      D = m.compose(D, d, dt, &J_D_D, &J_D_d);
      Eigen::MatrixXd F = Eigen::MatrixXd::Identity(15, 15);
      F.topLeftCorner(9, 9) = J_D_D;
      F.topRightCorner(9, 6) = J_D_d * J_d_v * J_v_c;
      Eigen::MatrixXd G = Eigen::MatrixXd::Zero(15, 12);
      G.topLeftCorner(9, 6) = J_D_d * J_d_v * J_v_u;
      G.bottomRightCorner(6, 6).setIdentity();
      Eigen::VectorXd q(12);
      q << Eigen::Vector3d::Constant(va / dt), Eigen::Vector3d::Constant(vg / dt),
          Eigen::Vector3d::Constant(vba * dt), Eigen::Vector3d::Constant(vbg * dt);
      P = F * P * F.transpose() + G * q.asDiagonal() * G.transpose();
      J = F.topLeftCorner(9, 9) * J + F.topRightCorner(9, 6);
    }
    benchmark::DoNotOptimize(D);
    benchmark::DoNotOptimize(P.data());
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(kSamples));
  state.counters["per_sample"] = benchmark::Counter(double(kSamples), benchmark::Counter::kIsIterationInvariantRate |
                                                                          benchmark::Counter::kInvert);
}

// --- the IMU factor and the state queries ---

using ImuPre = Pre<motion::Imu, double, Track::kAll>;

/// A full buffer (kCapacity samples, 5 s) of the IMU stream.
const ImuPre& fullImuBuffer() {
  static const auto pre = [] {
    auto p = std::make_unique<ImuPre>(imuModel<double>());
    p->reset(imuStream().t0, imuBias<double>());
    for (std::size_t k = 0; k < kCapacity; ++k)
      if (p->integrate(imuStream().samples[k].t, imuStream().samples[k].u) != motion::Status::kOk) std::abort();
    return p;
  }();
  return *pre;
}

/// A ring of 16 inputs near the solution, so that nothing folds or caches.
struct FactorInputs {
  static constexpr int kN = 16;
  motion::NavState<double> x_i[kN], x_j[kN];
  Eigen::Matrix<double, 6, 1> b_i[kN], b_j[kN];
  explicit FactorInputs(const ImuPre& pre) {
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

template <bool kJac>
void FactorImu(benchmark::State& state) {
  using F = motion::MotionFactor<motion::Imu<double>>;
  const ImuPre& pre = fullImuBuffer();
  const F f(pre.model(), pre.result());
  if (!f.valid()) {
    state.SkipWithError("invalid factor");
    return;
  }
  const FactorInputs in(pre);
  F::J_res_state J_xi, J_xj;
  F::J_res_calib J_ci, J_cj;
  {  // the arithmetic of one call, on Counted
    using FC = motion::MotionFactor<motion::Imu<Counted>>;
    const FC fc = f.cast(imuModel<Counted>());
    FC::J_res_state Jc_xi, Jc_xj;
    FC::J_res_calib Jc_ci, Jc_cj;
    const auto xi = in.x_i[0].cast<Counted>(), xj = in.x_j[0].cast<Counted>();
    const Eigen::Matrix<Counted, 6, 1> bi = in.b_i[0].cast<Counted>(), bj = in.b_j[0].cast<Counted>();
    bench::flops() = 0;
    if (kJac) benchmark::DoNotOptimize(fc.residual(xi, xj, bi, bj, &Jc_xi, &Jc_xj, &Jc_ci, &Jc_cj));
    else benchmark::DoNotOptimize(fc.residual(xi, xj, bi, bj));
  }
  const double flop = double(bench::flops());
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

void QueryImuLast(benchmark::State& state) {
  const ImuPre& pre = fullImuBuffer();
  const FactorInputs in(pre);
  const motion::Imu<Counted> model = imuModel<Counted>();
  const auto D = pre.delta().cast<Counted>();
  const auto x0 = in.x_i[0].cast<Counted>();
  bench::flops() = 0;
  benchmark::DoNotOptimize(model.plus(x0, D, Counted(pre.duration())));  // what state(x) computes
  const double flop = double(bench::flops());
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
  const auto ms = benchmark::kMillisecond;
  RegisterBenchmark("stream/imu/all/double", StreamImu<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/imu/delta/double", StreamImu<Track::kDelta>)->Unit(ms);
  RegisterBenchmark("stream/imu/delta_calib/double", StreamImu<Track::kDeltaCalib>)->Unit(ms);
  RegisterBenchmark("stream/imu_body_frame/all/double", StreamImuBodyFrame<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/imu/all/float", StreamImuFloat<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/imu/delta/float", StreamImuFloat<Track::kDelta>)->Unit(ms);
  RegisterBenchmark("stream/imu_generic/all/double", StreamImuGeneric<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/imu_dense15_heap/all/double", StreamImuDense15Heap)->Unit(ms);
  RegisterBenchmark("stream/odom2d/all/double", StreamOdom2d<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/odom2d/delta/double", StreamOdom2d<Track::kDelta>)->Unit(ms);
  RegisterBenchmark("stream/odom2d_twist/all/double", StreamOdom2dTwist<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/odom2d_twist/delta/double", StreamOdom2dTwist<Track::kDelta>)->Unit(ms);
  RegisterBenchmark("stream/odom3d/all/double", StreamOdom3d<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/odom3d/delta/double", StreamOdom3d<Track::kDelta>)->Unit(ms);
  RegisterBenchmark("stream/diffdrive/all/double", StreamDiffDrive<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/diffdrive/delta/double", StreamDiffDrive<Track::kDelta>)->Unit(ms);
  RegisterBenchmark("factor/imu/J", FactorImu<true>);
  RegisterBenchmark("factor/imu", FactorImu<false>);
  RegisterBenchmark("query/imu/state(x)", QueryImuLast);
  RegisterBenchmark("query/imu/state(x,t)", QueryImuAtTime);
  return true;
}();

}  // namespace
