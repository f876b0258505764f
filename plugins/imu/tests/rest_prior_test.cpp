// plugins/imu/rest_prior.hpp: a rest's gyro mean into the ImuSensor's bias prior, as information
// added to the parameters' (or alone), b_a untouched, and nothing changed where it cannot apply.
#include <wolfpack/plugins/imu/imu.hpp>
#include <wolfpack/plugins/imu/rest_prior.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <tuple>

namespace rest_prior_test {
using namespace wolfpack;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// 2 s at rest at 200 Hz with a gyro bias (0.01, −0.02, 0.03) and a little deterministic wobble.
motion::ImuRest<double> restOf2s() {
  motion::ImuRest<double> rest;
  for (int k = 0; k < 400; ++k) {
    Vector6d u;
    u << 0, 0, 9.81, 0.01 + 0.004 * std::sin(1.3 * k), -0.02 + 0.004 * std::sin(1.7 * k), 0.03 + 0.004 * std::sin(2.1 * k);
    rest.add(TimeStamp::fromSeconds(10.0) + Duration::fromMilliseconds(5 * k), u);
  }
  rest.close();
  return rest;
}

struct Composition {  // what a Problem with the IMU plugin holds for it
  using Policy = ImuSensor;
};

TEST_CASE("imu plugin: the rest prior updates the bias prior of the parameters", "[plugin][imu]") {
  const motion::ImuRest<double> rest = restOf2s();
  REQUIRE(rest.state() == motion::RestState::kRest);
  SensorParams<Composition> sensor;
  BlockInit& b = sensor.dynamic_params[0];
  b.value = Vector6d::Constant(0.5);
  b.sigma = (Vector6d() << 0.3, 0.3, 0.3, 0.1, 0.1, 0.1).finished();
  REQUIRE(applyRestPrior(b, rest));
  const auto expected = rest.updateGyroPrior({Eigen::Vector3d::Constant(0.5), Eigen::Vector3d::Constant(0.1)});
  CHECK(b.value->head<3>() == Eigen::Vector3d::Constant(0.5));  // b_a untouched
  CHECK(b.sigma->head<3>() == Eigen::Vector3d::Constant(0.3));
  CHECK(b.value->tail<3>() == expected.mean);
  CHECK(b.sigma->tail<3>() == expected.sigma);
  CHECK((b.value->tail<3>() - Eigen::Vector3d(0.01, -0.02, 0.03)).norm() < 1e-3);  // the rest wins: σ ≪ 0.1

  SECTION("no prior in the parameters: the rest's alone, none on b_a") {
    BlockInit none;
    REQUIRE(applyRestPrior(none, rest));
    CHECK(none.value->tail<3>() == rest.gyroMean());
    CHECK(none.sigma->tail<3>() == rest.gyroSigma());
    CHECK(none.sigma->head<3>() == Eigen::Vector3d::Constant(1e3));
  }
  SECTION("where it cannot apply, nothing changes") {
    BlockInit wrong;
    wrong.value = Eigen::VectorXd::Zero(3);
    CHECK_FALSE(applyRestPrior(wrong, rest));
    CHECK(wrong.value->size() == 3);
    CHECK_FALSE(wrong.sigma);
    motion::ImuRest<double> moving;  // no sample: not a rest
    BlockInit untouched = b;
    CHECK_FALSE(applyRestPrior(untouched, moving));
    CHECK(*untouched.value == *b.value);
  }
}

TEST_CASE("doc snippet: plugins/imu/rest_prior.hpp", "[plugin][imu][docs]") {
  struct {
    std::tuple<SensorParams<Composition>> sensors;
  } params;
  motion::ImuRest<double> rest = restOf2s();
  // doc-snippet: plugins/imu/include/wolfpack/plugins/imu/rest_prior.hpp
  auto& bias = std::get<0>(params.sensors).dynamic_params[0];  // the ImuSensor's key::ImuBias
  if (rest.close() == motion::RestState::kRest) applyRestPrior(bias, rest);
  // doc-snippet-end
  REQUIRE(bias.value);
  CHECK((bias.value->tail<3>() - Eigen::Vector3d(0.01, -0.02, 0.03)).norm() < 1e-3);
}

}  // namespace rest_prior_test
