// The rest detector (motion/models/imu_rest.hpp): on a synthetic start at rest with motor-like
// vibration it finds the rest's end within a block and the bias within its standard error; every
// refusal and ending is exercised; on EuRoC V1_01 (recorded, not tuned on the synthetic case) the
// rest ends when the drone lifts off and the mean lands at the dataset's reference gyro bias.
#include "support/data.hpp"

#include <wolfpack/io/euroc.hpp>
#include <wolfpack/motion/models/imu_rest.hpp>
#include <wolfpack/io/noise.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

namespace imu_rest_test {
using namespace wolfpack;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec3 = Eigen::Vector3d;
const TimeStamp kT0 = TimeStamp::fromSeconds(100.0);
const Vec3 kBiasG(0.003, -0.021, 0.077);
const Vec3 kGravityS(0.3, -0.2, 9.8);  // gravity in the sensor frame, tilted

// 200 Hz: vibration (±0.1 rad/s at 83 Hz, ±1 m/s² on the accelerometer) and white noise; from
// `move_at` a rotation of 0.2 rad/s about z.
struct Stream {
  double move_at;
  std::mt19937 rng{3};
  std::normal_distribution<double> n{0.0, 1.0};
  TimeStamp t(int k) const { return kT0 + Duration::fromMilliseconds(5 * k); }
  Vec6 u(int k) {
    const double s = 0.005 * k;
    const double vib = std::sin(2 * M_PI * 83.0 * s + 0.4);
    Vec6 x;
    x.head<3>() = kGravityS + Vec3(1.0, 0.5, 0.3) * vib + 0.02 * wolfpack::io::drawVector<3>(n, rng);
    x.tail<3>() = kBiasG + Vec3(0.1, 0.02, 0.03) * vib + 0.003 * wolfpack::io::drawVector<3>(n, rng);
    if (s >= move_at) x(5) += 0.2;
    return x;
  }
};

TEST_CASE("imu rest: a start at rest, then a rotation: the bias and where the rest ends", "[motion][rest]") {
  Stream st{3.0};
  motion::ImuRest<double> rest;
  int k = 0;
  while (rest.add(st.t(k), st.u(k)) == motion::RestState::kCollecting) ++k;
  REQUIRE(rest.state() == motion::RestState::kRest);
  CHECK(rest.begin() == st.t(0));
  const double end_s = (rest.end() - kT0).seconds();
  CHECK(end_s > 2.74);   // the block before the rotation was accepted
  CHECK(end_s <= 3.0);   // and the one with it was not
  CHECK((st.t(k) - kT0).seconds() <= 3.25 + 1e-9);  // seen within a block of the motion
  const Vec3 err = rest.gyroMean() - kBiasG, sigma = rest.gyroSigma();
  INFO("error " << err.transpose() << " sigma " << sigma.transpose());
  CHECK((sigma.array() > 0).all());
  CHECK((err.cwiseAbs().array() <= 4 * sigma.array() + 1e-4).all());
  CHECK(err.norm() < 5e-3);
  CHECK((rest.accelMean() - kGravityS).norm() < 0.05);
  CHECK(rest.refused() == 0);
  // Once decided, it stays decided.
  CHECK(rest.add(st.t(k + 1), st.u(k + 1)) == motion::RestState::kRest);
}

TEST_CASE("imu rest: every way it ends", "[motion][rest]") {
  SECTION("moving from the start: too short") {
    Stream st{0.3};
    motion::ImuRest<double> rest;
    for (int k = 0; k < 400 && rest.add(st.t(k), st.u(k)) == motion::RestState::kCollecting; ++k) {}
    CHECK(rest.state() == motion::RestState::kTooShort);
    CHECK(std::string(motion::toString(rest.state())) == "too short");
  }
  SECTION("a long rest stops at max_span") {
    Stream st{1e9};
    motion::ImuRestParams<double> p;
    p.max_span = Duration::fromSeconds(2.0);
    motion::ImuRest<double> rest(p);
    int k = 0;
    while (rest.add(st.t(k), st.u(k)) == motion::RestState::kCollecting) ++k;
    CHECK(rest.state() == motion::RestState::kRest);
    CHECK((rest.end() - rest.begin()).seconds() == Approx(2.0).margin(0.006));
    CHECK(rest.blocks() == 8);
  }
  SECTION("a pause longer than a block ends it; the open block is dropped") {
    Stream st{1e9};
    motion::ImuRest<double> rest;
    for (int k = 0; k < 300; ++k) REQUIRE(rest.add(st.t(k), st.u(k)) == motion::RestState::kCollecting);
    CHECK(rest.add(st.t(300) + Duration::fromSeconds(1.0), st.u(300)) == motion::RestState::kRest);
    CHECK(rest.blocks() == 5);  // samples 0…299: five blocks closed, [1.25, 1.5) s still open
    CHECK((rest.end() - rest.begin()).seconds() == Approx(1.25).margin(1e-9));
  }
  SECTION("the stream ends while collecting: close()") {
    Stream st{1e9};
    motion::ImuRest<double> rest;
    for (int k = 0; k < 100; ++k) REQUIRE(rest.add(st.t(k), st.u(k)) == motion::RestState::kCollecting);
    CHECK(rest.close() == motion::RestState::kTooShort);  // 0.5 s < min_span
    CHECK(rest.gyroSigma()(0) < 0);                       // no spread from one block
  }
  SECTION("non-finite and out-of-order samples are counted and skipped, nothing else changes") {
    Stream st{1e9};
    motion::ImuRest<double> clean, dirty;
    for (int k = 0; k < 500; ++k) {
      const Vec6 u = st.u(k);
      clean.add(st.t(k), u);
      dirty.add(st.t(k), u);
      if (k == 100) {
        Vec6 bad = u;
        bad(4) = std::numeric_limits<double>::quiet_NaN();
        CHECK(dirty.add(st.t(k) + Duration::fromMilliseconds(1), bad) == motion::RestState::kCollecting);
        CHECK(dirty.add(st.t(k - 3), u) == motion::RestState::kCollecting);  // earlier than the last
        CHECK(dirty.add(st.t(k), u) == motion::RestState::kCollecting);      // a duplicate stamp
      }
    }
    CHECK(dirty.refused() == 3);
    CHECK(clean.close() == dirty.close());
    CHECK(dirty.gyroMean() == clean.gyroMean());
  }
}

TEST_CASE("imu rest: the rest updates a prior on the gyro bias; information adds", "[motion][rest]") {
  Stream st{3.0};
  motion::ImuRest<double> rest;
  for (int k = 0; rest.add(st.t(k), st.u(k)) == motion::RestState::kCollecting; ++k) {}
  REQUIRE(rest.state() == motion::RestState::kRest);
  const Vec3 m = rest.gyroMean(), s = rest.gyroSigma();
  using Belief = motion::ImuRest<double>::Belief;
  const Belief none = rest.updateGyroPrior({Vec3::Zero(), Vec3(-1, 0, std::numeric_limits<double>::infinity())});
  CHECK(none.mean == m);  // no prior on any axis: the rest's
  CHECK(none.sigma == s);
  const Belief same = rest.updateGyroPrior({Vec3::Zero(), s});  // an equal belief: halfway, σ/√2
  CHECK((same.mean - m / 2).norm() < 1e-15);
  CHECK((same.sigma - s / std::sqrt(2.0)).norm() < 1e-15);
  const Belief firm = rest.updateGyroPrior({Vec3::Constant(0.5), Vec3::Constant(1e-9)});  // a far firmer one wins
  CHECK((firm.mean - Vec3::Constant(0.5)).norm() < 1e-6);
  const Belief nan_mean = rest.updateGyroPrior({Vec3::Constant(std::nan("")), Vec3::Constant(0.1)});
  CHECK(nan_mean.mean == m);
}

TEST_CASE("imu rest: EuRoC V1_01 rests until it lifts off; the mean is the reference bias", "[motion][rest][euroc][data]") {
  const std::string dir = "euroc_v1_01_easy/";
  const auto imu = io::readEurocImu(test::dataPath(dir + "mav0/imu0/data.csv"));
  const auto gt = io::readEurocGroundTruth(test::dataPath(dir + "groundtruth_V1_01_easy_fullstate_20hz.csv"));
  REQUIRE(!imu.empty());
  motion::ImuRest<double> rest;
  for (const auto& s : imu) {
    Vec6 u;
    u << s.acc, s.gyro;
    if (rest.add(s.t, u) != motion::RestState::kCollecting) break;
  }
  REQUIRE(rest.state() == motion::RestState::kRest);
  const double span = (rest.end() - rest.begin()).seconds();
  // The ground truth's speed first exceeds 5 cm/s at 5.0 s after the first sample.
  TimeStamp moving = gt.back().t;
  for (const auto& x : gt)
    if (x.v.norm() > 0.05) {
      moving = x.t;
      break;
    }
  const double moving_s = (moving - imu.front().t).seconds();
  INFO("rest " << span << " s, moving at " << moving_s << " s, " << rest.blocks() << " blocks");
  CHECK(span > 3.0);
  CHECK(span <= moving_s);
  const Vec3 ref = io::interpolate(gt, rest.begin()).b_g;
  const Vec3 err = rest.gyroMean() - ref;
  INFO("mean " << rest.gyroMean().transpose() << " reference " << ref.transpose() << " sigma " << rest.gyroSigma().transpose());
  CHECK(err.norm() < 2e-3);  // 0.05 of the bias itself (0.080 rad/s)
}

}  // namespace imu_rest_test
