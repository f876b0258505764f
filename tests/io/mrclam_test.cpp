// The MRCLAM reader: Dataset 6 read whole, barcodes mapped to subjects, the Vicon poses
// interpolated across the angle wrap, and every malformed line named with its file and line.
#include "support/data.hpp"
#include "support/temp_files.hpp"

#include <wolfpack/io/mrclam.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

using namespace wolfpack;
using test::errorOf;
using test::writeTemp;

TEST_CASE("io: MRCLAM dataset 6 reads whole", "[io][mrclam]") {
  const std::string dir = test::dataPath("mrclam_dataset6");
  const io::MrclamDataset d = io::readMrclam(dir);
  CHECK(d.subject_of_barcode.size() == 20);
  CHECK(d.landmarks.size() == 15);
  CHECK(d.subjectOf(14) == 2);  // robot 2's barcode: the first sighting of robot 1 is a robot
  CHECK(d.subjectOf(63) == 6);
  CHECK_FALSE(d.subjectOf(99));
  CHECK(io::MrclamDataset::isLandmark(6));
  CHECK_FALSE(io::MrclamDataset::isLandmark(5));
  const io::MrclamRobot& r1 = d.robots[0];
  CHECK(r1.odometry.size() == 61785);
  CHECK(r1.sightings.size() == 1942);
  CHECK(r1.groundtruth.size() == 49241);
  CHECK(r1.odometry.front().t == TimeStamp::fromNanoseconds(1'248'444'187'156'000'000));
  CHECK(r1.odometry.front().v == 0.086);
  CHECK(r1.sightings.front().barcode == 14);
  CHECK(r1.sightings.front().bearing == -0.257);
  const io::MrclamLandmark* l6 = d.landmark(6);
  REQUIRE(l6);
  CHECK(l6->p.x() == 0.58831396);
  CHECK(l6->sigma.y() == 0.00027395);
  for (const auto& robot : d.robots) {
    CHECK_FALSE(robot.odometry.empty());
    CHECK_FALSE(robot.sightings.empty());
    CHECK_FALSE(robot.groundtruth.empty());
  }
}

TEST_CASE("io: MRCLAM ground truth interpolates positions and the shorter arc", "[io][mrclam]") {
  const std::vector<io::MrclamPose> gt{{TimeStamp::fromSeconds(1.0), Eigen::Vector3d(0, 0, 3.1)},
                                       {TimeStamp::fromSeconds(2.0), Eigen::Vector3d(1, 2, -3.1)}};
  const auto mid = io::groundTruthAt(gt, TimeStamp::fromSeconds(1.5));
  REQUIRE(mid);
  CHECK(mid->x() == Approx(0.5));
  CHECK(mid->y() == Approx(1.0));
  CHECK(std::abs(mid->z()) == Approx(3.14159265358979).epsilon(1e-12));  // through ±π, not through 0
  CHECK(*io::groundTruthAt(gt, TimeStamp::fromSeconds(2.0)) == gt[1].pose);
  CHECK_FALSE(io::groundTruthAt(gt, TimeStamp::fromSeconds(0.5)));
  CHECK_FALSE(io::groundTruthAt(gt, TimeStamp::fromSeconds(2.5)));
}

TEST_CASE("io: malformed MRCLAM files name the file and the line", "[io][mrclam][bad-input]") {
  const std::string head = "# Time [s]    forward velocity [m/s]    angular velocity[rad/s]\n1248444187.156 0.086 -0.398\n";
  CHECK(errorOf([&] { io::readMrclamOdometry(writeTemp("wp_m1.dat", head + "1248444187.170 0.086\n")); }) ==
        "[wolfpack.io.parse] wp_m1.dat:3: expected 3 space-separated numbers, got 2");
  CHECK(errorOf([&] { io::readMrclamOdometry(writeTemp("wp_m2.dat", head + "1248444187.100 0.086 0.1\n")); }) ==
        "[wolfpack.io.parse] wp_m2.dat:3: time stamp 1248444187.100 goes back");
  // A repeated stamp is the file's content (the odometry files have a few): read, for the
  // processor to refuse and count.
  CHECK(io::readMrclamOdometry(writeTemp("wp_m3.dat", head + "1248444187.156 0.1 0.1\n")).size() == 2);
  CHECK(errorOf([&] { io::readMrclamMeasurements(writeTemp("wp_m4.dat", "1248444189.599 14.5 3.787 -0.257\n")); }) ==
        "[wolfpack.io.parse] wp_m4.dat:1: field 2 is not an integer: 14.500000");
  CHECK(errorOf([&] { io::readMrclamMeasurements(writeTemp("wp_m5.dat", "1248444189.599 14 0 -0.257\n")); }) ==
        "[wolfpack.io.range] wp_m5.dat:1: range must be > 0, got 0.000000");
  CHECK(errorOf([&] { io::readMrclamMeasurements(writeTemp("wp_m6.dat", "1248444189.599 14 nan -0.257\n")); }) ==
        "[wolfpack.io.parse] wp_m6.dat:1: field 3 is not a finite number: \"nan\"");
  CHECK(errorOf([&] { io::readMrclamBarcodes(writeTemp("wp_m7.dat", "1 5\n2 5\n")); }) ==
        "[wolfpack.io.parse] wp_m7.dat:2: barcode 5 is listed twice");
  CHECK(errorOf([&] { io::readMrclamBarcodes(writeTemp("wp_m8.dat", "1 5\n1 6\n")); }) ==
        "[wolfpack.io.parse] wp_m8.dat:2: subject 1 is listed twice");
  CHECK(errorOf([&] { io::readMrclamLandmarks(writeTemp("wp_m9.dat", "6 0.5 -4.2 0.0 0.1\n")); }) ==
        "[wolfpack.io.range] wp_m9.dat:1: the standard deviations must be > 0");
  CHECK(errorOf([&] { io::readMrclamLandmarks(writeTemp("wp_m10.dat", "6 0.5 -4.2 0.1\n")); }) ==
        "[wolfpack.io.parse] wp_m10.dat:1: expected 5 space-separated numbers, got 4");
  const std::string missing = std::filesystem::temp_directory_path().string() + "/wp_no_such_dataset";
  CHECK(errorOf([&] { io::readMrclam(missing); }) == "[wolfpack.io.file] " + missing + "/Barcodes.dat: cannot open file");
}
