// motion_bench (motion_bench.hpp): the IMU streams — fused, body frame, float, the generic pipeline and the dense heap baseline.
#include "motion_bench.hpp"

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <cstdint>

namespace {

using namespace wolfpack;
using namespace wolfpack::bench;
using motion::Track;

#ifndef WOLFPACK_BENCH_LIBRARY_ROWS  // float, the generic pipeline and the baseline: header-only code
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

static_assert(!motion::HasFusedStep<ImuGeneric<double>> && motion::HasFusedStep<motion::Imu<double>>);
#endif

template <Track kTrack>
void StreamImu(benchmark::State& s) {
  runModelStream<motion::Imu, kTrack>(s, [](auto x) { return imuModel<decltype(x)>(); }, imuStream(), imuBias<double>());
}
template <Track kTrack>
void StreamImuBodyFrame(benchmark::State& s) {
  runModelStream<motion::Imu, kTrack>(s, [](auto x) { return imuModel<decltype(x)>(false); }, imuStream(),
                                      imuBias<double>());
}
#ifndef WOLFPACK_BENCH_LIBRARY_ROWS
template <Track kTrack>
void StreamImuFloat(benchmark::State& s) {
  runStream<Pre<motion::Imu, float, kTrack>>(s, imuModel<float>(), imuStreamFloat(), imuBias<float>());
}
template <Track kTrack>
void StreamImuGeneric(benchmark::State& s) {
  runModelStream<ImuGeneric, kTrack>(
      s, [](auto x) { return ImuGeneric<decltype(x)>(imuModel<decltype(x)>().params()); }, imuStream(), imuBias<double>());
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
#endif

[[maybe_unused]] const bool registered = [] {
  using benchmark::RegisterBenchmark;
  const auto ms = benchmark::kMillisecond;
  RegisterBenchmark("stream/imu/all/double", StreamImu<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/imu/delta/double", StreamImu<Track::kDelta>)->Unit(ms);
  RegisterBenchmark("stream/imu/delta_calib/double", StreamImu<Track::kDeltaCalib>)->Unit(ms);
  RegisterBenchmark("stream/imu_body_frame/all/double", StreamImuBodyFrame<Track::kAll>)->Unit(ms);
#ifndef WOLFPACK_BENCH_LIBRARY_ROWS
  RegisterBenchmark("stream/imu/all/float", StreamImuFloat<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/imu/delta/float", StreamImuFloat<Track::kDelta>)->Unit(ms);
  RegisterBenchmark("stream/imu_generic/all/double", StreamImuGeneric<Track::kAll>)->Unit(ms);
  RegisterBenchmark("stream/imu_dense15_heap/all/double", StreamImuDense15Heap)->Unit(ms);
#endif
  return true;
}();

}  // namespace
