// The EuRoC readers: the real files parse completely, and every malformed input is reported with its
// file and line, word for word.
#include "support/data.hpp"
#include "support/temp_files.hpp"

#include <wolfpack/io/euroc.hpp>

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>

using namespace wolfpack;

using test::errorOf;
using test::writeTemp;

TEST_CASE("io: EuRoC V1_01 IMU, ground truth and sensor.yaml read completely", "[io][euroc]") {
  const auto imu = io::readEurocImu(test::dataPath("euroc_v1_01_easy/mav0/imu0/data.csv"));
  CHECK(imu.size() == 29120);  // every data line of the file (29121 lines, one header)
  CHECK(imu.front().t.ns() == 1403715273262142976);
  CHECK(imu.front().gyro.x() == Approx(-0.0020943951023931952));
  CHECK(imu.front().acc.x() == Approx(9.0874956666666655));
  const auto gt = io::readEurocGroundTruth(test::dataPath("euroc_v1_01_easy/groundtruth_V1_01_easy_fullstate_20hz.csv"));
  CHECK(gt.size() == 2895);
  CHECK(gt.front().q.w() == Approx(0.069433).epsilon(1e-4));
  CHECK(gt.front().b_a.z() == Approx(0.0309774));
  const auto s = io::readEurocImuSensor(test::dataPath("euroc_v1_01_easy/mav0/imu0/sensor.yaml"));
  CHECK(s.T_B_S.isIdentity());
  CHECK(s.rate_hz == 200);
  CHECK(s.gyro_noise == 1.6968e-04);
  CHECK(s.acc_drift == 3.0e-3);
  // interpolate() returns the rows themselves at their stamps and blends between them.
  CHECK(io::interpolate(gt, gt[10].t).p == gt[10].p);
  const auto mid = io::interpolate(gt, gt[10].t + (gt[11].t - gt[10].t) / 2);
  CHECK((mid.p - 0.5 * (gt[10].p + gt[11].p)).norm() < 1e-12);
}

TEST_CASE("io: malformed EuRoC files are reported with file and line", "[io][euroc][bad-input]") {
  const std::string header = "#timestamp [ns],w_x,w_y,w_z,a_x,a_y,a_z\n";
  const std::string good = "1000,0.1,0.2,0.3,9.8,0.0,0.1\n";
  CHECK(errorOf([&] { io::readEurocImu(writeTemp("wp_short.csv", header + good + "2000,0.1,0.2,0.3,9.8,0.0\n")); }) ==
        "[wolfpack.io.parse] wp_short.csv:3: expected 7 comma-separated numbers, got 6");
  CHECK(errorOf([&] { io::readEurocImu(writeTemp("wp_text.csv", header + good + "2000,0.1,abc,0.3,9.8,0.0,0.1\n")); }) ==
        "[wolfpack.io.parse] wp_text.csv:3: field 3 is not a finite number: \"abc\"");
  CHECK(errorOf([&] { io::readEurocImu(writeTemp("wp_nan.csv", header + good + "2000,0.1,nan,0.3,9.8,0.0,0.1\n")); }) ==
        "[wolfpack.io.parse] wp_nan.csv:3: field 3 is not a finite number: \"nan\"");
  CHECK(errorOf([&] { io::readEurocImu(writeTemp("wp_stamp.csv", header + good + "2e3,0.1,0.2,0.3,9.8,0.0,0.1\n")); }) ==
        "[wolfpack.io.parse] wp_stamp.csv:3: field 1 is not a time stamp in ns: \"2e3\"");
  CHECK(errorOf([&] { io::readEurocImu(writeTemp("wp_order.csv", header + good + good)); }) ==
        "[wolfpack.io.parse] wp_order.csv:3: time stamp 1000 does not increase");
  CHECK(errorOf([&] { io::readEurocImu(writeTemp("wp_long.csv", header + "1000,0.1,0.2,0.3,9.8,0.0,0.1,7\n")); }) ==
        "[wolfpack.io.parse] wp_long.csv:2: expected 7 comma-separated numbers, got 8");
  CHECK(errorOf([&] { io::readEurocImu("/nonexistent/data.csv"); }) ==
        "[wolfpack.io.file] /nonexistent/data.csv: cannot open file");
  CHECK(errorOf([&] {
          io::readEurocImuSensor(writeTemp("wp_sensor.yaml", "T_BS:\n  data: [1, 0, 0]\nrate_hz: 200\n"
                                                             "gyroscope_noise_density: 1e-4\ngyroscope_random_walk: 1e-5\n"
                                                             "accelerometer_noise_density: 2e-3\naccelerometer_random_walk: x\n"));
        }) == "[wolfpack.io.parse] wp_sensor.yaml:7: \"accelerometer_random_walk\" is not a number: \" x\"");
  // Values the JSON path refuses, refused here too: nan/inf/1e400 in T_BS aborted the process in
  // Ceres; a T_BS that is not rigid, and a zero noise (every IMU factor dropped), ran to exit 0.
  const std::string noise = "rate_hz: 200\ngyroscope_noise_density: 1e-4\ngyroscope_random_walk: 1e-5\n"
                            "accelerometer_noise_density: 2e-3\naccelerometer_random_walk: 3e-3\n";
  auto sensorWith = [&](const std::string& data, const std::string& figures) {
    return errorOf([&] { io::readEurocImuSensor(writeTemp("wp_sensor.yaml", "T_BS:\n  data: [" + data + "]\n" + figures)); });
  };
  const std::string identity = "1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1";
  CHECK(sensorWith("nan, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1", noise) ==
        "[wolfpack.io.parse] wp_sensor.yaml:2: T_BS data must be finite numbers (nan, inf or out of range)");
  CHECK(sensorWith("1, 0, 0, 1e400, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1", noise) ==
        "[wolfpack.io.parse] wp_sensor.yaml:2: T_BS data must be finite numbers (nan, inf or out of range)");
  CHECK(sensorWith("2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1", noise) ==
        "[wolfpack.io.range] wp_sensor.yaml:2: T_BS must be a rigid transform (rotation R^T R = I to 1e-6, det R > 0; "
        "last row 0 0 0 1)");
  CHECK(sensorWith("-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1", noise) ==  // a reflection
        "[wolfpack.io.range] wp_sensor.yaml:2: T_BS must be a rigid transform (rotation R^T R = I to 1e-6, det R > 0; "
        "last row 0 0 0 1)");
  CHECK(sensorWith(identity, "rate_hz: 200\ngyroscope_noise_density: 0\ngyroscope_random_walk: 1e-5\n"
                             "accelerometer_noise_density: 2e-3\naccelerometer_random_walk: 3e-3\n") ==
        "[wolfpack.io.range] wp_sensor.yaml:4: \"gyroscope_noise_density\" must be > 0, got 0");
  CHECK(sensorWith(identity, "rate_hz: 200\ngyroscope_noise_density: 1e-4\ngyroscope_random_walk: 1e-5\n"
                             "accelerometer_noise_density: 2e-3\naccelerometer_random_walk: -3e-3\n") ==
        "[wolfpack.io.range] wp_sensor.yaml:7: \"accelerometer_random_walk\" must be > 0, got -0.003");
  const auto rotated = io::readEurocImuSensor(
      writeTemp("wp_sensor.yaml", "T_BS:\n  data: [0, -1, 0, 0.1, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n" + noise));
  CHECK(rotated.T_B_S(0, 3) == 0.1);

  // Comments and blank lines are not data; CRLF line ends are accepted.
  const auto ok = io::readEurocImu(writeTemp("wp_ok.csv", header + "\n" + "1000,0.1,0.2,0.3,9.8,0.0,0.1\r\n"));
  REQUIRE(ok.size() == 1);
  CHECK(ok[0].acc.z() == 0.1);
}
