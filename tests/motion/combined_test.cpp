// The combined form (motion::ImuCombined): the IMU's fused step equals the generic pipeline, the joint
// covariance of (Δ, b_end − b_start) matches a Monte Carlo in which the biases walk inside the buffer,
// split then join equals one buffer, and the combined factor is zero at ground truth, whitens by the
// joint covariance, equals the plain factor when the cross covariance is zero, and has exact Jacobians.
#include "motion/model_fixtures.hpp"
#include "motion/motion_factor_check.hpp"

#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using namespace wolfpack;
using namespace wolfpack::test;

namespace {

using Fx = Fixture<motion::Imu>;
using CombinedPre = motion::Preintegrator<motion::ImuCombined, double, 256>;
using CombinedMotion = motion::PreintegratedMotion<motion::ImuCombined<double>>;
using Plain = motion::Preintegrator<motion::Imu, double, 256>;
using Mat15 = Eigen::Matrix<double, 15, 15>;
constexpr double kT0c = 3.0;

TimeStamp stampC(int k) { return TimeStamp::fromSeconds(kT0c + k * Fx::dt); }

std::vector<Eigen::Matrix<double, 6, 1>> imuSamples(int n, unsigned seed) {
  Rng rng(seed);
  std::vector<Eigen::Matrix<double, 6, 1>> us;
  for (int i = 0; i < n; ++i) us.push_back(Fx::data(rng));
  return us;
}

template <class Pre>
Pre integrateAll(const motion::Imu<double>& model, const std::vector<Eigen::Matrix<double, 6, 1>>& us,
                 const Eigen::Matrix<double, 6, 1>& c) {
  Pre pre(model);
  pre.reset(TimeStamp::fromSeconds(kT0c), c);
  for (std::size_t k = 0; k < us.size(); ++k) REQUIRE(pre.integrate(stampC(int(k + 1)), us[k]) == motion::Status::kOk);
  return pre;
}

/// The fixture's IMU with strong bias walks, so that the drift inside a buffer is a large part of Q_Δ
/// and of the cross covariance.
motion::Imu<double> walkingImu() {
  motion::ImuParams<double> p = Fx::params<double>();
  p.acc_drift = 0.5;
  p.gyro_drift = 0.05;
  return motion::Imu<double>(p);
}

Mat15 jointCovariance(const CombinedMotion& m) {
  Mat15 S;
  S << m.covariance, m.cross_covariance, m.cross_covariance.transpose(), m.calib_covariance;
  return S;
}

}  // namespace

TEST_CASE("motion: imu combined fused step equals the generic pipeline", "[motion][preintegrator][combined]") {
  for (const bool mounted : {true, false}) {
    CAPTURE(mounted);
    motion::ImuParams<double> p = walkingImu().params();
    if (!mounted) p.R_b_s.setIdentity();
    const motion::Imu<double> m(p);
    motion::NavState<double> D_f, D_r;
    Eigen::Matrix<double, 9, 9> Q_f = Eigen::Matrix<double, 9, 9>::Zero(), Q_r = Q_f;
    Eigen::Matrix<double, 9, 6> J_f = Eigen::Matrix<double, 9, 6>::Zero(), J_r = J_f, C_f = J_f, C_r = J_f;
    Eigen::Matrix<double, 6, 6> S_f = Eigen::Matrix<double, 6, 6>::Zero(), S_r = S_f;
    Rng rng(31);
    for (int k = 0; k < 200; ++k) {
      const auto u = Fx::data(rng);
      m.stepCombined(D_f, Q_f, J_f, C_f, S_f, u, Fx::calib(), Fx::dt);
      motion::referenceStep(m, D_r, &Q_r, &J_r, u, Fx::calib(), Fx::dt, &C_r, &S_r);
    }
    m.fusedToRight(D_f, &Q_f, &J_f);
    m.fusedToRight(D_f, nullptr, &C_f);
    CHECK(D_f.minus(D_r).norm() < 1e-12);
    CHECK((Q_f - Q_r).norm() <= 1e-12 * Q_r.norm());
    CHECK((J_f - J_r).norm() <= 1e-12 * J_r.norm());
    CHECK((C_f - C_r).norm() <= 1e-12 * C_r.norm());
    CHECK((S_f - S_r).norm() <= 1e-14 * S_r.norm());
    CHECK((Q_f - Q_f.transpose()).norm() <= 1e-14 * Q_f.norm());
    // The walk adds to Q_Δ what kAll leaves out: not a round-off difference.
    const Plain plain = integrateAll<Plain>(m, imuSamples(200, 31), Fx::calib());
    CHECK((Q_r - plain.covariance()).norm() > 1e-3 * Q_r.norm());
  }
}

TEST_CASE("motion: ImuCombined keeps Imu's delta and bias Jacobian; its Σ_cc is the walk over the buffer",
          "[motion][preintegrator][combined]") {
  const auto model = Fx::model<double>();
  const auto us = imuSamples(150, 41);
  const CombinedPre comb = integrateAll<CombinedPre>(model, us, Fx::calib());
  const Plain plain = integrateAll<Plain>(model, us, Fx::calib());
  CHECK(comb.delta().minus(plain.delta()).norm() == 0.0);  // the same arithmetic, bit for bit
  CHECK((comb.jacobianCalib() - plain.jacobianCalib()).norm() == 0.0);
  const auto r = comb.result();
  static_assert(motion::IsCombined<CombinedPre::Model> && !motion::IsCombined<Plain::Model>);
  static_assert(sizeof(motion::PreintegratedMotion<motion::Imu<double>>) <  sizeof(CombinedMotion));  // plain pays nothing
  CHECK((r.calib_covariance - model.calibDriftCovariance(r.duration())).norm() <=
        1e-12 * r.calib_covariance.norm());
  // Positive definite as a whole, or the factor could not whiten by it.
  CHECK(Eigen::LLT<Mat15>(jointCovariance(r)).info() == Eigen::Success);
}

TEST_CASE("motion: combined covariance matches a Monte Carlo in which the biases walk",
          "[motion][preintegrator][combined]") {
  const motion::Imu<double> model = walkingImu();
  const motion::ImuParams<double>& p = model.params();
  constexpr int kSamples = 100, kRuns = 2000;
  const auto us = imuSamples(kSamples, 21);
  const CombinedPre pre = integrateAll<CombinedPre>(model, us, Fx::calib());
  const Mat15 S = jointCovariance(pre.result());

  // Each run: u_k + n_k read with the true bias b_k = c̄ + walk (b_0 = c̄), integrated at c̄, so the
  // sample fed is u_k + n_k − (b_k − c̄); the walk steps after each sample.
  const double sa = p.acc_noise / std::sqrt(Fx::dt), sg = p.gyro_noise / std::sqrt(Fx::dt);
  const double wa = p.acc_drift * std::sqrt(Fx::dt), wg = p.gyro_drift * std::sqrt(Fx::dt);
  Rng rng(77);
  std::normal_distribution<double> N01;
  Mat15 C = Mat15::Zero();
  for (int run = 0; run < kRuns; ++run) {
    motion::Preintegrator<motion::Imu, double, 256, motion::Track::kDelta> noisy(model);
    noisy.reset(TimeStamp::fromSeconds(kT0c), Fx::calib());
    Eigen::Matrix<double, 6, 1> walk = Eigen::Matrix<double, 6, 1>::Zero();
    for (int k = 0; k < kSamples; ++k) {
      Eigen::Matrix<double, 6, 1> u = us[k] - walk;
      for (int i = 0; i < 6; ++i) u[i] += (i < 3 ? sa : sg) * N01(rng);
      REQUIRE(noisy.integrate(stampC(k + 1), u) == motion::Status::kOk);
      for (int i = 0; i < 6; ++i) walk[i] += (i < 3 ? wa : wg) * N01(rng);
    }
    Eigen::Matrix<double, 15, 1> e;
    e << noisy.delta().minus(pre.delta()), walk;
    C += e * e.transpose() / kRuns;
  }
  // 2000 runs: a variance to ±3.2 % (1σ), a correlation to ±(1 − ρ²)/√2000 ≤ 0.022 — 10 % and 0.1
  // are more than three sigmas.
  for (int i = 0; i < 15; ++i) {
    CAPTURE(i, C(i, i), S(i, i));
    CHECK(std::abs(C(i, i) / S(i, i) - 1.0) < 0.10);
  }
  int strong = 0;
  for (int i = 0; i < 9; ++i)
    for (int j = 9; j < 15; ++j) {
      const double rho = S(i, j) / std::sqrt(S(i, i) * S(j, j)), rho_mc = C(i, j) / std::sqrt(C(i, i) * C(j, j));
      CAPTURE(i, j, rho, rho_mc);
      CHECK(std::abs(rho - rho_mc) < 0.1);
      strong += std::abs(rho) > 0.3;
    }
  CHECK(strong >= 6);  // the cross block is not nearly zero: the check above had something to find
}

TEST_CASE("motion: combined split then join equals the unsplit buffer", "[motion][preintegrator][combined]") {
  const auto model = walkingImu();
  const auto us = imuSamples(120, 8);
  const CombinedPre whole = integrateAll<CombinedPre>(model, us, Fx::calib());
  CombinedPre second = whole, first;
  REQUIRE(second.split(stampC(50), first) == motion::Status::kOk);
  CombinedMotion joined;
  REQUIRE(motion::join(first.model(), first.result(), second.result(), joined) == motion::Status::kOk);
  const auto w = whole.result();
  CHECK(joined.delta.minus(w.delta).norm() < 1e-12);
  CHECK((joined.covariance - w.covariance).norm() <= 1e-10 * w.covariance.norm());
  CHECK((joined.cross_covariance - w.cross_covariance).norm() <= 1e-10 * w.cross_covariance.norm());
  CHECK((joined.calib_covariance - w.calib_covariance).norm() <= 1e-12 * w.calib_covariance.norm());
  CHECK((joined.J_delta_calib - w.J_delta_calib).norm() <= 1e-10 * w.J_delta_calib.norm());
}

TEST_CASE("motion: combined imu factor whitens by the joint covariance, Jacobians exact", "[motion][factor][combined]") {
  using Model = motion::ImuCombined<double>;
  using Factor = motion::MotionFactor<Model>;
  const Model model = walkingImu();
  const CombinedPre pre = integrateAll<CombinedPre>(model, imuSamples(150, 17), Fx::calib());
  const auto motion = pre.result();
  const Factor factor(model, motion);
  REQUIRE(factor.valid());

  Rng rng(5);
  const auto x_i = Model::State::identity().plus(uniform<Model::State::Tangent>(rng, -1, 1));
  const auto c_i = Fx::calib();
  const auto x_j = pre.state(x_i);
  CHECK(factor.residual(x_i, x_j, c_i, c_i).norm() < 1e-8);  // ground truth

  // Off it: rᵀr is the Mahalanobis norm of (e, c_j − c_i) under the 15×15 covariance.
  const auto x_j_off = x_j.plus(uniform<Model::State::Tangent>(rng, -0.05, 0.05));
  const Model::Calib c_j = c_i + Model::Calib::Constant(0.003);
  const Model::Calib c_i_off = c_i - Model::Calib::Constant(0.0015);
  const Eigen::Matrix<double, 15, 1> r = factor.residual(x_i, x_j_off, c_i_off, c_j);
  Eigen::Matrix<double, 15, 1> e;
  e << motion.corrected(c_i_off).minus(model.between(x_i, x_j_off, motion.duration())), c_j - c_i_off;
  const double mahalanobis = e.dot(Eigen::LLT<Mat15>(jointCovariance(motion)).solve(e));
  CHECK(r.squaredNorm() == Approx(mahalanobis).epsilon(1e-9));
  // Plain and combined disagree here (the cross terms matter), they agree on the delta rows.
  const motion::MotionFactor<motion::Imu<double>> plain(model, integrateAll<Plain>(model, imuSamples(150, 17), Fx::calib()).result());
  const auto r_plain = plain.residual(x_i, x_j_off, c_i_off, c_j);
  CHECK((r.head<9>() - r_plain.head<9>()).norm() > 1e-3 * r.norm());  // Q_Δ differs too

  checkMotionFactorJacobians(factor, [&](auto tag) {
    using T = typename decltype(tag)::type;
    return factor.cast(motion::ImuCombined<T>(motion::Imu<T>(model.params().template cast<T>())));
  }, x_i, x_j_off, c_i_off, c_j);
}

TEST_CASE("motion: a combined motion without cross covariance whitens as the plain factor", "[motion][factor][combined]") {
  using Model = motion::Imu<double>;
  using Factor = motion::MotionFactor<Model>;
  const Model model = Fx::model<double>();
  const auto m = integrateAll<Plain>(model, imuSamples(100, 3), Fx::calib()).result();
  const Factor plain(model, m);
  // The same motion in the combined form (cast: C = 0), with Σ_cc the walk over T.
  CombinedMotion mc = m.cast<motion::ImuCombined<double>>();
  mc.calib_covariance = model.calibDriftCovariance(m.duration());
  REQUIRE(mc.cross_covariance.isZero(0));
  const motion::MotionFactor<motion::ImuCombined<double>> comb(model, mc);
  Rng rng(9);
  const auto x_i = Model::State::identity().plus(uniform<Model::State::Tangent>(rng, -1, 1));
  const auto x_j = x_i.plus(uniform<Model::State::Tangent>(rng, -1, 1));
  const Model::Calib c_i = Fx::calib(), c_j = c_i + Model::Calib::Constant(0.01);
  Factor::J_res_state A_i, A_j, B_i, B_j;  // the combined factor's are the same types
  Factor::J_res_calib A_ci, A_cj, B_ci, B_cj;
  const auto r_a = plain.residual(x_i, x_j, c_i, c_j, &A_i, &A_j, &A_ci, &A_cj);
  const auto r_b = comb.residual(x_i, x_j, c_i, c_j, &B_i, &B_j, &B_ci, &B_cj);
  CHECK((r_a - r_b).norm() <= 1e-12 * r_a.norm());
  CHECK((A_i - B_i).norm() <= 1e-12 * A_i.norm());
  CHECK((A_j - B_j).norm() <= 1e-12 * A_j.norm());
  CHECK((A_ci - B_ci).norm() <= 1e-12 * A_ci.norm());
  CHECK((A_cj - B_cj).norm() <= 1e-12 * A_cj.norm());
}
