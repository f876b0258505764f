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
  RegisterBenchmark("factor/imu/J", FactorImu<true>);
  RegisterBenchmark("factor/imu", FactorImu<false>);
  RegisterBenchmark("query/imu/state(x)", QueryImuLast);
  RegisterBenchmark("query/imu/state(x,t)", QueryImuAtTime);
  return true;
}();

}  // namespace
