// The Victoria Park reader: the file read whole, and every malformed line named with its file and line.
#include "support/data.hpp"
#include "support/temp_files.hpp"

#include <wolfpack/io/victoria_park.hpp>

#include <catch2/catch.hpp>

#include <string>

using namespace wolfpack;
using test::errorOf;
using test::writeTemp;

TEST_CASE("io: Victoria Park reads whole", "[io][victoria_park]") {
  const io::VictoriaPark vp = io::readVictoriaPark(test::dataPath("victoria_park/victoria_park.txt"));
  REQUIRE(vp.odometry.size() == 6968);
  REQUIRE(vp.sightings.size() == 3640);
  REQUIRE(vp.poses.size() == 6969);
  CHECK(vp.poses[5] == 6);  // "ODOMETRY 4 6": 5 is a landmark
  CHECK(vp.odometry.front().delta == Eigen::Vector3d(0.000985144, -3.63222e-10, -1.54136e-06));
  CHECK(vp.odometry.front().covariance(1, 1) == 4e-06);
  CHECK(vp.sightings.front().pose == 4);
  CHECK(vp.sightings.front().landmark == 5);
  CHECK(vp.sightings.front().p == Eigen::Vector2d(11.5387, -3.2007));
  CHECK(vp.sightings.front().covariance(0, 0) == 0.4);
}

TEST_CASE("io: malformed Victoria Park lines name the file and the line", "[io][victoria_park][bad-input]") {
  const std::string odo = "ODOMETRY 0 1 0.1 0 0 0.0001 0 0 4e-06 0 4e-06\n";
  auto err = [](const std::string& name, const std::string& text) { return errorOf([&] { io::readVictoriaPark(writeTemp(name, text)); }); };
  CHECK(err("wp_v1.txt", odo + "ODOMETRY 1 2 0.1 0 0 0.0001 0 0 4e-06 0\n") ==
        "[wolfpack.io.parse] wp_v1.txt:2: ODOMETRY: expected 11 numbers after the tag, got 10");
  CHECK(err("wp_v2.txt", odo + "ODOMETRY 2 3 0.1 0 0 0.0001 0 0 4e-06 0 4e-06\n") ==
        "[wolfpack.io.parse] wp_v2.txt:2: odometry 2 -> 3: expected 1 -> a larger id (one chain along the poses)");
  CHECK(err("wp_v2b.txt", odo + "ODOMETRY 1 1 0.1 0 0 0.0001 0 0 4e-06 0 4e-06\n") ==
        "[wolfpack.io.parse] wp_v2b.txt:2: odometry 1 -> 1: expected 1 -> a larger id (one chain along the poses)");
  CHECK(err("wp_v3.txt", odo + "LANDMARK 5 3 1 2 0.4 0 0.4\n") ==
        "[wolfpack.io.parse] wp_v3.txt:2: a sighting from pose 5 where the odometry is at pose 1 (a sighting follows its pose's odometry)");
  CHECK(err("wp_v4.txt", odo + "LANDMARK 1 3 1 2 0.4 1 0.4\n") ==
        "[wolfpack.io.range] wp_v4.txt:2: the covariance is not positive definite");
  CHECK(err("wp_v5.txt", odo + "LANDMARK 1 3 1 inf 0.4 0 0.4\n") ==
        "[wolfpack.io.parse] wp_v5.txt:2: field 5 is not a finite number: \"inf\"");
  CHECK(err("wp_v6.txt", odo + "POINT 1 3 1 2\n") == "[wolfpack.io.parse] wp_v6.txt:2: unknown record \"POINT\" (known: ODOMETRY, LANDMARK)");
  CHECK(err("wp_v7.txt", "ODOMETRY 0 1.5 0.1 0 0 0.0001 0 0 4e-06 0 4e-06\n") ==
        "[wolfpack.io.parse] wp_v7.txt:1: field 3 is not an index (an integer >= 0)");
  CHECK(err("wp_v8.txt", "ODOMETRY 0 1e300 0.1 0 0 0.0001 0 0 4e-06 0 4e-06\n") ==  // no cast of it to int
        "[wolfpack.io.parse] wp_v8.txt:1: field 3 is not an index (an integer >= 0)");
}
