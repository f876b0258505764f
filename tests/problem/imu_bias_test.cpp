// IMU at rest with an absolute pose sensor: the Problem tracks the simulated bias to within the
// uncertainty the solver reports for it.
#include "support/time.hpp"

#include "problem/imu_pose.hpp"

#include <wolfpack/problem/profiler.hpp>
#include <wolfpack/tree/tree_io.hpp>

#include <iostream>
#include <set>
#include <utility>
#include <vector>
#include <sstream>

namespace wolfpack::test {
namespace {
using E = imupose::Estimator<>;

}  // namespace

TEST_CASE("problem: IMU at rest + absolute pose tracks a known bias to within its reported sigma") {
  imupose::AtRest imu;
  E est(imupose::params<E>(0.5));
  PoseMeasurement<Space3d> fix;  // the truth: at the origin, level
  fix.covariance.diagonal() << 0.01 * 0.01, 0.01 * 0.01, 0.01 * 0.01, 0.002 * 0.002, 0.002 * 0.002, 0.002 * 0.002;
  const int n = static_cast<int>(30.0 * imu.rate);
  REQUIRE(est.process<"imu">(at(0.0), imu.sample()) == motion::Status::kOk);
  for (int k = 1; k <= n; ++k) {
    const TimeStamp t = TimeStamp::fromNanoseconds(std::int64_t{k} * 5'000'000);
    REQUIRE(est.process<"imu">(t, imu.sample()) == motion::Status::kOk);
    if (k % 20 == 0) REQUIRE(est.process<"pose">(t, fix) == motion::Status::kOk);  // 10 Hz
  }
  REQUIRE(est.tree().check().ok());
  CHECK(est.tree().numFrames() == 61);
  // Every keyframe but the first (t = 0; the first fix comes at 0.1 s) has its fix; the fixes
  // between keyframes found none within tolerance and were dropped as late.
  CHECK(est.tree().factors<AbsolutePose<Space3d>>().size() == 60);
  CHECK(est.processorOf<"pose">().stats().late >= 240 - 16);
  const SolveReport r = est.solve();
  INFO(r.brief);
  REQUIRE(r.solved);

  // The bias block of the newest keyframe's IMU capture, and its marginal covariance.
  const auto last = est.tree().lastFrame();
  tree::NodeRef cap;
  est.tree().captures<0>().forEach([&](auto h, const auto& c) {
    if (c.frame == last && c.blocks.template active<key::ImuBias>()) cap = E::TreeT::ref(h);
  });
  REQUIRE_FALSE(cap.null());
  const auto& bias = est.tree().capture(cap.as<E::TreeT::CaptureT<0>>())->blocks.state.get<key::ImuBias>();
  Eigen::MatrixXd P;
  REQUIRE(est.backend().covariance(est.tree(), cap, 0, P));
  const Eigen::Matrix<double, 6, 1> err = bias.coeffs() - imu.bias;
  const Eigen::Matrix<double, 6, 1> sigma = P.diagonal().cwiseSqrt();
  INFO("bias error " << err.transpose() << "\nsigma      " << sigma.transpose());
  for (int i = 0; i < 6; ++i) CHECK(std::abs(err[i]) < 3.0 * sigma[i]);
  // And the uncertainty is informative: well below the bias itself on every axis.
  CHECK((sigma.head<3>().array() < 0.01).all());   // m/s²; the acc bias is 0.02–0.05
  CHECK((sigma.tail<3>().array() < 3e-4).all());   // rad/s; the gyro bias is 0.001–0.003

  // state(t) at sensor rate after the solve: at rest, at the origin.
  const TimeStamp t1 = TimeStamp::fromNanoseconds(std::int64_t{n + 1} * 5'000'000);
  REQUIRE(est.process<"imu">(t1, imu.sample()) == motion::Status::kOk);
  motion::NavState<double> x;
  REQUIRE(est.state(t1, x));
  CHECK(x.p().norm() < 0.05);
  CHECK(x.v().norm() < 0.05);
}

// Issue 11: DualRateWindow deleted both IMU factors around a thinned keyframe; they are joined now.
// Solving every second moves the bias estimate, so consecutive buffers were integrated with
// different guesses c̄ and the join first moves the second one to the first's c̄ (to first order).
// The IMU processor is the combined one (motion::ImuCombined, issue 13): its factors and their joins
// carry the 15×15 covariance of (Δ, b_j − b_i) through the Problem. (The plain processor's join is
// the same tree-manager code, tested with odometry in problem_test.cpp.)
TEST_CASE("problem: a dual-rate window joins the IMU factors around a thinned keyframe") {
  using DualRate = imupose::Estimator<DualRateWindow, ImuCombinedProcessor>;
  static_assert(motion::IsCombined<ImuCombinedProcessor::Model>);
  imupose::AtRest imu;
  auto p = imupose::params<DualRate>(0.5);
  p.manager.window = 12;
  p.manager.recent = 4;
  p.manager.rate = 2;
  DualRate est(p);
  const PoseMeasurement<Space3d> fix = imupose::fixAtOrigin();
  const int n = static_cast<int>(20.0 * imu.rate);
  REQUIRE(est.process<"imu">(imu.stamp(0), imu.sample()) == motion::Status::kOk);
  std::size_t calib_moves = 0;
  for (int k = 1; k <= n; ++k) {
    REQUIRE(est.process<"imu">(imu.stamp(k), imu.sample()) == motion::Status::kOk);
    // Fixes only on the dense part's first second, then every 2 s: the sparse part needs motion.
    if (k % 400 == 0 || k <= 200) {
      if (k % 20 == 0) REQUIRE(est.process<"pose">(imu.stamp(k), fix) == motion::Status::kOk);
    }
    if (k % 200 == 0) REQUIRE(est.solve().solved);
  }
  REQUIRE(est.tree().check().ok());
  CHECK(est.tree().numFrames() == 12);
  using Motion = ImuCombinedProcessor::Factor;
  CHECK(est.manager().joined_total > 0);
  CHECK(est.manager().unjoined_total == 0);
  CHECK(est.tree().factors<Motion>().size() == 11);
  // Consecutive keyframes are linked by one IMU factor each, and its c̄ is the one the buffer at
  // the older end was integrated with; the joined ones span 1 s (two 0.5-s buffers) or more.
  std::vector<double> stamps;
  for (const auto& [ns, h] : est.tree().trajectory()) stamps.push_back(est.tree().frame(h)->t.seconds());
  std::set<std::pair<double, double>> linked;
  Eigen::Matrix<double, 6, 1> first_calib = Eigen::Matrix<double, 6, 1>::Constant(1e9);
  const motion::NavState<double> at_rest = motion::NavState<double>::identity();
  est.tree().factors<Motion>().forEach([&](auto, const auto& f) {
    const auto& m = f.factor.factor().motion();
    linked.emplace(m.t_origin.seconds(), m.t_end.seconds());
    if (m.calib != first_calib) ++calib_moves, first_calib = m.calib;
    // At the truth (at rest, the true bias at both ends) each factor, joined or not, is a draw of
    // its own noise: with a constant bias its whitened squared residual is at most a χ²(9) draw
    // (the joint covariance expects a walk the simulation does not make), below the 99.9 % quantile
    // 27.9. A join that lost a covariance term or kept the wrong c̄ fails this.
    const double chi2 = f.factor.factor().residual(at_rest, at_rest, imu.bias, imu.bias).squaredNorm();
    INFO("factor " << m.t_origin.seconds() << " → " << m.t_end.seconds() << " s: χ² " << chi2);
    CHECK(chi2 < 27.9);
  });
  for (std::size_t i = 1; i < stamps.size(); ++i) CHECK(linked.count({stamps[i - 1], stamps[i]}) == 1);
  CHECK(stamps[1] - stamps[0] > 0.9);
  CHECK(calib_moves > 1);  // the factors hold different c̄: the solves moved the guess
  const SolveReport r = est.solve();
  INFO(r.brief);
  REQUIRE(r.solved);
  // At rest: the whole window, sparse part included, stays at the origin.
  for (const auto& [ns, h] : est.tree().trajectory()) {
    const auto& f = *est.tree().frame(h);
    INFO("t " << f.t.seconds());
    CHECK(f.blocks.state.get<key::P>().coeffs().norm() < 0.05);
    CHECK(f.blocks.state.get<key::V>().coeffs().norm() < 0.05);
  }
}

// plugins/imu's "Minimal use" block (cmake/check_doc_snippets.cmake compares them), on this file's Problem.
TEST_CASE("doc snippet: plugins/imu/imu.hpp", "[docs]") {
  E est(imupose::params<E>());
  imupose::AtRest imu;
  const imupose::Vector6d first = imu.sample();
  const Eigen::Vector3d acc = first.head<3>(), gyro = first.tail<3>();
  const TimeStamp t = TimeStamp::fromSeconds(1.0);
  // doc-snippet: plugins/imu/include/wolfpack/plugins/imu/imu.hpp
  using Imu = Sensor<"imu", ImuSensor, ImuProcessor>;
  est.process<"imu">(t, (Eigen::Matrix<double, 6, 1>() << acc, gyro).finished());
  // doc-snippet-end
  static_assert(std::is_same_v<E, Problem<Space3d, Imu, Sensor<"pose", AbsoluteSensor, AbsolutePoseProcessor<Space3d>>, KeepAll, CeresBackend>>);
  CHECK(est.processorOf<"imu">().stats().processed == 1);
  CHECK(est.tree().numFrames() == 1);  // the first datum makes the first keyframe
}

// problem/profiler.hpp's block, on the same Problem.
TEST_CASE("doc snippet: problem/profiler.hpp", "[docs]") {
  E est(imupose::params<E>());
  imupose::AtRest rest;
  const TimeStamp t = TimeStamp::fromSeconds(1.0);
  const imupose::Vector6d u = rest.sample();
  std::ostringstream captured;
  std::streambuf* const original = std::cout.rdbuf(captured.rdbuf());
  // doc-snippet: include/wolfpack/problem/profiler.hpp
  Profiler prof(10000);                               // durations stored per section
  const Profiler::Section imu = prof.add("imu");      // at set-up: allocates
  { ScopedTimer timer(prof, imu); est.process<"imu">(t, u); }   // per sample: no allocation
  prof.print(std::cout);
  // doc-snippet-end
  std::cout.rdbuf(original);
  CHECK(captured.str().find("imu") != std::string::npos);
  CHECK(est.processorOf<"imu">().stats().processed == 1);
}

}  // namespace wolfpack::test
