// Real Ceres solves with the motion cost functions and LieManifold (SPARSE_NORMAL_CHOLESKY, SuiteSparse):
//  * IMU: 1 s of simulated samples, x_i and b_i constant, x_j and b_j started far from the truth;
//    they converge to x_i ⊞ Δ̄ and b_i with a zero final cost.
//  * DiffDrive: a closed ring of 20 poses (fixed to the ground truth) and 20 factors, the calibration
//    (r_L, r_R, b) estimated from a wrong guess. One solve recovers it to first order (Δ(c) is
//    linearized at c̄); re-integrating at the estimate (updateCalibration, as a processor would) and
//    solving again recovers it to round-off. The stacked J_r_c shows why: it has full rank when the
//    ring mixes two wheel-speed ratios, and rank 2 when every segment has the same one.
#include "motion/model_fixtures.hpp"

#include <wolfpack/lie/so2.hpp>
#include <wolfpack/lie/so3.hpp>
#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>
#include <wolfpack/solver/ceres/manifold.hpp>
#include <wolfpack/solver/ceres/motion_factor_cost.hpp>

#include <ceres/problem.h>
#include <ceres/solver.h>

#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <Eigen/SVD>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

using namespace wolfpack;
using namespace wolfpack::test;
namespace cb = wolfpack::ceres_backend;

namespace {

ceres::Solver::Options sparseOptions() {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  o.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  o.function_tolerance = 1e-20;
  o.gradient_tolerance = 1e-20;
  o.parameter_tolerance = 1e-14;
  o.max_num_iterations = 50;
  o.num_threads = 1;
  return o;
}

}  // namespace

TEST_CASE("solver: IMU factor solve, x_j and b_j converge to x_i ⊞ Δ̄ and b_i", "[solver][solve]") {
  REQUIRE(ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE));
  using Model = motion::Imu<double>;
  const Model model = Fixture<motion::Imu>::model<double>();
  motion::Preintegrator<motion::Imu, double, 256> pre(model);
  const Eigen::Matrix<double, 6, 1> b_bar = Fixture<motion::Imu>::calib();
  pre.reset(TimeStamp::fromSeconds(10.0), b_bar);
  // 1 s at 200 Hz of a smooth, turning, accelerating motion (specific force ≈ gravity + wiggles).
  for (int k = 1; k <= 200; ++k) {
    const double t = k * 0.005;
    Eigen::Matrix<double, 6, 1> u;
    u << 0.8 * std::sin(2 * t), 0.5 * std::cos(3 * t), 9.81 + 0.3 * std::sin(t), 0.3 * std::sin(t), -0.2,
        0.6 * std::cos(2 * t);
    REQUIRE(pre.integrate(TimeStamp::fromSeconds(10.0 + t), u + b_bar) == motion::Status::kOk);
  }
  REQUIRE(pre.duration() == Approx(1.0));
  const motion::MotionFactor<Model> factor(model, pre.result());
  REQUIRE(factor.valid());

  const motion::NavState<double> x_i(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.5, -0.2, 0.1),
                                     lie::SO3d::exp(Eigen::Vector3d(0.3, -0.2, 0.5)));
  const motion::NavState<double> truth = pre.state(x_i);  // x_i ⊞ Δ̄
  using Layout = cb::StateBlocks<motion::NavState<double>>;

  std::array<double, 3> p_i{}, v_i{}, p_j{}, v_j{};
  std::array<double, 4> q_i{}, q_j{};
  std::array<double, 6> b_i{}, b_j{};
  std::array<double*, 3> blocks_i{p_i.data(), v_i.data(), q_i.data()}, blocks_j{p_j.data(), v_j.data(), q_j.data()};
  Layout::store(x_i, blocks_i.data());
  Eigen::Map<Eigen::Matrix<double, 6, 1>>{b_i.data()} = b_bar;
  // Far from the truth, within the basin: 1.4 m, 0.7 m/s, 0.56 rad, 0.05 on every bias.
  Layout::store(truth.plus((Eigen::Matrix<double, 9, 1>() << 1.0, -0.8, 0.5, 0.5, 0.3, -0.4, 0.3, -0.4, 0.25).finished()),
                blocks_j.data());
  Eigen::Map<Eigen::Matrix<double, 6, 1>>{b_j.data()} = b_bar + Eigen::Matrix<double, 6, 1>::Constant(0.05);

  ceres::Problem problem;
  // motion_factor_cost.hpp's "Minimal use" block (cmake/check_doc_snippets.cmake compares them), with
  // its block pointers as the lambda's parameters.
  const auto addImuFactor = [&](double* p_i, double* v_i, double* q_i, double* p_j, double* v_j, double* q_j, double* b_i,
                                double* b_j) {
    // doc-snippet: include/wolfpack/solver/ceres/motion_factor_cost.hpp
    using Cost = ceres_backend::MotionCostFunction<motion::Imu<double>>;
    motion::MotionFactor<motion::Imu<double>> f(pre.model(), pre.result());
    problem.AddResidualBlock(new Cost(ceres_backend::MotionFactorCost<motion::Imu<double>>(f)), nullptr,
                             p_i, v_i, q_i, p_j, v_j, q_j, b_i, b_j);
    problem.SetManifold(q_i, new ceres_backend::LieManifold<lie::SO3d>);   // and q_j
    // doc-snippet-end
    CHECK(f.valid());
  };
  addImuFactor(p_i.data(), v_i.data(), q_i.data(), p_j.data(), v_j.data(), q_j.data(), b_i.data(), b_j.data());
  problem.SetManifold(q_j.data(), new cb::LieManifold<lie::SO3d>);
  for (double* b : {p_i.data(), v_i.data(), q_i.data(), b_i.data()}) problem.SetParameterBlockConstant(b);

  double initial_cost = 0;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &initial_cost, nullptr, nullptr, nullptr);
  ceres::Solver::Summary summary;
  ceres::Solve(sparseOptions(), &problem, &summary);
  INFO(summary.FullReport());
  REQUIRE(summary.IsSolutionUsable());
  CHECK(summary.linear_solver_type_used == ceres::SPARSE_NORMAL_CHOLESKY);

  const motion::NavState<double> x_j = Layout::make(lie::Map<const lie::R3d>(p_j.data()),
                                                    lie::Map<const lie::R3d>(v_j.data()),
                                                    lie::Map<const lie::SO3d>(q_j.data()));
  const double err_x = x_j.minus(truth).norm();
  const double err_b = (Eigen::Map<const Eigen::Matrix<double, 6, 1>>(b_j.data()) - b_bar).norm();
  std::printf("[solver: IMU solve] initial cost %.3e, final cost %.3e, %d iterations (%d successful), "
              "|x_j - x_i [+] D| = %.2e, |b_j - b_i| = %.2e, %.2f ms (%s)\n",
              initial_cost, summary.final_cost, int(summary.iterations.size()) - 1, summary.num_successful_steps,
              err_x, err_b, 1e3 * summary.total_time_in_seconds,
              ceres::TerminationTypeToString(summary.termination_type));
  CHECK(initial_cost > 1e3);
  CHECK(summary.termination_type == ceres::CONVERGENCE);
  CHECK(err_x < 1e-8);
  CHECK(err_b < 1e-8);
  CHECK(summary.final_cost < 1e-16);
}

namespace {

/// Per-sample wheel increments (Δφ_L, Δφ_R) that make an arc of length s and turn θ per sample
/// under calibration c = (r_L, r_R, b): r_R Δφ_R + r_L Δφ_L = 2s, r_R Δφ_R − r_L Δφ_L = θ b.
Eigen::Vector2d wheelIncrements(double s, double theta, const Eigen::Vector3d& c) {
  return Eigen::Vector2d((2 * s - theta * c(2)) / (2 * c(0)), (2 * s + theta * c(2)) / (2 * c(1)));
}

constexpr int kPoses = 20;
constexpr int kSamplesPerSegment = 100;
constexpr double kDt = 0.01;

struct Segment {
  double s, theta;  // per segment
};

/// A = (1 m, 0.2 rad), B = (0.5 m, 2π/10 − 0.2 rad): ten A∘B pairs turn 2π, so the ring closes.
Segment segment(int k, bool mixed) {
  if (!mixed || k % 2 == 0) return {1.0, 0.2};
  return {0.5, 2 * std::numbers::pi / 10 - 0.2};
}

using Pre = motion::Preintegrator<motion::DiffDrive, double, 128>;

Pre integrateSegment(int k, bool mixed, const Eigen::Vector3d& c_true, const Eigen::Vector3d& c_bar) {
  Pre pre(Fixture<motion::DiffDrive>::model<double>());
  pre.reset(TimeStamp::fromSeconds(k), c_bar);
  const Segment seg = segment(k, mixed);
  const Eigen::Vector2d u = wheelIncrements(seg.s / kSamplesPerSegment, seg.theta / kSamplesPerSegment, c_true);
  for (int n = 1; n <= kSamplesPerSegment; ++n) {
    const motion::Status st = pre.integrate(TimeStamp::fromSeconds(k + n * kDt), u);
    REQUIRE(st == motion::Status::kOk);
  }
  return pre;
}

}  // namespace

TEST_CASE("solver: DiffDrive ring, calibration recovered with the poses fixed to the truth", "[solver][solve]") {
  using Model = motion::DiffDrive<double>;
  using Pose = motion::Pose2<double>;
  const Eigen::Vector3d c_true(0.098, 0.102, 0.52);  // (r_L, r_R, b)
  const Eigen::Vector3d c_guess(0.1, 0.1, 0.5);      // the nominal values: 2 %, 2 % and 4 % off

  // Ground truth: the ring integrated with the true calibration.
  std::vector<Pose> truth(kPoses + 1, Pose::identity());
  for (int k = 0; k < kPoses; ++k) truth[k + 1] = integrateSegment(k, true, c_true, c_true).state(truth[k]);
  const double closure = truth[kPoses].minus(truth[0]).norm();
  CHECK(closure < 1e-12);

  // Blocks: every pose fixed at the truth; c estimated. The last factor closes the ring on pose 0.
  std::vector<std::array<double, 2>> p(kPoses), o(kPoses);
  for (int k = 0; k < kPoses; ++k) {
    std::array<double*, 2> blocks{p[k].data(), o[k].data()};
    cb::StateBlocks<Pose>::store(truth[k], blocks.data());
  }
  std::array<double, 3> c{};
  Eigen::Map<Eigen::Vector3d>{c.data()} = c_guess;
  const cb::LieManifold<lie::SO2d> so2;  // one instance for every orientation block (not owned)

  auto solveRound = [&](const Eigen::Vector3d& c_bar, ceres::Solver::Summary& summary) {
    ceres::Problem::Options po;
    po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    for (int k = 0; k < kPoses; ++k) {
      const Pre pre = integrateSegment(k, true, c_true, c_bar);
      const motion::MotionFactor<Model> factor(pre.model(), pre.result());
      REQUIRE(factor.valid());
      const int j = (k + 1) % kPoses;
      problem.AddResidualBlock(new cb::MotionCostFunction<Model>(cb::MotionFactorCost<Model>(factor)), nullptr,
                               p[k].data(), o[k].data(), p[j].data(), o[j].data(), c.data());
    }
    for (int k = 0; k < kPoses; ++k) {
      problem.SetManifold(o[k].data(), const_cast<cb::LieManifold<lie::SO2d>*>(&so2));
      problem.SetParameterBlockConstant(p[k].data());
      problem.SetParameterBlockConstant(o[k].data());
    }
    ceres::Solve(sparseOptions(), &problem, &summary);
    INFO(summary.FullReport());
    REQUIRE(summary.IsSolutionUsable());
    return Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(c.data()));
  };

  Eigen::Vector3d c_bar = c_guess;
  double first_error = 0, total_ms = 0;
  int rounds = 0, iterations = 0;
  ceres::Solver::Summary summary;
  for (; rounds < 6; ++rounds) {
    summary = ceres::Solver::Summary();
    const Eigen::Vector3d c_hat = solveRound(c_bar, summary);
    iterations += int(summary.iterations.size()) - 1;
    total_ms += 1e3 * summary.total_time_in_seconds;
    std::printf("[solver: DiffDrive ring] round %d: c_bar = (%.6f %.6f %.6f) -> c = (%.12f %.12f %.12f), "
                "|c - c_true| = %.2e, initial cost %.3e, final cost %.3e, %d iterations, %.2f ms\n",
                rounds + 1, c_bar(0), c_bar(1), c_bar(2), c_hat(0), c_hat(1), c_hat(2), (c_hat - c_true).norm(),
                summary.initial_cost, summary.final_cost, int(summary.iterations.size()) - 1,
                1e3 * summary.total_time_in_seconds);
    if (rounds == 0) first_error = (c_hat - c_true).norm();
    const bool settled = (c_hat - c_bar).norm() < 1e-12;
    c_bar = c_hat;  // re-integrate at the estimate, as the processor's updateCalibration would
    if (settled) break;
  }
  std::printf("[solver: DiffDrive ring] %d rounds, %d iterations, %.2f ms in Solve; first-order error after "
              "round 1: %.2e; ring closure %.1e\n",
              rounds + 1, iterations, total_ms, first_error, closure);
  CHECK(first_error < 0.1 * (c_guess - c_true).norm());  // one linearized solve: most of the way
  CHECK((c_bar - c_true).norm() < 1e-10);               // re-integrated: to round-off
  CHECK(summary.final_cost < 1e-18);
  CHECK(rounds < 5);
}

TEST_CASE("solver: DiffDrive calibration is observable only with two wheel-speed ratios", "[solver][solve]") {
  // σ_min/σ_max of the 60×3 stacked J_r_c (the cost functions' calibration Jacobians at c̄).
  const Eigen::Vector3d c_true(0.098, 0.102, 0.52), c_bar(0.1, 0.1, 0.5);
  auto conditioning = [&](bool mixed) {
    Eigen::Matrix<double, 3 * kPoses, 3> J;
    motion::Pose2<double> x = motion::Pose2<double>::identity();
    for (int k = 0; k < kPoses; ++k) {
      const Pre pre = integrateSegment(k, mixed, c_true, c_bar);
      const motion::MotionFactor<motion::DiffDrive<double>> factor(pre.model(), pre.result());
      const cb::MotionCostFunction<motion::DiffDrive<double>> cost{cb::MotionFactorCost<motion::DiffDrive<double>>(factor)};
      const motion::Pose2<double> y = pre.state(x);
      std::array<double, 2> pi{}, oi{}, pj{}, oj{};
      std::array<double*, 2> bi{pi.data(), oi.data()}, bj{pj.data(), oj.data()};
      cb::StateBlocks<motion::Pose2<double>>::store(x, bi.data());
      cb::StateBlocks<motion::Pose2<double>>::store(y, bj.data());
      const std::array<const double*, 5> params{pi.data(), oi.data(), pj.data(), oj.data(), c_bar.data()};
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> J_c;
      std::array<double*, 5> jac{nullptr, nullptr, nullptr, nullptr, J_c.data()};
      Eigen::Vector3d r;
      REQUIRE(cost.Evaluate(params.data(), r.data(), jac.data()));
      J.middleRows<3>(3 * k) = J_c;
      x = y;
    }
    const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix<double, 3 * kPoses, 3>>(J).singularValues();
    return sv(2) / sv(0);
  };
  const double mixed = conditioning(true), single = conditioning(false);
  std::printf("[solver: DiffDrive observability] sigma_min/sigma_max of J_r_c: two ratios %.2e, one ratio %.2e\n",
              mixed, single);
  CHECK(mixed > 1e-3);
  CHECK(single < 1e-8);
}
