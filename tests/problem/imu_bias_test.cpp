// IMU at rest with an absolute pose sensor: the Problem tracks the simulated bias to within the
// uncertainty the solver reports for it.
#include "support/time.hpp"

#include "problem/imu_pose.hpp"

#include <wolfpack/problem/profiler.hpp>
#include <wolfpack/tree/tree_io.hpp>

#include <iostream>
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
