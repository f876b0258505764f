// Pose graphs to SE-Sync's optimum (issue 12): wolfpack's solve (the tree, its Ceres mirror,
// ChordalRelativePose with analytic Jacobians) against Ceres used directly the way its pose-graph
// examples are written (raw parameter arrays, the same cost with AutoDiffCostFunction, yaw as a
// plain scalar in 2D, EigenQuaternionManifold in 3D). Same start (the chordal initialization), same
// solver options (sparse normal Cholesky, LM, the example's tolerances), same cost.
//   pose_graph_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Time: one whole solve (wolfpack: the tree, the mirror, Ceres and the write-back; Ceres: building
// its problem and solving), median over repetitions. Counters: f, the SE-Sync cost reached;
// iterations.
#include "../examples/common/data_dir.hpp"
#include "../examples/pose_graph/pose_graph_run.hpp"

#include <wolfpack/io/g2o.hpp>
#include <wolfpack/plugins/relative_pose/pose_graph.hpp>

#include "../examples/pose_graph/pose_graph_instances.hpp"  // compiled in pose_graph_run.cpp

#include <benchmark/benchmark.h>
#include <ceres/autodiff_cost_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

using namespace wolfpack;
namespace pg = wolfpack::pose_graph;
namespace run = wolfpack::examples::pose_graph;

namespace {

std::string graphPath(const char* name) { return wolfpack::examples::dataDir() + "/posegraphs/" + name; }

struct Chordal2d {
  double zx, zy, Rz00, Rz10, Rz01, Rz11, st, sk;
  template <class T>
  bool operator()(const T* p_i, const T* th_i, const T* p_j, const T* th_j, T* r) const {
    using std::cos, std::sin;
    const T ci = cos(th_i[0]), si = sin(th_i[0]), dx = p_j[0] - p_i[0], dy = p_j[1] - p_i[1];
    r[0] = st * (ci * dx + si * dy - zx);
    r[1] = st * (-si * dx + ci * dy - zy);
    const T c = cos(th_j[0] - th_i[0]), s = sin(th_j[0] - th_i[0]);
    r[2] = sk * (c - Rz00);
    r[3] = sk * (s - Rz10);
    r[4] = sk * (-s - Rz01);
    r[5] = sk * (c - Rz11);
    return true;
  }
};

struct Chordal3d {
  Eigen::Vector3d zp;
  Eigen::Matrix3d Rz;
  double st, sk;
  template <class T>
  bool operator()(const T* p_i, const T* q_i, const T* p_j, const T* q_j, T* r) const {
    const Eigen::Map<const Eigen::Quaternion<T>> Qi(q_i), Qj(q_j);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> Pi(p_i), Pj(p_j);
    const Eigen::Matrix<T, 3, 3> Rit = Qi.toRotationMatrix().transpose();
    const Eigen::Matrix<T, 3, 1> q = Rit * (Pj - Pi) - zp.cast<T>();
    const Eigen::Matrix<T, 3, 3> E = Rit * Qj.toRotationMatrix() - Rz.cast<T>();
    for (int k = 0; k < 3; ++k) r[k] = T(st) * q[k];
    for (int k = 0; k < 9; ++k) r[3 + k] = T(sk) * E(k % 3, k / 3);
    return true;
  }
};

ceres::Solver::Options ceresOptions() {
  const auto b = run::RunOptions::defaultBackend();
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  o.max_num_iterations = b.max_iterations;
  o.function_tolerance = b.function_tolerance;
  o.gradient_tolerance = b.gradient_tolerance;
  o.parameter_tolerance = b.parameter_tolerance;
  return o;
}

template <class Space>
void ceresDirect(benchmark::State& state, const char* name) {
  const auto graph = pg::fromG2o<Space>(io::readG2o(graphPath(name)));
  const auto init = pg::chordalInit(graph);
  double f = 0;
  int iterations = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    constexpr int d = Space::kDim;
    std::vector<double> p(graph.size() * d), o(graph.size() * (d == 2 ? 1 : 4));
    for (std::size_t k = 0; k < graph.size(); ++k) {
      for (int a = 0; a < d; ++a) p[d * k + a] = init[k].p.coeffs()[a];
      if constexpr (d == 2) o[k] = init[k].R.angle();
      else for (int a = 0; a < 4; ++a) o[4 * k + a] = init[k].R.coeffs()[a];  // x y z w, Eigen's order
    }
    ceres::Problem problem;
    auto* quat = d == 3 ? new ceres::EigenQuaternionManifold : nullptr;  // owned by the problem
    const int os = d == 2 ? 1 : 4;
    for (const auto& e : graph.edges) {
      double* args[4] = {&p[d * e.i], &o[os * e.i], &p[d * e.j], &o[os * e.j]};
      ceres::CostFunction* cost;
      if constexpr (d == 2) {
        const Eigen::Matrix2d Rz = e.R_z.rotation();
        cost = new ceres::AutoDiffCostFunction<Chordal2d, 6, 2, 1, 2, 1>(new Chordal2d{
            e.z_p[0], e.z_p[1], Rz(0, 0), Rz(1, 0), Rz(0, 1), Rz(1, 1), std::sqrt(e.tau), std::sqrt(e.kappa)});
      } else {
        cost = new ceres::AutoDiffCostFunction<Chordal3d, 12, 3, 4, 3, 4>(
            new Chordal3d{e.z_p, e.R_z.rotation(), std::sqrt(e.tau), std::sqrt(e.kappa)});
      }
      problem.AddResidualBlock(cost, nullptr, args, 4);
      if (quat) {
        problem.SetManifold(args[1], quat);
        problem.SetManifold(args[3], quat);
      }
    }
    problem.SetParameterBlockConstant(&p[0]);
    problem.SetParameterBlockConstant(&o[0]);
    ceres::Solver::Summary summary;
    ceres::Solve(ceresOptions(), &problem, &summary);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    iterations = static_cast<int>(summary.iterations.size());  // as SolveReport counts (iteration 0 included)
    f = 2.0 * summary.final_cost;
  }
  state.counters["f"] = f;
  state.counters["iterations"] = iterations;
}

void ceresDirect2d(benchmark::State& state, const char* name) { ceresDirect<Space2d>(state, name); }
void ceresDirect3d(benchmark::State& state, const char* name) { ceresDirect<Space3d>(state, name); }

void wolfpackSolve(benchmark::State& state, const char* name) {
  run::RunResult r;
  for (auto _ : state) {
    r = run::run(graphPath(name));
    state.SetIterationTime(r.total_seconds);  // the tree, the mirror, Ceres, the write-back (not the read)
  }
  state.counters["f"] = r.final_isotropic;
  state.counters["iterations"] = r.iterations;
}

}  // namespace

#define WOLFPACK_POSE_GRAPH_BENCH(label, file, ceres_direct)                                       \
  BENCHMARK_CAPTURE(wolfpackSolve, label, file)->UseManualTime()->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(ceres_direct, label, file)->UseManualTime()->Unit(benchmark::kMillisecond);

WOLFPACK_POSE_GRAPH_BENCH(intel, "intel.g2o", ceresDirect2d)
WOLFPACK_POSE_GRAPH_BENCH(mit, "MIT.g2o", ceresDirect2d)
WOLFPACK_POSE_GRAPH_BENCH(manhattan, "manhattan.g2o", ceresDirect2d)
WOLFPACK_POSE_GRAPH_BENCH(garage, "parking-garage.g2o", ceresDirect3d)
WOLFPACK_POSE_GRAPH_BENCH(sphere2500, "sphere2500.g2o", ceresDirect3d)
