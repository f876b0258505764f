// The motion/ headers' (and the README's motion) "Minimal use" blocks, compiled and run: the text
// between the markers is the documentation's (cmake/check_doc_snippets.cmake compares them), the
// checks after it say what it promises.
#include <wolfpack/factor/motion_factor_blocks.hpp>
#include <wolfpack/motion/detail/fixed_size.hpp>
#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/motion/models/imu_rest.hpp>
#include <wolfpack/motion/models/odom2d.hpp>
#include <wolfpack/motion/models/reported_covariance.hpp>
#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/pose_types.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <utility>
#include <vector>

namespace motion_docs {
using Vector6d = Eigen::Matrix<double, 6, 1>;
const wolfpack::TimeStamp kT0 = wolfpack::TimeStamp::fromSeconds(10.0);
// A level hover with a slow yaw: gravity up on the accelerometer, 0.1 rad/s about z, at 200 Hz.
Vector6d hoverSample() { return (Vector6d() << 0, 0, 9.81, 0, 0, 0.1).finished(); }
wolfpack::TimeStamp sampleTime(int k) { return kT0 + wolfpack::Duration::fromMilliseconds(5 * k); }
}  // namespace motion_docs

using namespace motion_docs;

TEST_CASE("doc snippet: README's motion layer", "[motion][docs]") {
  const wolfpack::TimeStamp t_keyframe = kT0;
  const Vector6d bias = Vector6d::Zero();
  std::vector<std::pair<wolfpack::TimeStamp, Vector6d>> samples;
  for (int k = 1; k <= 20; ++k) samples.emplace_back(sampleTime(k), hoverSample());
  const auto x_keyframe = wolfpack::motion::NavState<double>::identity();
  // doc-snippet: README.md
  #include <wolfpack/motion/models/imu.hpp>
  #include <wolfpack/motion/preintegrator.hpp>
  using namespace wolfpack;
  motion::Preintegrator<motion::Imu, double> pre(motion::Imu<double>(motion::ImuParams<double>{}));
  pre.reset(t_keyframe, bias);                           // bias = (b_a, b_g)
  for (const auto& [t, acc_gyro] : samples)                // (TimeStamp, 6-vector) pairs
    if (pre.integrate(t, acc_gyro) != motion::Status::kOk) { /* NaN, out of order, gap, full */ }
  motion::NavState<double> x_now = pre.state(x_keyframe);  // x_i ⊞ Δ̄
  motion::MotionFactor<motion::Imu<double>> factor(pre.model(), pre.result());
  // doc-snippet-end
  CHECK(pre.size() == 20);
  CHECK(x_now.R.log().isApprox(Eigen::Vector3d(0, 0, 0.1 * 0.1)));  // 0.1 rad/s for 0.1 s
  CHECK(factor.valid());
}

TEST_CASE("doc snippet: motion/preintegrator.hpp, motion_factor.hpp, factor/motion_factor_blocks.hpp", "[motion][docs]") {
  using namespace wolfpack;
  const motion::ImuParams<double> params;
  const TimeStamp t_keyframe = kT0, t_query = sampleTime(50);
  const Vector6d bias = Vector6d::Zero();
  std::vector<std::pair<TimeStamp, Vector6d>> samples;
  for (int k = 1; k <= 100; ++k) samples.emplace_back(sampleTime(k), hoverSample());
  std::vector<motion::Status> refused;
  const auto handle = [&](motion::Status s) { refused.push_back(s); };
  const auto x_keyframe = motion::NavState<double>::identity();
  // doc-snippet: include/wolfpack/motion/preintegrator.hpp
  motion::Preintegrator<motion::Imu, double> pre{motion::Imu<double>(params)};
  pre.reset(t_keyframe, bias);
  for (auto& [t, u] : samples)
    if (auto s = pre.integrate(t, u); s != motion::Status::kOk) handle(s);
  auto x_now = pre.state(x_keyframe);                      // x_keyframe ⊞ Δ̄, at the last sample
  motion::NavState<double> x_t;
  if (pre.state(x_keyframe, t_query, x_t) != motion::Status::kOk) handle(motion::Status::kOutOfRange);
  motion::PreintegratedMotion<motion::Imu<double>> m = pre.result();
  // doc-snippet-end
  CHECK(refused.empty());
  CHECK(x_now.R.log().isApprox(Eigen::Vector3d(0, 0, 0.05)));  // 0.1 rad/s for 0.5 s
  CHECK(x_t.R.log().isApprox(Eigen::Vector3d(0, 0, 0.025)));
  CHECK(x_now.p().norm() < 1e-9);  // gravity compensated: a hover stays put
  CHECK(m.duration() == Approx(0.5));

  const auto x_i = x_keyframe, x_j = x_now;
  const Vector6d b_i = bias, b_j = bias;
  motion::MotionFactor<motion::Imu<double>>::J_res_state J_r_xi, J_r_xj;
  motion::MotionFactor<motion::Imu<double>>::J_res_calib J_r_bi, J_r_bj;
  // doc-snippet: include/wolfpack/motion/motion_factor.hpp
  motion::MotionFactor<motion::Imu<double>> f(pre.model(), pre.result());
  auto r = f.residual(x_i, x_j, b_i, b_j, &J_r_xi, &J_r_xj, &J_r_bi, &J_r_bj);
  // doc-snippet-end
  CHECK(r.norm() < 1e-6);  // x_j is the prediction itself
  CHECK(J_r_xj.allFinite());

  {  // the same f again, in a scope of its own
    // doc-snippet: include/wolfpack/factor/motion_factor_blocks.hpp
    motion::MotionFactor<motion::Imu<double>> f(pre.model(), pre.result());
    MotionFactorBlocks<motion::Imu<double>> factor(f);     // a TangentFactor
    // Ceres: solver/ceres/motion_factor_cost.hpp (MotionCostFunction<Model>)
    // doc-snippet-end
    CHECK(factor.factor().valid());
  }
}

TEST_CASE("doc snippet: motion/models/imu.hpp and odom2d.hpp", "[motion][docs]") {
  using namespace wolfpack;
  const TimeStamp t0 = kT0, t = sampleTime(1);
  const Vector6d bias = Vector6d::Zero(), u = hoverSample();
  // doc-snippet: include/wolfpack/motion/models/imu.hpp
  motion::ImuParams<double> p;               // EuRoC's ADIS16448 noise figures by default
  motion::Preintegrator<motion::Imu, double> pre{motion::Imu<double>(p)};
  pre.reset(t0, bias);
  auto s = pre.integrate(t, u);              // u = (acc, gyro)
  // doc-snippet-end
  CHECK(s == motion::Status::kOk);
  CHECK(pre.last() == t);
  {
    // doc-snippet: include/wolfpack/motion/models/odom2d.hpp
    motion::Preintegrator<motion::Odom2dTwist, double> pre(motion::Odom2dTwist<double>({0.05, 0.05}));
    // doc-snippet-end
    CHECK(pre.size() == 0);
  }
  {
    const TimeStamp t0 = TimeStamp::fromSeconds(1.0), t1 = TimeStamp::fromSeconds(2.0);
    const Eigen::Matrix3d Sigma = Eigen::Vector3d(1e-4, 1e-4, 1e-6).asDiagonal();
    // doc-snippet: include/wolfpack/motion/models/reported_covariance.hpp
    using Model = motion::Odom2dWithCovariance<double>;   // in a Problem: Odom2dCovProcessor
    motion::Preintegrator<motion::Odom2dWithCovariance, double> pre;
    pre.reset(t0);
    motion::Status s = pre.integrate(t1, Model::sample(Eigen::Vector3d(0.5, 0.0, 0.1), Sigma));
    // doc-snippet-end
    CHECK(s == motion::Status::kOk);
    CHECK(pre.covariance().isApprox(Sigma));
  }
}

TEST_CASE("doc snippet: motion/pose_types.hpp and motion/detail/fixed_size.hpp", "[motion][docs]") {
  using namespace wolfpack;
  {
    // doc-snippet: include/wolfpack/motion/pose_types.hpp
    motion::NavState<double> x = motion::NavState<double>::identity();
    Eigen::Matrix<double, 9, 1> tau;         // (τ_p, τ_v, τ_θ)
    tau << 1, 0, 0, 0.5, 0, 0, 0, 0, 0.1;
    auto y = x.plus(tau);                    // y.minus(x) == tau
    // doc-snippet-end
    CHECK(y.minus(x).isApprox(tau));
  }
  using S = double;
  const Eigen::Matrix<S, 9, 9> A = Eigen::Matrix<S, 9, 9>::Random(), B = Eigen::Matrix<S, 9, 9>::Random();
  const Eigen::Matrix<S, 9, 9> Q = A * A.transpose() + Eigen::Matrix<S, 9, 9>::Identity();
  Eigen::Matrix<S, 9, 9> W;
  bool refused = false;
  // doc-snippet: include/wolfpack/motion/detail/fixed_size.hpp
  Eigen::Matrix<S, 9, 9> C = motion::detail::mul(A, B);
  if (!motion::detail::lowerSqrtInformation(Q, W)) { /* Q not positive definite, W zeroed */ }
  // doc-snippet-end
  if (!motion::detail::lowerSqrtInformation(Q, W)) refused = true;
  CHECK_FALSE(refused);
  CHECK(C.isApprox(A * B));
  CHECK((W.transpose() * W).isApprox(Q.inverse(), 1e-9));
}

TEST_CASE("doc snippet: motion/models/imu_rest.hpp", "[motion][docs]") {
  using namespace wolfpack;
  std::vector<std::pair<TimeStamp, Vector6d>> samples;  // 2 s at rest (gyro bias 0.01 on z), then a turn
  for (int k = 0; k < 600; ++k) {
    Vector6d u = hoverSample();
    u(5) = k < 400 ? 0.01 + 0.003 * std::sin(1.3 * k) : 0.3;
    samples.emplace_back(sampleTime(k), u);
  }
  motion::ImuRest<double>::Belief gyro_prior{Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.1)};
  // doc-snippet: include/wolfpack/motion/models/imu_rest.hpp
  motion::ImuRest<double> rest;                    // 0.25 s blocks, a rest of 1 s at least
  for (const auto& [t, u] : samples)                 // u = (acc, gyro), the Imu model's order
    if (rest.add(t, u) != motion::RestState::kCollecting) break;
  if (rest.close() == motion::RestState::kRest)      // close(): the samples may end in the rest
    gyro_prior = rest.updateGyroPrior(gyro_prior);   // {mean, sigma} of b_g, with the rest's
  // doc-snippet-end
  CHECK(rest.state() == motion::RestState::kRest);
  CHECK((rest.end() - rest.begin()).seconds() == Approx(2.0).margin(1e-9));
  CHECK(gyro_prior.mean.z() == Approx(0.01).margin(1e-4));
  CHECK(gyro_prior.sigma.z() < 1e-3);
}
