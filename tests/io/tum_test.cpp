// The TUM trajectory reader and writer: real files parse completely (EuRoC's TUM ground truth, the
// planetary rover's comma-separated UTM poses), stamps convert to integer ns exactly, what is written
// reads back bit for bit, and every malformed input is reported with its file and line, word for word.
#include "support/data.hpp"
#include "support/temp_files.hpp"

#include <wolfpack/io/tum.hpp>
#include <wolfpack/io/noise.hpp>

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace wolfpack;

using test::errorOf;
using test::readAll;
using test::writeTemp;

TEST_CASE("io: TUM files of EuRoC V1_01 and of the planetary rover read completely", "[io][tum]") {
  const auto gt = io::readTum(test::dataPath("euroc_v1_01_easy/groundtruth_V1_01_easy_tum_fullrate.txt"));
  CHECK(gt.size() == 28712);  // 28713 lines, one '#' header
  CHECK(gt.front().t.ns() == 1403715274'302140000);
  CHECK(gt.front().T_w_b.translation() == Eigen::Vector3d(0.878612, 2.142470, 0.947262));
  // x y z w in the file; the file's 6 decimals leave the norm 1 ± 1e-6, which reading normalizes.
  const Eigen::Vector4d q_file(-0.828459, -0.058956, -0.553641, 0.060514);
  CHECK((gt.front().T_w_b.coeffs().tail<4>() - q_file.normalized()).norm() < 1e-15);
  CHECK(gt.back().t.ns() == 1403715417'857140000);

  // global-pose-utm.txt: comma-separated, stamps in exponent notation (through a double).
  const auto utm = io::readTum(test::dataPath("canada_planetary_rover/global-pose-utm.txt"));
  CHECK(utm.size() == 800);  // 801 lines, one '#' header
  CHECK(utm.front().T_w_b.translation().x() == 6.254869746265923604e+05);
  CHECK(utm.front().t == TimeStamp::fromSeconds(1.536097411110763073e+09));
  CHECK(utm.front().T_w_b.coeffs()[6] == Approx(9.995046664762348154e-01).epsilon(1e-15));
}

TEST_CASE("io: TUM stamps convert decimal seconds to integer ns exactly", "[io][tum]") {
  const std::string path = writeTemp("wp_tum_stamps.txt",
                                     "1403715273.262142976 0 0 0 0 0 0 1\n"  // 9 decimals: every ns
                                     "1403715273.2621429765 0 0 0 0 0 0 1\n"  // 10th decimal 5: rounds up
                                     "1403715273.2621429784 0 0 0 0 0 0 1\n"  // 10th decimal 4: down
                                     "1403715274 0 0 0 0 0 0 1\n"             // no point
                                     "1403715275.5 0 0 0 0 0 0 1\n");
  const auto poses = io::readTum(path);
  REQUIRE(poses.size() == 5);
  CHECK(poses[0].t.ns() == 1403715273'262142976);
  CHECK(poses[1].t.ns() == 1403715273'262142977);
  CHECK(poses[2].t.ns() == 1403715273'262142978);
  CHECK(poses[3].t.ns() == 1403715274'000000000);
  CHECK(poses[4].t.ns() == 1403715275'500000000);
  // Negative stamps (relative times) and a leading '+'.
  const auto rel = io::readTum(writeTemp("wp_tum_neg.txt", "-0.25 0 0 0 0 0 0 1\n+0.000000001 0 0 0 0 0 0 1\n"));
  REQUIRE(rel.size() == 2);
  CHECK(rel[0].t.ns() == -250'000'000);
  CHECK(rel[1].t.ns() == 1);
}

TEST_CASE("io: TUM write then read gives back every bit", "[io][tum]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<io::TumPose> poses;
  std::int64_t ns = 1'536'097'405'946'920'633;  // Unix time, every nanosecond significant
  for (int k = 0; k < 200; ++k) {
    ns += 1 + static_cast<std::int64_t>(std::abs(u(rng)) * 1e8);
    const Eigen::Vector3d p = wolfpack::io::drawVector<3>(u, rng).cwiseProduct(Eigen::Vector3d(1e6, 1e-7, 1));  // large, tiny, ordinary
    const lie::SO3d R = lie::SO3d::exp(wolfpack::io::drawVector<3>(u, rng) * 3.0);
    poses.push_back({TimeStamp::fromNanoseconds(ns), lie::SE3d(p, R)});
  }
  const std::string path = std::filesystem::temp_directory_path().string() + "/wp_tum_roundtrip.txt";
  io::writeTum(path, poses);
  const auto back = io::readTum(path);
  REQUIRE(back.size() == poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    INFO("pose " << k);
    CHECK(back[k].t == poses[k].t);
    CHECK(back[k].T_w_b.coeffs() == poses[k].T_w_b.coeffs());  // unit-to-rounding quaternions kept as written
  }
  // Writing what was read reproduces the file byte for byte.
  const std::string text1 = readAll(path);
  io::writeTum(path, back);
  CHECK(readAll(path) == text1);
  // A quaternion that is not unit to rounding (6 printed decimals) is normalized on reading.
  const auto six = io::readTum(writeTemp("wp_tum_six.txt", "1 0 0 0 0.707107 0 0 0.707107\n"));
  REQUIRE(six.size() == 1);
  CHECK(std::abs(six[0].T_w_b.coeffs().tail<4>().norm() - 1.0) < 1e-15);
  CHECK(six[0].T_w_b.coeffs()[3] == six[0].T_w_b.coeffs()[6]);
  // The text itself: header, 9-decimal stamp, shortest round-trip numbers.
  std::ostringstream os;
  io::writeTum(os, {{TimeStamp::fromNanoseconds(1'500'000'001), lie::SE3d(Eigen::Vector3d(0.1, -2, 1e-20), lie::SO3d())}});
  CHECK(os.str() == "# timestamp tx ty tz qx qy qz qw\n1.500000001 0.1 -2 1e-20 0 0 0 1\n");
}

TEST_CASE("io: malformed TUM files are reported with file and line", "[io][tum][bad-input]") {
  const std::string header = "# timestamp tx ty tz qx qy qz qw\n";
  const std::string good = "1.0 0.1 0.2 0.3 0 0 0 1\n";
  CHECK(errorOf([&] { io::readTum(writeTemp("wp_tum_short.txt", header + good + "2.0 0.1 0.2 0.3 0 0 1\n")); }) ==
        "[wolfpack.io.parse] wp_tum_short.txt:3: expected 8 space-separated numbers, got 7");
  CHECK(errorOf([&] { io::readTum(writeTemp("wp_tum_long.txt", header + "2.0 0.1 0.2 0.3 0 0 0 1 9\n")); }) ==
        "[wolfpack.io.parse] wp_tum_long.txt:2: expected 8 space-separated numbers, got 9");
  CHECK(errorOf([&] { io::readTum(writeTemp("wp_tum_csv.txt", header + "2.0,0.1,0.2,0.3,0,0,1\n")); }) ==
        "[wolfpack.io.parse] wp_tum_csv.txt:2: expected 8 comma-separated numbers, got 7");
  CHECK(errorOf([&] { io::readTum(writeTemp("wp_tum_text.txt", header + good + "2.0 0.1 abc 0.3 0 0 0 1\n")); }) ==
        "[wolfpack.io.parse] wp_tum_text.txt:3: field 3 is not a finite number: \"abc\"");
  CHECK(errorOf([&] { io::readTum(writeTemp("wp_tum_inf.txt", header + "2.0 0.1 0.2 inf 0 0 0 1\n")); }) ==
        "[wolfpack.io.parse] wp_tum_inf.txt:2: field 4 is not a finite number: \"inf\"");
  CHECK(errorOf([&] { io::readTum(writeTemp("wp_tum_stamp.txt", header + "1.0.0 0.1 0.2 0.3 0 0 0 1\n")); }) ==
        "[wolfpack.io.parse] wp_tum_stamp.txt:2: field 1 is not a time stamp in s: \"1.0.0\"");
  CHECK(errorOf([&] { io::readTum(writeTemp("wp_tum_huge.txt", header + "9300000000 0.1 0.2 0.3 0 0 0 1\n")); }) ==
        "[wolfpack.io.parse] wp_tum_huge.txt:2: field 1 is not a time stamp in s: \"9300000000\"");
  CHECK(errorOf([&] { io::readTum(writeTemp("wp_tum_empty.txt", header + ",0.1,0.2,0.3,0,0,0,1\n")); }) ==
        "[wolfpack.io.parse] wp_tum_empty.txt:2: field 1 is not a time stamp in s: \"\"");
  CHECK(errorOf([&] { io::readTum(writeTemp("wp_tum_order.txt", header + good + "1.000000000 0 0 0 0 0 0 1\n")); }) ==
        "[wolfpack.io.parse] wp_tum_order.txt:3: time stamp 1.000000000 does not increase");
  CHECK(errorOf([&] { io::readTum(writeTemp("wp_tum_quat.txt", header + "1.0 0 0 0 0.5 0 0 0\n")); }) ==
        "[wolfpack.io.parse] wp_tum_quat.txt:2: quaternion qx qy qz qw (fields 5-8) has norm 0.5, expected 1");
  CHECK(errorOf([&] { io::readTum(writeTemp("wp_tum_zero.txt", header + "1.0 0 0 0 0 0 0 0\n")); }) ==
        "[wolfpack.io.parse] wp_tum_zero.txt:2: quaternion qx qy qz qw (fields 5-8) has norm 0, expected 1");
  CHECK(errorOf([&] { io::readTum("/nonexistent/traj.txt"); }) == "[wolfpack.io.file] /nonexistent/traj.txt: cannot open file");
  // Comments (also indented), blank lines, tabs and CRLF are not errors; both separators read alike.
  const auto ok = io::readTum(writeTemp("wp_tum_ok.txt", header + "\n  # note\n1.0\t0.1  0.2 0.3 0 0 0 1\r\n" +
                                                         "2.0, 0.4, 0.5, 0.6, 0, 0, 0, 1\r\n"));
  REQUIRE(ok.size() == 2);
  CHECK(ok[0].T_w_b.translation() == Eigen::Vector3d(0.1, 0.2, 0.3));
  CHECK(ok[1].T_w_b.translation() == Eigen::Vector3d(0.4, 0.5, 0.6));
}

TEST_CASE("io: writing a TUM file refuses what could not be read back", "[io][tum][bad-input]") {
  const lie::SE3d I;
  std::ostringstream os;
  CHECK(errorOf<io::WriteError>([&] {
          io::writeTum(os, {{TimeStamp::fromNanoseconds(2), I}, {TimeStamp::fromNanoseconds(2), I}}, "out.txt");
        }) == "[wolfpack.io.value] out.txt:3: time stamp 0.000000002 does not increase");
  lie::SE3d::Coeffs c = I.coeffs();
  c[1] = std::nan("");
  CHECK(errorOf<io::WriteError>([&] {
          io::writeTum(os, {{TimeStamp::fromNanoseconds(1), lie::SE3d(c, lie::detail::kUnchecked)}}, "out.txt");
        }) == "[wolfpack.io.value] out.txt:2: pose 0 is not finite");
  CHECK(os.str().empty());  // nothing was written by the refused calls
  CHECK(errorOf<io::WriteError>([&] { io::writeTum("/nonexistent/dir/out.txt", {}); }) ==
        "[wolfpack.io.file] /nonexistent/dir/out.txt: cannot create file");
}
