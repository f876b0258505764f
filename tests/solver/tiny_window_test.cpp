// solver/tiny/: the square-root chain solve and its marginalization against dense Eigen, and the
// fixed-capacity IMU + fix window on a closed-form flight (exact IMU, noisy fixes): accuracy, the
// marginalized prior, refused inputs, float against double.
#include <wolfpack/solver/tiny/sqrt_chain.hpp>
#include <wolfpack/solver/tiny/imu_fix_window.hpp>
#include <wolfpack/io/noise.hpp>

#include <catch2/catch.hpp>

#include "support/closed_form_flight.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace wolfpack;
using solver::tiny::FixResult;
using solver::tiny::ImuFixWindow;

namespace {
// A random least-squares chain: prior on block 0, unary and binary rows; the same rows stacked densely.
constexpr int kB = 4, kU = 2, kM = 5;
constexpr std::size_t kN = 5;
using Chain = solver::tiny::SqrtChain<double, kB, kN, kU, kM>;
void randomChain(Chain& c, Eigen::MatrixXd& J, Eigen::VectorXd& r, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> N01;
  const auto rnd = [&] { return N01(rng); };
  const std::size_t rows = kB + n * kU + (n - 1) * kM;
  J = Eigen::MatrixXd::Zero(rows, kB * n);
  r = Eigen::VectorXd::Zero(rows);
  Chain::Block R0 = Chain::Block::NullaryExpr(rnd).triangularView<Eigen::Upper>();
  R0.diagonal().array() += 3.0;
  const Chain::Vec r0 = Chain::Vec::NullaryExpr(rnd);
  c.reset(n, R0, r0);
  J.block<kB, kB>(0, 0) = R0;
  r.head<kB>() = r0;
  std::size_t row = kB;
  for (std::size_t k = 0; k < n; ++k) {
    const Chain::UnaryJ Ju = Chain::UnaryJ::NullaryExpr(rnd);
    const Chain::UnaryR ru = Chain::UnaryR::NullaryExpr(rnd);
    c.setUnary(k, Ju, ru);
    J.block<kU, kB>(row, kB * k) = Ju;
    r.segment<kU>(row) = ru;
    row += kU;
    if (k + 1 < n) {
      const Chain::BinaryJ Ji = Chain::BinaryJ::NullaryExpr(rnd), Jj = Chain::BinaryJ::NullaryExpr(rnd);
      const Chain::BinaryR rb = Chain::BinaryR::NullaryExpr(rnd);
      c.setBinary(k, Ji, Jj, rb);
      J.block<kM, kB>(row, kB * k) = Ji;
      J.block<kM, kB>(row, kB * (k + 1)) = Jj;
      r.segment<kM>(row) = rb;
      row += kM;
    }
  }
}
}  // namespace

TEST_CASE("SqrtChain: solve equals the dense least-squares solution", "[solver][tiny]") {
  for (std::size_t n = 1; n <= kN; ++n) {
    Chain c;
    Eigen::MatrixXd J;
    Eigen::VectorXd r;
    randomChain(c, J, r, n, unsigned(n));
    const Eigen::VectorXd expected = J.colPivHouseholderQr().solve(-r);
    std::array<Chain::Vec, kN> dx;
    double cost = 0;
    REQUIRE(c.solve(dx.data(), &cost));
    CHECK(cost == Approx(0.5 * r.squaredNorm()));
    for (std::size_t k = 0; k < n; ++k) CHECK((dx[k] - expected.segment<kB>(kB * k)).norm() < 1e-10 * (1 + expected.norm()));
  }
}

TEST_CASE("SqrtChain: a singular or non-finite chain is refused", "[solver][tiny]") {
  Chain c;
  Eigen::MatrixXd J;
  Eigen::VectorXd r;
  randomChain(c, J, r, 3, 7);
  c.setBinary(1, Chain::BinaryJ::Zero(), Chain::BinaryJ::Zero(), Chain::BinaryR::Zero());  // block 2 unobserved...
  c.setUnary(2, Chain::UnaryJ::Zero(), Chain::UnaryR::Zero());                             // ...by anything
  std::array<Chain::Vec, kN> dx;
  CHECK_FALSE(c.solve(dx.data()));
  randomChain(c, J, r, 3, 7);
  Chain::UnaryR bad = Chain::UnaryR::Zero();
  bad(0) = std::numeric_limits<double>::quiet_NaN();
  c.setUnary(1, Chain::UnaryJ::Zero(), bad);
  CHECK_FALSE(c.solve(dx.data()));
}

TEST_CASE("SqrtChain: marginalFirst is the Schur complement of block 0 (information and gradient)", "[solver][tiny]") {
  Chain c;
  Eigen::MatrixXd J;
  Eigen::VectorXd r;
  randomChain(c, J, r, 2, 11);
  c.setUnary(1, Chain::UnaryJ::Zero(), Chain::UnaryR::Zero(), 0);  // block 1's own rows stay: not in the marginal
  J.middleRows<kU>(kB + kU + kM).setZero();
  r.segment<kU>(kB + kU + kM).setZero();
  Chain::Block R;
  Chain::Vec m;
  REQUIRE(c.marginalFirst(R, m));
  const Eigen::MatrixXd H = J.transpose() * J;
  const Eigen::VectorXd g = J.transpose() * r;
  const Eigen::MatrixXd H00 = H.topLeftCorner<kB, kB>(), H01 = H.topRightCorner<kB, kB>(), H11 = H.bottomRightCorner<kB, kB>();
  const Eigen::MatrixXd Hm = H11 - H01.transpose() * H00.inverse() * H01;
  const Eigen::VectorXd gm = g.tail<kB>() - H01.transpose() * H00.inverse() * g.head<kB>();
  CHECK((R.transpose() * R - Hm).norm() < 1e-10 * Hm.norm());
  CHECK((R.transpose() * m - gm).norm() < 1e-10 * (1 + gm.norm()));
}

namespace {
using namespace wolfpack::test::flight;

struct RunResult {
  double rmse = 0, fix_rmse = 0, final_err = 0, ba_err = 0, bg_err = 0;
  int used = 0, refused = 0;
  const char* first_refusal = "";
  std::size_t marginalized = 0, prior_resets = 0;
};

// 200 Hz IMU (midpoint-sampled, exact but for the biases), 5 Hz fixes with σ = 0.1 m, 30 s.
template <class S, std::size_t N>
RunResult fly(unsigned seed, double seconds = 30.0) {
  using W = ImuFixWindow<S, N, 64>;
  typename W::Params p;
  p.lever = kLever.cast<S>();
  p.imu.acc_noise = S(2e-3);
  p.imu.gyro_noise = S(2e-4);
  W w(p);
  const TimeStamp t0 = TimeStamp::fromSeconds(100.0);
  const double dt = 0.005;
  const auto state = [&](double t) {
    return motion::NavState<S>(position(t).cast<S>(), velocity(t).cast<S>(), lie::SO3<S>(Eigen::Quaternion<S>(rotation(t).cast<S>())));
  };
  // Start 0.2 m, 0.1 m/s and 2° of yaw off the truth, biases unknown (zero).
  motion::NavState<S> x0 = state(0.0);
  x0.p() += Eigen::Matrix<S, 3, 1>(S(0.2), S(-0.1), S(0.05));
  x0.v() += Eigen::Matrix<S, 3, 1>(S(0.1), S(0), S(0));
  x0.R = x0.R.compose(lie::SO3<S>::exp(Eigen::Matrix<S, 3, 1>(S(0), S(0), S(0.035))));
  w.start(t0, x0, Eigen::Matrix<S, 6, 1>::Zero());
  std::mt19937 rng(seed);
  std::normal_distribution<double> N01;
  RunResult r;
  double sq = 0, fix_sq = 0;
  const int steps = int(seconds / dt);
  for (int k = 1; k <= steps; ++k) {
    const double tm = (k - 0.5) * dt;
    const Eigen::Matrix<S, 6, 1> u = imuAt<S>(tm);
    const motion::Status st = w.addImu(t0 + Duration::fromSeconds(k * dt), u);
    CAPTURE(r.first_refusal, k);
    REQUIRE(st == motion::Status::kOk);
    if (k % 40 == 0) {
      const double t = k * dt;
      const V3 z = position(t) + rotation(t) * kLever + 0.1 * wolfpack::io::drawVector<3>(N01, rng);
      const FixResult res = w.addFix(t0 + Duration::fromSeconds(t), z.cast<S>(), S(0.1));
      if (t > 5.0) fix_sq += (z - rotation(t) * kLever - position(t)).squaredNorm();
      if (res != FixResult::kOk) {
        if (r.refused++ == 0) r.first_refusal = solver::tiny::toString(res);
        continue;
      }
      ++r.used;
      const double e = (w.newest().x.p().template cast<double>() - position(t)).norm();
      if (t > 5.0) sq += e * e;
    }
  }
  const int counted = r.used - 5 * 5;
  r.rmse = std::sqrt(sq / counted);
  r.fix_rmse = std::sqrt(fix_sq / counted);
  r.final_err = (w.newest().x.p().template cast<double>() - position(seconds)).norm();
  r.ba_err = (w.newest().b.template head<3>().template cast<double>() - kBa).norm();
  r.bg_err = (w.newest().b.template tail<3>().template cast<double>() - kBg).norm();
  r.marginalized = w.marginalized();
  r.prior_resets = w.priorResets();
  return r;
}
}  // namespace

TEST_CASE("ImuFixWindow: a closed-form flight with 0.1 m fixes is tracked, biases found", "[solver][tiny]") {
  const RunResult r = fly<double, 10>(1);
  CAPTURE(r.rmse, r.fix_rmse, r.final_err, r.ba_err, r.bg_err);
  CHECK(r.refused == 0);
  CHECK(r.used == 150);
  CHECK(r.marginalized == 150 + 1 - 10);  // the start keyframe and 150 fixes' keyframes, 10 kept
  CHECK(r.prior_resets == 0);
  // The online estimate (newest keyframe, after 5 s) against the fixes it is made of (0.17 m in 3D):
  // measured 0.086 m against 0.166 m (seed 1) and 0.080 m (seed 2), i.e. half.
  CHECK(r.rmse < 0.6 * r.fix_rmse);
  CHECK(r.bg_err < 0.2 * kBg.norm());  // measured 0.07 of it
  CHECK(r.ba_err < 0.4 * kBa.norm());  // measured 0.21 of it: b_a and tilt share the fixes' information
}

TEST_CASE("ImuFixWindow: float gives double's estimate to float precision; another seed holds", "[solver][tiny]") {
  const RunResult d = fly<double, 10>(2), f = fly<float, 10>(2);
  CAPTURE(d.rmse, f.rmse, d.final_err, f.final_err, f.first_refusal);
  CHECK(f.refused == 0);
  CHECK(std::abs(f.rmse - d.rmse) < 1e-4);  // measured 4e-7
  CHECK(d.rmse < 0.6 * d.fix_rmse);
}

TEST_CASE("ImuFixWindow: bad fixes are refused by name and change nothing", "[solver][tiny]") {
  using W = ImuFixWindow<double, 10, 64>;  // the instantiation the flights use (compile time)
  W w;
  const TimeStamp t0 = TimeStamp::fromSeconds(1.0);
  CHECK(w.addFix(t0, V3::Zero(), 0.1) == FixResult::kNotStarted);
  CHECK(w.addImu(t0, Eigen::Matrix<double, 6, 1>::Zero()) == motion::Status::kNotStarted);
  motion::NavState<double> x0 = motion::NavState<double>::identity();
  w.start(t0, x0, Eigen::Matrix<double, 6, 1>::Zero());
  CHECK(w.addFix(t0, V3(std::nan(""), 0, 0), 0.1) == FixResult::kNotFinite);
  CHECK(w.addFix(t0, V3::Zero(), 0.0) == FixResult::kNotFinite);
  CHECK(w.addFix(t0, V3::Zero(), 0.1) == FixResult::kOk);  // the first keyframe's own fix
  CHECK(w.addFix(t0, V3::Zero(), 0.1) == FixResult::kNoMotion);  // it has one already
  Eigen::Matrix<double, 6, 1> still;
  still << 0, 0, 9.81, 0, 0, 0;  // at rest
  for (int k = 1; k <= 40; ++k) REQUIRE(w.addImu(t0 + Duration::fromMilliseconds(5 * k), still) == motion::Status::kOk);
  const W::Keyframe before = w.newest();
  CHECK(w.addFix(t0 + Duration::fromMilliseconds(100), V3::Zero(), 0.1) == FixResult::kOutOfOrder);
  CHECK(w.addFix(t0 + Duration::fromMilliseconds(300), V3::Zero(), 0.1) == FixResult::kAheadOfImu);  // IMU ends at 200 ms
  CHECK(w.size() == 1);
  CHECK(w.newest().x.minus(before.x).norm() == 0.0);  // the refusals changed nothing
  CHECK(w.newest().b == before.b);
  CHECK(w.preintegrator().size() == 40);  // and lost no IMU sample
  CHECK(w.addFix(t0 + Duration::fromMilliseconds(200), V3::Zero(), 0.1) == FixResult::kOk);
  CHECK(w.size() == 2);
  CHECK(w.newest().x.p().norm() < 1e-3);
  CHECK(std::string(solver::tiny::toString(FixResult::kOutOfOrder)) == "out of order");
}

TEST_CASE("ImuFixWindow: start() with this run's sigma is the first keyframe's prior", "[solver][tiny]") {
  using W = ImuFixWindow<double, 10, 64>;
  const TimeStamp t0 = TimeStamp::fromSeconds(1.0);
  const motion::NavState<double> x0 = motion::NavState<double>::identity();
  const Eigen::Matrix<double, 6, 1> b0 = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> u;
  u << 0, 0, 9.81, 0.02, 0, 0;  // at rest, a roll-rate bias: gravity tilts on the accelerometer
  auto run = [&](W& w) {
    for (int k = 1; k <= 200; ++k) {
      REQUIRE(w.addImu(t0 + Duration::fromMilliseconds(5 * k), u) == motion::Status::kOk);
      if (k % 40 == 0) REQUIRE(w.addFix(t0 + Duration::fromMilliseconds(5 * k), V3::Zero(), 0.1) == FixResult::kOk);
    }
    return w.newest().b;
  };
  W a, b, firm;
  a.start(t0, x0, b0);
  b.start(t0, x0, b0, W::Params{}.first_sigma);
  W::BlockVec sigma = W::Params{}.first_sigma;
  sigma.tail<3>().setConstant(1e-6);  // a gyro bias known at rest (motion/models/imu_rest.hpp)
  firm.start(t0, x0, b0, sigma);
  const auto ba = run(a), bb = run(b), bf = run(firm);
  INFO("default b_g " << ba.tail<3>().transpose() << ", firm " << bf.tail<3>().transpose());
  CHECK(ba == bb);                     // the parameters' sigma: the same run, bit for bit
  CHECK(ba(3) > 0.002);                // the data pull the roll-rate bias towards 0.02 (0.0042 in 1 s)
  CHECK(std::abs(bf(3)) < 1e-4);       // a firm prior holds it
}

TEST_CASE("doc snippet: solver/tiny/sqrt_chain.hpp", "[solver][tiny][docs]") {
  using C = solver::tiny::SqrtChain<float, 15, 10, 3, 15>;
  const std::size_t n = 2, k = 0;
  const C::Block R0 = C::Block::Identity();
  const C::Vec r0 = C::Vec::Zero();
  const C::UnaryJ J = C::UnaryJ::Identity();  // δ0's first three coordinates, measured 1
  const C::UnaryR r = -C::UnaryR::Ones();
  const C::BinaryJ Ji = -C::BinaryJ::Identity(), Jj = C::BinaryJ::Identity();  // δ1 − δ0 measured 0
  const C::BinaryR r_ij = C::BinaryR::Zero();
  std::array<C::Vec, 10> storage;
  C::Vec* dx = storage.data();
  // doc-snippet: include/wolfpack/solver/tiny/sqrt_chain.hpp
  solver::tiny::SqrtChain<float, 15, 10, 3, 15> c;
  c.reset(n, R0, r0);              // n blocks, the prior R0 δ0 + r0 on block 0
  c.setUnary(k, J, r);             // rows on block k alone
  c.setBinary(k, Ji, Jj, r_ij);    // rows between blocks k and k + 1
  if (!c.solve(dx)) { /* a block is unobserved, or the rows are not finite */ }
  // doc-snippet-end
  // Prior 0 and measurement 1 with equal weight: 0.5 on the first three coordinates of both blocks.
  CHECK(dx[0](0) == Approx(0.5f));
  CHECK(dx[1](2) == Approx(0.5f));
  CHECK(std::abs(dx[1](3)) < 1e-6f);
}

TEST_CASE("doc snippet: solver/tiny/imu_fix_window.hpp", "[solver][tiny][docs]") {
  solver::tiny::ImuFixWindow<float, 10>::Params params;
  const TimeStamp t0 = TimeStamp::fromSeconds(1.0), t = t0 + Duration::fromMilliseconds(5),
                  t_fix = t0 + Duration::fromMilliseconds(5);
  const motion::NavState<float> x0 = motion::NavState<float>::identity();
  const Eigen::Matrix<float, 6, 1> b0 = Eigen::Matrix<float, 6, 1>::Zero();
  Eigen::Matrix<float, 6, 1> u;
  u << 0, 0, 9.81f, 0, 0, 0;  // at rest
  const Eigen::Vector3f z = Eigen::Vector3f::Zero();
  // doc-snippet: include/wolfpack/solver/tiny/imu_fix_window.hpp
  solver::tiny::ImuFixWindow<float, 10> w(params);
  w.start(t0, x0, b0);   // the first keyframe and its prior
  if (w.addImu(t, u) != motion::Status::kOk) { /* refused, as by Preintegrator::integrate */ }
  if (w.addFix(t_fix, z, 0.2f) != solver::tiny::FixResult::kOk) { /* not used: toString() says why */ }
  motion::NavState<float> x_now = w.stateNow();   // the newest keyframe moved by the IMU since
  // doc-snippet-end
  CHECK(x_now.p().norm() < 1e-3f);
  // One sample's covariance is singular (its p and v rows come from the same acceleration noise): the
  // fix was refused by name and the sample kept; with a second sample the next fix is used.
  CHECK(w.size() == 1);
  CHECK(w.addFix(t_fix, z, 0.2f) == FixResult::kBadMotion);
  REQUIRE(w.addImu(t + Duration::fromMilliseconds(5), u) == motion::Status::kOk);
  CHECK(w.addFix(t_fix + Duration::fromMilliseconds(5), z, 0.2f) == FixResult::kOk);
  CHECK(w.size() == 2);
  CHECK(w.newest().x.p().norm() < 1e-3f);
}
