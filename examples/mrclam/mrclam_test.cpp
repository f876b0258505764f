// MRCLAM Dataset 6 through the Estimator (issue 12, item 2): the batch beats GTSAM's batch LM on the
// same protocol on every robot, the estimated range bias is what buys it, the online window keeps
// the map and beats dead reckoning, a known map localizes, and a command is held forward.
#include "mrclam.hpp"

#include "support/data.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>

using namespace wolfpack;
namespace mr = wolfpack::examples::mrclam;

namespace {
const io::MrclamDataset& dataset() {
  static const io::MrclamDataset d = io::readMrclam(test::dataPath("mrclam_dataset6"));
  return d;
}
// GTSAM batch LM with a Huber loss on this protocol (keyframes every 0.5 s, σr 0.15 m, σb 0.05 rad):
// keyframe ATE per robot (issue 12).
constexpr std::array<double, 5> kGtsamAte{0.253, 0.304, 0.269, 0.267, 0.855};
}  // namespace

TEST_CASE("mrclam: batch SLAM with the range bias estimated beats GTSAM's batch on every robot", "[mrclam][real-data]") {
  mr::RunOptions o;
  o.batch = true;
  for (int robot = 1; robot <= 5; ++robot) {
    INFO("robot " << robot);
    o.robot = robot;
    const mr::RunResult r = mr::run(dataset(), o);
    CHECK(r.solves_failed == 0);
    CHECK(r.ate_rmse < kGtsamAte[static_cast<std::size_t>(robot - 1)]);
    CHECK(r.ate_rmse < 0.3 * r.dr_rmse);  // dead reckoning ends metres off: 1.8–4.3 m RMSE
    CHECK(r.landmarks_estimated == 15);
    CHECK(r.landmark_rmse < 0.55);
    // The bias the data leave: long at the image centre, short towards its edges (from the
    // ground truth: +0.12 m at bearing 0, −0.30 m at ±0.5 rad).
    CHECK(r.range_bias[0] > 0.05);
    CHECK(r.range_bias[1] < -1.0);
    CHECK(r.sightings_of_robots > 0);  // not landmarks here, and counted
  }
}

TEST_CASE("mrclam: the estimated range bias is what buys the batch's accuracy", "[mrclam][real-data]") {
  mr::RunOptions with, without;
  with.batch = without.batch = true;
  without.calibrate = false;
  for (int robot = 1; robot <= 5; ++robot) {
    INFO("robot " << robot);
    with.robot = without.robot = robot;
    const mr::RunResult a = mr::run(dataset(), with), b = mr::run(dataset(), without);
    CHECK(a.ate_rmse < 0.8 * b.ate_rmse);
    CHECK(b.range_bias == Eigen::Vector2d::Zero());  // fixed at 0
  }
}

TEST_CASE("mrclam: the online window keeps the map and beats dead reckoning", "[mrclam][real-data]") {
  mr::RunOptions o;  // the JSON's marginalizing window, a solve per keyframe
  for (int robot = 1; robot <= 5; ++robot) {
    INFO("robot " << robot);
    o.robot = robot;
    const mr::RunResult r = mr::run(dataset(), o);
    CHECK(r.landmarks_estimated == 15);  // the window slid for 20 minutes and lost none
    CHECK(r.ate_rmse < 0.5 * r.dr_rmse);
    CHECK(r.solves > 1000);
    CHECK(r.solves_failed == 0);
  }
}

TEST_CASE("mrclam: a known map localizes, online and in batch", "[mrclam][real-data]") {
  mr::RunOptions o;
  o.map = mr::MapMode::kKnown;
  for (int robot = 1; robot <= 5; ++robot) {
    INFO("robot " << robot);
    o.robot = robot;
    o.batch = false;
    CHECK(mr::run(dataset(), o).ate_rmse < 0.25);
    o.batch = true;
    CHECK(mr::run(dataset(), o).ate_rmse < 0.2);
  }
}

TEST_CASE("mrclam: a command is held forward, until the next one", "[mrclam]") {
  // 1 m/s for the first second (commands at 0, 0.1, …, 0.9 s), then standing still: held forward
  // the robot is at 1 m from t = 1 s on; held backward it would stop at 0.9 m.
  io::MrclamDataset d;
  io::MrclamRobot& robot = d.robots[0];
  for (int k = 0; k <= 30; ++k) {
    const TimeStamp t = TimeStamp::fromSeconds(100.0 + 0.1 * k);
    robot.odometry.push_back({t, k < 10 ? 1.0 : 0.0, 0.0});
    robot.groundtruth.push_back({t, Eigen::Vector3d(std::min(0.1 * k, 1.0), 0.0, 0.0)});
  }
  mr::RunOptions o;
  o.batch = true;
  const mr::RunResult r = mr::run(d, o);
  REQUIRE(r.trajectory.size() >= 6);  // keyframes every 0.5 s
  for (const auto& [ns, x] : r.trajectory) {
    const double t = TimeStamp::fromNanoseconds(ns).seconds() - 100.0;
    INFO("t = " << t);
    CHECK(x.x() == Approx(std::min(t, 1.0)).margin(1e-6));
  }
  CHECK(r.ate_max < 1e-6);
  CHECK(r.dr_max < 1e-9);
}
