// Lie group operations, with and without their Jacobians (ns per operation).
//   lie_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Names: <op>/<Group>[/J]; "/J" computes every Jacobian the operation offers.
#include <wolfpack/lie/lie.hpp>

#include <benchmark/benchmark.h>

#include <random>

namespace {

namespace lie = wolfpack::lie;

template <class G>
typename G::Tangent randomTangent(std::mt19937& gen, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  typename G::Tangent t;
  for (int i = 0; i < G::kTangentDim; ++i) t[i] = u(gen);
  return t;
}

/// A small ring of inputs so that the compiler cannot fold the operation away.
template <class G>
struct Inputs {
  static constexpr int kN = 16;
  G X[kN], Y[kN];
  typename G::Tangent t[kN];
  typename G::Point p[kN];
  Inputs() {
    std::mt19937 gen(7);
    for (int i = 0; i < kN; ++i) {
      X[i] = G::exp(randomTangent<G>(gen));
      Y[i] = G::exp(randomTangent<G>(gen));
      t[i] = randomTangent<G>(gen, 0.5);
      std::uniform_real_distribution<double> u(-2, 2);
      for (int k = 0; k < G::kDim; ++k) p[i][k] = u(gen);
    }
  }
};

template <class G, bool kJac>
void Exp(benchmark::State& s) {
  Inputs<G> in;
  typename G::Jacobian J;
  int i = 0;
  for (auto _ : s) {
    G r = G::exp(in.t[i++ & 15], kJac ? &J : nullptr);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(J);
  }
}
template <class G, bool kJac>
void Log(benchmark::State& s) {
  Inputs<G> in;
  typename G::Jacobian J;
  int i = 0;
  for (auto _ : s) {
    auto r = in.X[i++ & 15].log(kJac ? &J : nullptr);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(J);
  }
}
template <class G, bool kJac>
void Compose(benchmark::State& s) {
  Inputs<G> in;
  typename G::Jacobian J1, J2;
  int i = 0;
  for (auto _ : s) {
    const int k = i++ & 15;
    G r = in.X[k].compose(in.Y[k], kJac ? &J1 : nullptr, kJac ? &J2 : nullptr);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(J1);
  }
}
template <class G, bool kJac>
void Inverse(benchmark::State& s) {
  Inputs<G> in;
  typename G::Jacobian J;
  int i = 0;
  for (auto _ : s) {
    G r = in.X[i++ & 15].inverse(kJac ? &J : nullptr);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(J);
  }
}
template <class G, bool kJac>
void Act(benchmark::State& s) {
  Inputs<G> in;
  Eigen::Matrix<double, G::kDim, G::kTangentDim> J1;
  Eigen::Matrix<double, G::kDim, G::kDim> J2;
  int i = 0;
  for (auto _ : s) {
    const int k = i++ & 15;
    auto r = in.X[k].act(in.p[k], kJac ? &J1 : nullptr, kJac ? &J2 : nullptr);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(J1);
  }
}
template <class G, bool kJac>
void Plus(benchmark::State& s) {
  Inputs<G> in;
  typename G::Jacobian J1, J2;
  int i = 0;
  for (auto _ : s) {
    const int k = i++ & 15;
    G r = in.X[k].plus(in.t[k], kJac ? &J1 : nullptr, kJac ? &J2 : nullptr);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(J1);
  }
}
template <class G, bool kJac>
void Minus(benchmark::State& s) {
  Inputs<G> in;
  typename G::Jacobian J1, J2;
  int i = 0;
  for (auto _ : s) {
    const int k = i++ & 15;
    auto r = in.X[k].minus(in.Y[k], kJac ? &J1 : nullptr, kJac ? &J2 : nullptr);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(J1);
  }
}
template <class G, bool kJac>
void Between(benchmark::State& s) {
  Inputs<G> in;
  typename G::Jacobian J1, J2;
  int i = 0;
  for (auto _ : s) {
    const int k = i++ & 15;
    G r = in.X[k].between(in.Y[k], kJac ? &J1 : nullptr, kJac ? &J2 : nullptr);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(J1);
  }
}

#define WOLFPACK_LIE_BENCH(op, G)                            \
  BENCHMARK(op<lie::G, false>)->Name(#op "/" #G);            \
  BENCHMARK(op<lie::G, true>)->Name(#op "/" #G "/J");

#define WOLFPACK_LIE_BENCH_GROUP(G) \
  WOLFPACK_LIE_BENCH(Exp, G)        \
  WOLFPACK_LIE_BENCH(Log, G)        \
  WOLFPACK_LIE_BENCH(Compose, G)    \
  WOLFPACK_LIE_BENCH(Inverse, G)    \
  WOLFPACK_LIE_BENCH(Act, G)        \
  WOLFPACK_LIE_BENCH(Plus, G)       \
  WOLFPACK_LIE_BENCH(Minus, G)      \
  WOLFPACK_LIE_BENCH(Between, G)

WOLFPACK_LIE_BENCH_GROUP(SO3d)
WOLFPACK_LIE_BENCH_GROUP(SE3d)
WOLFPACK_LIE_BENCH_GROUP(SE2d)
WOLFPACK_LIE_BENCH_GROUP(SE23d)

}  // namespace
