// The generic pre-integrator: fused step = reference pipeline, J_Δ_c = derivative of whole
// re-integrations, Q_Δ = Monte-Carlo covariance, split/join, state queries, re-integration, and the
// refusal of bad input (state left exactly as it was).
#include "motion/model_fixtures.hpp"
#include "support/jacobian_check.hpp"

#include <wolfpack/motion/preintegrator.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

using namespace wolfpack;
using namespace wolfpack::test;

namespace {


constexpr std::int64_t kT0 = 1'000'000'000;  // origin: 1 s

template <class Fx, class Data>
std::vector<Data> samples(int n, unsigned seed) {
  Rng rng(seed);
  std::vector<Data> us;
  for (int i = 0; i < n; ++i) us.push_back(Fx::data(rng));
  return us;
}

inline TimeStamp stampOf(int k, double dt) {  // sample k (1-based) of a stream at dt
  return TimeStamp::fromNanoseconds(kT0 + std::llround(k * dt * 1e9));
}

template <class Pre, class Fx>
Pre integrated(const std::vector<typename Pre::Data>& us, const typename Pre::Calib& c) {
  Pre pre(Fx::template model<double>());
  pre.reset(TimeStamp::fromNanoseconds(kT0), c);
  for (std::size_t k = 0; k < us.size(); ++k) REQUIRE(pre.integrate(stampOf(int(k + 1), Fx::dt), us[k]) == motion::Status::kOk);
  return pre;
}

template <class Pre>
void requireSame(const Pre& a, const Pre& b) {
  CHECK(a.size() == b.size());
  CHECK(a.origin() == b.origin());
  CHECK(a.last() == b.last());
  CHECK(a.delta().minus(b.delta()).norm() == 0.0);
  CHECK((a.covariance() - b.covariance()).norm() == 0.0);
  CHECK((a.jacobianCalib() - b.jacobianCalib()).norm() == 0.0);
}

}  // namespace

TEST_CASE("motion: imu fused step equals the paper's generic pipeline", "[motion][preintegrator]") {
  using Fx = Fixture<motion::Imu>;
  const auto m = Fx::model<double>();
  motion::NavState<double> D_f, D_r;
  Eigen::Matrix<double, 9, 9> Q_f = Eigen::Matrix<double, 9, 9>::Zero(), Q_r = Q_f;
  Eigen::Matrix<double, 9, 6> J_f = Eigen::Matrix<double, 9, 6>::Zero(), J_r = J_f;
  Rng rng(11);
  for (int k = 0; k < 400; ++k) {
    const auto u = Fx::data(rng);
    m.step(D_f, &Q_f, &J_f, u, Fx::calib(), Fx::dt);
    motion::referenceStep(m, D_r, &Q_r, &J_r, u, Fx::calib(), Fx::dt);
  }
  // The fused step keeps the rotation rows in the delta's start frame: map them back first.
  m.fusedToRight(D_f, &Q_f, &J_f);
  CHECK(D_f.minus(D_r).norm() < 1e-12);
  CHECK((Q_f - Q_r).norm() <= 1e-12 * Q_r.norm());
  CHECK((J_f - J_r).norm() <= 1e-12 * J_r.norm());
  // Off-diagonal blocks are mirrored exactly; the diagonal blocks are symmetric to round-off.
  CHECK((Q_f.block<6, 3>(0, 6).transpose() - Q_f.block<3, 6>(6, 0)).norm() == 0.0);
  CHECK((Q_f - Q_f.transpose()).norm() <= 1e-14 * Q_f.norm());

  // Without a mounting rotation the fused step takes its other branch: still the same result.
  motion::ImuParams<double> p = Fx::params<double>();
  p.R_b_s.setIdentity();
  const motion::Imu<double> m0(p);
  motion::NavState<double> E_f, E_r;
  Eigen::Matrix<double, 9, 9> P_f = Eigen::Matrix<double, 9, 9>::Zero(), P_r = P_f;
  Eigen::Matrix<double, 9, 6> K_f = Eigen::Matrix<double, 9, 6>::Zero(), K_r = K_f;
  for (int k = 0; k < 100; ++k) {
    const auto u = Fx::data(rng);
    m0.step(E_f, &P_f, &K_f, u, Fx::calib(), Fx::dt);
    motion::referenceStep(m0, E_r, &P_r, &K_r, u, Fx::calib(), Fx::dt);
  }
  m0.fusedToRight(E_f, &P_f, &K_f);
  CHECK(E_f.minus(E_r).norm() < 1e-12);
  CHECK((P_f - P_r).norm() <= 1e-12 * P_r.norm());
  CHECK((K_f - K_r).norm() <= 1e-12 * K_r.norm());
}

TEST_CASE("motion: imu fused between Jacobians equal the dense products", "[motion][preintegrator]") {
  // The motion factor uses Imu::betweenJacobiansTimes for G·J_i and G·J_j; it must equal between()'s
  // dense Jacobians multiplied out, for any G (not only the factor's lower-triangular ones).
  using Fx = Fixture<motion::Imu>;
  const auto m = Fx::model<double>();
  Rng rng(13);
  for (int k = 0; k < 20; ++k) {
    const auto x_i = motion::NavState<double>::identity().plus(uniform<Eigen::Matrix<double, 9, 1>>(rng, -2, 2));
    const auto x_j = x_i.plus(uniform<Eigen::Matrix<double, 9, 1>>(rng, -1, 1));
    Eigen::Matrix<double, 9, 9> G;
    for (int c = 0; c < 9; ++c) G.col(c) = uniform<Eigen::Matrix<double, 9, 1>>(rng, -1, 1);
    Eigen::Matrix<double, 9, 9> J_i, J_j, GJ_i, GJ_j;
    const auto D = m.between(x_i, x_j, 0.7, &J_i, &J_j);
    m.betweenJacobiansTimes(x_i, x_j, 0.7, D, G, &GJ_i, &GJ_j);
    CHECK((GJ_i - G * J_i).norm() <= 1e-13 * (G * J_i).norm());
    CHECK((GJ_j - G * J_j).norm() <= 1e-13 * (G * J_j).norm());
  }
}

TEMPLATE_LIST_TEST_CASE("motion: J_delta_calib is the derivative of whole re-integrations", "[motion][preintegrator]",
                        AllModels) {
  using Fx = typename TestType::Fx;
  using Pre = typename TestType::template Pre<>;
  if constexpr (Pre::Model::kCalibDim > 0) {
    const auto us = samples<Fx, typename Pre::Data>(200, 5);
    const auto pre = integrated<Pre, Fx>(us, Fx::calib());
    // Central differences over c̄ ± ε of complete re-integrations.
    checkJacobian(pre.jacobianCalib(), [&](const Eigen::Matrix<double, Pre::Model::kCalibDim, 1>& c) {
      return integrated<Pre, Fx>(us, c).delta();
    }, Fx::calib(), {1e-6, 1e-6});
    // And the first-order correction Δ(c) tracks a re-integration to O(|c − c̄|²).
    const auto dc = decltype(Fx::calib())::Constant(1e-3);
    const auto D_true = integrated<Pre, Fx>(us, Fx::calib() + dc).delta();
    const double err_corrected = pre.correctedDelta(Fx::calib() + dc).minus(D_true).norm();
    const double err_plain = pre.delta().minus(D_true).norm();
    CHECK(err_corrected < 1e-2 * err_plain);
  } else {
    SUCCEED("no calibration in this model");
  }
}

TEMPLATE_LIST_TEST_CASE("motion: Track::kDeltaCalib keeps kAll's delta and calibration Jacobian, no covariance",
                        "[motion][preintegrator]", AllModels) {
  using Fx = typename TestType::Fx;
  using Pre = typename TestType::template Pre<128>;
  using PreDeltaCalib = typename TestType::template Pre<128, motion::Track::kDeltaCalib>;
  const auto us = samples<Fx, typename Pre::Data>(100, 23);
  const auto all = integrated<Pre, Fx>(us, Fx::calib());
  const auto dc = integrated<PreDeltaCalib, Fx>(us, Fx::calib());
  CHECK(dc.delta().minus(all.delta()).norm() == 0.0);            // the same arithmetic, bit for bit
  CHECK((dc.jacobianCalib() - all.jacobianCalib()).norm() == 0.0);
  CHECK(dc.covariance().isZero(0.0));
}

TEMPLATE_LIST_TEST_CASE("motion: propagated covariance matches a Monte Carlo of noisy integrations", "[motion][preintegrator]",
                        AllModels) {
  using Fx = typename TestType::Fx;
  using Pre = typename TestType::template Pre<128>;
  using PreDelta = typename TestType::template Pre<128, motion::Track::kDelta>;
  constexpr int kSamples = 100, kRuns = 2000;
  const auto us = samples<Fx, typename Pre::Data>(kSamples, 21);
  const auto pre = integrated<Pre, Fx>(us, Fx::calib());
  const auto model = Fx::template model<double>();

  constexpr int n = Pre::Model::kDeltaDim;
  Eigen::Matrix<double, n, n> C = Eigen::Matrix<double, n, n>::Zero();
  // A square root of each sample's Q (symmetric: Q may be singular, e.g. a reported covariance's
  // entries are not noisy).
  using DataCov = typename motion::ModelTypes<typename Pre::Model>::DataCov;
  std::vector<DataCov> sqrtQ;
  for (int k = 0; k < kSamples; ++k) {
    const Eigen::SelfAdjointEigenSolver<DataCov> es(model.dataCovariance(us[k], Fx::dt));
    sqrtQ.push_back(es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal());
  }
  Rng rng(99);
  std::normal_distribution<double> N01;
  for (int run = 0; run < kRuns; ++run) {
    PreDelta noisy(model);
    noisy.reset(TimeStamp::fromNanoseconds(kT0), Fx::calib());
    for (int k = 0; k < kSamples; ++k) {
      typename Pre::Data w;
      for (int i = 0; i < w.size(); ++i) w[i] = N01(rng);
      REQUIRE(noisy.integrate(stampOf(k + 1, Fx::dt), typename Pre::Data(us[k] + sqrtQ[k] * w)) == motion::Status::kOk);
    }
    const Eigen::Matrix<double, n, 1> e = noisy.delta().minus(pre.delta());
    C += e * e.transpose() / kRuns;
  }
  // 2000 runs estimate a variance to ±3.2% (1σ); 10% is three sigmas.
  for (int i = 0; i < n; ++i) {
    CAPTURE(Fx::kName, i, C(i, i), pre.covariance()(i, i));
    CHECK(std::abs(C(i, i) / pre.covariance()(i, i) - 1.0) < 0.10);
  }
}

TEMPLATE_LIST_TEST_CASE("motion: split then join equals the unsplit buffer", "[motion][preintegrator]", AllModels) {
  using Fx = typename TestType::Fx;
  using Pre = typename TestType::template Pre<>;
  const auto model = Fx::template model<double>();
  const auto us = samples<Fx, typename Pre::Data>(120, 8);
  const auto whole = integrated<Pre, Fx>(us, Fx::calib());

  SECTION("at a sample stamp: exact") {
    Pre second = whole, first;
    const TimeStamp t_s = stampOf(50, Fx::dt);
    REQUIRE(second.split(t_s, first) == motion::Status::kOk);
    CHECK(first.origin() == whole.origin());
    CHECK(first.last() == t_s);
    CHECK(first.size() == 50);
    CHECK(second.origin() == t_s);
    CHECK(second.last() == whole.last());
    CHECK(second.size() == 70);
    // The first half is exactly a fresh integration of the first 50 samples.
    requireSame(first, integrated<Pre, Fx>(std::vector(us.begin(), us.begin() + 50), Fx::calib()));
    motion::PreintegratedMotion<typename Pre::Model> joined;
    REQUIRE(motion::join(model, first.result(), second.result(), joined) == motion::Status::kOk);
    CHECK(joined.delta.minus(whole.delta()).norm() < 1e-12);
    CHECK((joined.covariance - whole.covariance()).norm() <= 1e-10 * whole.covariance().norm());
    CHECK((joined.J_delta_calib - whole.jacobianCalib()).norm() <= 1e-10 * (1 + whole.jacobianCalib().norm()));
    // The state at a buffered time of the second half: x ⊞ Δ_first ⊞ Δ_second(t) = x ⊞ Δ_whole(t).
    const auto x0 = Pre::State::identity().plus(Pre::State::Tangent::Constant(0.3));
    typename Pre::State x_a, x_b;
    const TimeStamp t_q = stampOf(90, Fx::dt);
    REQUIRE(whole.state(x0, t_q, x_a) == motion::Status::kOk);
    REQUIRE(second.state(first.state(x0), t_q, x_b) == motion::Status::kOk);
    CHECK(x_a.minus(x_b).norm() < 1e-10);
  }

  SECTION("inside a sample interval: the interval is divided at t_s") {
    Pre second = whole, first;
    const TimeStamp t_s = TimeStamp::fromNanoseconds((stampOf(30, Fx::dt).ns() + stampOf(31, Fx::dt).ns()) / 2);
    REQUIRE(second.split(t_s, first) == motion::Status::kOk);
    CHECK(first.last() == t_s);
    CHECK(first.size() == 31);
    CHECK(second.origin() == t_s);
    CHECK(second.size() == 90);
    motion::PreintegratedMotion<typename Pre::Model> joined;
    REQUIRE(motion::join(model, first.result(), second.result(), joined) == motion::Status::kOk);
    // Increments are shared at constant twist, so their two parts compose back exactly; a rate held
    // over two parts is integrated in two steps, which differs from one step by O(|ω| dt · |a| dt²).
    const double size = whole.delta().minus(Pre::Delta::identity()).norm();
    CHECK(joined.delta.minus(whole.delta()).norm() < 1e-4 * size);
  }

  SECTION("refused splits change nothing") {
    Pre p = whole, first;
    CHECK(p.split(whole.origin(), first) == motion::Status::kOutOfRange);
    CHECK(p.split(whole.last() + Duration::fromNanoseconds(1), first) == motion::Status::kOutOfRange);
    CHECK(p.split(stampOf(10, Fx::dt), p) == motion::Status::kOutOfRange);
    requireSame(p, whole);
  }
}

TEMPLATE_LIST_TEST_CASE("motion: state queries at buffered times", "[motion][preintegrator]", AllModels) {
  using Fx = typename TestType::Fx;
  using Pre = typename TestType::template Pre<>;
  const auto us = samples<Fx, typename Pre::Data>(40, 4);
  const auto pre = integrated<Pre, Fx>(us, Fx::calib());
  const auto x0 = Pre::State::identity().plus(Pre::State::Tangent::Constant(-0.2));
  typename Pre::State x;
  // At the last sample: the same as the one-call high-rate query.
  REQUIRE(pre.state(x0, pre.last(), x) == motion::Status::kOk);
  CHECK(x.minus(pre.state(x0)).norm() == 0.0);
  // At a stamp between samples 20 and 21: the state at sample 20 (last at or before t).
  const auto part = integrated<Pre, Fx>(std::vector(us.begin(), us.begin() + 20), Fx::calib());
  REQUIRE(pre.state(x0, stampOf(20, Fx::dt) + Duration::fromNanoseconds(1000), x) == motion::Status::kOk);
  CHECK(x.minus(part.state(x0)).norm() < 1e-14);
  // At the origin: x0 itself.
  REQUIRE(pre.state(x0, pre.origin(), x) == motion::Status::kOk);
  CHECK(x.minus(x0).norm() < 1e-15);
  // Outside: refused.
  CHECK(pre.state(x0, pre.last() + Duration::fromNanoseconds(1), x) == motion::Status::kOutOfRange);
  CHECK(pre.state(x0, pre.origin() - Duration::fromNanoseconds(1), x) == motion::Status::kOutOfRange);
}

TEMPLATE_LIST_TEST_CASE("motion: calibration update re-integrates only beyond the threshold", "[motion][preintegrator]",
                        AllModels) {
  using Fx = typename TestType::Fx;
  using Pre = typename TestType::template Pre<>;
  if constexpr (Pre::Model::kCalibDim > 0) {
    const auto us = samples<Fx, typename Pre::Data>(60, 6);
    auto pre = integrated<Pre, Fx>(us, Fx::calib());
    const auto before = pre;
    const auto small = decltype(Fx::calib())::Constant(1e-5);
    CHECK_FALSE(pre.updateCalibration(Fx::calib() + small, 1e-3));
    requireSame(pre, before);
    const auto big = decltype(Fx::calib())::Constant(1e-2);
    CHECK(pre.updateCalibration(Fx::calib() + big, 1e-3));
    CHECK(pre.calibration() == Fx::calib() + big);
    requireSame(pre, integrated<Pre, Fx>(us, Fx::calib() + big));
  } else {
    SUCCEED("no calibration in this model");
  }
}

TEST_CASE("motion: bad samples are refused with a status and change nothing", "[motion][preintegrator][bad-input]") {
  using Fx = Fixture<motion::Imu>;
  using Pre = motion::Preintegrator<motion::Imu, double, 64>;
  Pre::Params params;
  params.max_gap = Duration::fromMilliseconds(50);
  Pre pre(Fx::model<double>(), params);
  Rng rng(1);
  const auto u = Fx::data(rng);

  CHECK(pre.integrate(stampOf(1, Fx::dt), u) == motion::Status::kNotStarted);
  pre.reset(TimeStamp::fromNanoseconds(kT0), Fx::calib());
  for (int k = 1; k <= 10; ++k) REQUIRE(pre.integrate(stampOf(k, Fx::dt), u) == motion::Status::kOk);
  const Pre before = pre;

  constexpr double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  Pre::Data bad = u;
  bad[2] = nan;
  CHECK(pre.integrate(stampOf(11, Fx::dt), bad) == motion::Status::kNonFinite);
  bad = u;
  bad[4] = -inf;
  CHECK(pre.integrate(stampOf(11, Fx::dt), bad) == motion::Status::kNonFinite);
  // Finite but beyond any IMU (a gyro sample of 1e155 rad/s made the state NaN; Ceres then aborted).
  bad = u;
  bad[3] = 1e155;
  CHECK(pre.integrate(stampOf(11, Fx::dt), bad) == motion::Status::kBeyondRange);
  bad = u;
  bad[0] = -1.0001e4;  // just past the default acc_range
  CHECK(pre.integrate(stampOf(11, Fx::dt), bad) == motion::Status::kBeyondRange);
  CHECK(motion::describe(motion::Status::kBeyondRange) == "sample refused: beyond the sensor's measurement range");
  CHECK(pre.integrate(stampOf(10, Fx::dt), u) == motion::Status::kDuplicate);
  CHECK(pre.integrate(stampOf(9, Fx::dt), u) == motion::Status::kOutOfOrder);
  CHECK(pre.integrate(stampOf(10, Fx::dt) + Duration::fromMilliseconds(51), u) == motion::Status::kGap);
  requireSame(pre, before);
  CHECK(motion::describe(motion::Status::kGap) == "sample refused: time step longer than max_gap");

  // A gap exactly at max_gap is accepted; the stream goes on after refused samples.
  CHECK(pre.integrate(stampOf(10, Fx::dt) + Duration::fromMilliseconds(50), u) == motion::Status::kOk);

  // A full buffer refuses and keeps what it has.
  Pre full(Fx::model<double>());
  full.reset(TimeStamp::fromNanoseconds(kT0), Fx::calib());
  for (int k = 1; k <= 64; ++k) REQUIRE(full.integrate(stampOf(k, Fx::dt), u) == motion::Status::kOk);
  const Pre full_before = full;
  CHECK(full.integrate(stampOf(65, Fx::dt), u) == motion::Status::kBufferFull);
  requireSame(full, full_before);
  // Full is what the buffer is, whatever the sample: a late one says so too (issue 14: it said kGap).
  CHECK(full.integrate(stampOf(64, Fx::dt) + Duration::fromSeconds(10.0), u) == motion::Status::kBufferFull);
  requireSame(full, full_before);
}

TEST_CASE("motion: a sample's reported covariance is its delta's, and a bad one is refused", "[motion][preintegrator]") {
  // One 3D increment with a large rotation (J_δ_v = diag(I, Jr) far from I) and a full Σ_δ: the
  // one-sample buffer's covariance is Σ_δ itself, and the delta is Odom3d's.
  using M = motion::Odom3dWithCovariance<double>;
  Eigen::Matrix<double, 6, 1> inc;
  inc << 0.5, -0.2, 0.1, 0.3, -0.6, 0.9;
  Eigen::Matrix<double, 6, 6> A;
  Rng rng(5);
  for (int c = 0; c < 6; ++c) A.col(c) = uniform<Eigen::Matrix<double, 6, 1>>(rng, -0.1, 0.1);
  const Eigen::Matrix<double, 6, 6> sigma = A * A.transpose() + Eigen::Matrix<double, 6, 6>::Identity() * 1e-4;
  const M::Data u = M::sample(inc, sigma);
  CHECK(M::covariance(u) == sigma);
  motion::Preintegrator<motion::Odom3dWithCovariance, double, 8> pre;
  pre.reset(TimeStamp::fromSeconds(1.0));
  REQUIRE(pre.integrate(TimeStamp::fromSeconds(2.0), u) == motion::Status::kOk);
  CHECK((pre.covariance() - sigma).norm() <= 1e-14 * sigma.norm());
  motion::Preintegrator<motion::Odom3d, double, 8> plain;
  plain.reset(TimeStamp::fromSeconds(1.0));
  REQUIRE(plain.integrate(TimeStamp::fromSeconds(2.0), inc) == motion::Status::kOk);
  CHECK(pre.delta().minus(plain.delta()).norm() == 0.0);

  SECTION("not positive definite: kBadCovariance, nothing changes") {
    Eigen::Matrix<double, 6, 6> bad = sigma;
    bad(2, 2) = -1e-3;
    REQUIRE(pre.integrate(TimeStamp::fromSeconds(3.0), M::sample(inc, bad)) == motion::Status::kBadCovariance);
    CHECK(pre.size() == 1);
    CHECK((pre.covariance() - sigma).norm() <= 1e-14 * sigma.norm());
  }
  SECTION("a split shares the covariance by time: the two halves add back to Σ_δ") {
    const M model;
    const M::Data half = model.fraction(u, 0.5);
    CHECK((M::covariance(half) * 2.0 - sigma).norm() <= 1e-15 * sigma.norm());
  }
}

TEMPLATE_TEST_CASE("motion: the fused steps of odom3d and of reported covariances equal the generic one", "[motion][preintegrator]",
                   ModelTag<motion::Odom3d>, ModelTag<motion::Odom2dWithCovariance>, ModelTag<motion::Odom3dWithCovariance>) {
  using Fx = typename TestType::Fx;
  const auto m = Fx::template model<double>();
  using M = std::decay_t<decltype(m)>;
  Rng rng(17);
  typename M::Delta D_f = M::Delta::identity(), D_r = D_f;
  typename motion::ModelTypes<M>::DeltaCov Q_f = motion::ModelTypes<M>::DeltaCov::Zero(), Q_r = Q_f;
  typename motion::ModelTypes<M>::CalibJac J_f, J_r;
  for (int k = 0; k < 50; ++k) {
    const auto u = Fx::data(rng);
    m.step(D_f, &Q_f, &J_f, u, Fx::calib(), Fx::dt);
    motion::referenceStep(m, D_r, &Q_r, &J_r, u, Fx::calib(), Fx::dt);
  }
  CHECK(D_f.minus(D_r).norm() <= 1e-12);
  CHECK((Q_f - Q_r).norm() <= 1e-12 * Q_r.norm());
}
