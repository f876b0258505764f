// The io/ headers' "Minimal use" blocks, compiled and run: the text between the markers is the
// header's (cmake/check_doc_snippets.cmake compares them), the checks after it say what it promises.
#include "support/data.hpp"
#include "support/temp_files.hpp"

#include <wolfpack/io/error.hpp>
#include <wolfpack/io/euroc.hpp>
#include <wolfpack/io/g2o.hpp>
#include <wolfpack/io/mrclam.hpp>
#include <wolfpack/io/noise.hpp>
#include <wolfpack/io/player.hpp>
#include <wolfpack/io/victoria_park.hpp>
#include <wolfpack/io/position_fixes.hpp>
#include <wolfpack/io/tum.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace io_docs {
using namespace wolfpack;
const std::string kTum = "# timestamp tx ty tz qx qy qz qw\n1.0 1 2 3 0 0 0 1\n2.0 1.5 2 3 0 0 0.0998334 0.9950042\n";
}  // namespace io_docs

using namespace io_docs;

TEST_CASE("doc snippet: io/euroc.hpp", "[io][docs]") {
  const std::string dir = test::dataPath("euroc_v1_01_easy");
  // doc-snippet: include/wolfpack/io/euroc.hpp
  auto imu = io::readEurocImu(dir + "/mav0/imu0/data.csv");
  auto gt = io::readEurocGroundTruth(dir + "/groundtruth_V1_01_easy_fullstate_20hz.csv");
  io::EurocState x = io::interpolate(gt, imu[100].t);
  // doc-snippet-end
  CHECK(imu.size() > 100);
  CHECK(x.t == imu[100].t);
  CHECK(x.p.allFinite());
}

TEST_CASE("doc snippet: io/tum.hpp and io/error.hpp", "[io][docs]") {
  const std::string dir = std::filesystem::path(test::writeTemp("groundtruth.txt", kTum)).parent_path().string();
  std::vector<io::TumPose> poses{{TimeStamp::fromSeconds(3.0), lie::SE3d::identity()}};
  const TimeStamp t = TimeStamp::fromSeconds(4.0);
  const double x = 1.5, y = -2.0, heading = 2.5;
  // doc-snippet: include/wolfpack/io/tum.hpp
  std::vector<io::TumPose> gt = io::readTum(dir + "/groundtruth.txt");
  Eigen::Vector3d p_w_b = gt[0].T_w_b.translation();
  poses.push_back(io::tumPose(t, lie::SE2d(x, y, heading)));   // a planar robot's: z = 0, yaw about z
  io::writeTum(dir + "/estimate.txt", poses);   // "# timestamp tx ty tz qx qy qz qw" + one line each
  // doc-snippet-end
  CHECK(gt.size() == 2);
  CHECK(p_w_b.isApprox(Eigen::Vector3d(1, 2, 3)));
  const auto back = io::readTum(dir + "/estimate.txt");
  REQUIRE(back.size() == 2);
  CHECK(back[1].T_w_b.translation().z() == 0.0);
  const lie::SE2d planar = io::planarPose(back[1]);
  CHECK(planar.translation().isApprox(Eigen::Vector2d(x, y)));
  CHECK(planar.angle() == Approx(heading).epsilon(1e-14));

  const std::string path = dir + "/wolfpack_no_such_file.txt";
  std::string logged;
  const auto log = [&](const char* what) { logged = what; };
  // doc-snippet: include/wolfpack/io/error.hpp
  try { auto poses = io::readTum(path); } catch (const io::ReadError& e) { log(e.what()); }
  // doc-snippet-end
  CHECK(logged.find("wolfpack_no_such_file.txt") != std::string::npos);
  std::filesystem::remove(dir + "/groundtruth.txt");
  std::filesystem::remove(dir + "/estimate.txt");
}

TEST_CASE("doc snippet: io/position_fixes.hpp", "[io][docs]") {
  const std::string path = std::filesystem::temp_directory_path().string() + "/wolfpack_doc_fixes.csv";
  const std::vector<io::PositionFix> fixes{{TimeStamp::fromSeconds(1.0), Eigen::Vector3d(1, 2, 3), 0.5},
                                           {TimeStamp::fromSeconds(1.2), Eigen::Vector3d(1, 2, 4), 0.5}};
  std::vector<io::EurocState> truth;
  for (int k = 0; k < 20; ++k)  // 1 s at 20 Hz, still
    truth.push_back({TimeStamp::fromSeconds(0.05 * k), Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond::Identity(),
                     Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  const Eigen::Vector3d lever(0.1, 0, 0);
  // doc-snippet: include/wolfpack/io/position_fixes.hpp
  io::writePositionFixes(path, fixes);   // "# t_ns,x,y,z,sigma" + one line each
  std::vector<io::PositionFix> back = io::readPositionFixes(path);   // == fixes
  auto synthesized = io::synthesizeFixes(truth, 5.0, 0.2, lever, 42);   // from a ground truth (t, p, q)
  // doc-snippet-end
  REQUIRE(synthesized.size() == 5);  // 0, 0.2, …, 0.8 s
  CHECK(synthesized[1].t == TimeStamp::fromSeconds(0.2));
  CHECK((synthesized[0].p - Eigen::Vector3d(1.1, 2, 3)).norm() < 1.0);  // antenna + 0.2 m noise
  REQUIRE(back.size() == fixes.size());
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    CHECK(back[i].t == fixes[i].t);
    CHECK(back[i].p == fixes[i].p);
    CHECK(back[i].sigma == fixes[i].sigma);
  }
  std::filesystem::remove(path);
}

TEST_CASE("doc snippet: io/noise.hpp", "[io][docs]") {
  // doc-snippet: include/wolfpack/io/noise.hpp
  std::mt19937 rng(42);
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Vector3d w = io::drawVector<3>(n, rng);   // w[2] drawn first, then w[1], w[0]
  // doc-snippet-end
  std::mt19937 again(42);
  std::normal_distribution<double> m(0.0, 1.0);
  const double first = m(again), second = m(again), third = m(again);
  CHECK(w[2] == first);  // the same numbers on every compiler: the order is the code's
  CHECK(w[1] == second);
  CHECK(w[0] == third);
}

TEST_CASE("doc snippet: io/g2o.hpp", "[io][docs]") {
  const std::string dir = std::filesystem::temp_directory_path().string();
  const std::string path = dir + "/wolfpack_doc_in.g2o", out_path = dir + "/wolfpack_doc_out.g2o";
  std::ofstream(path) << "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0.1\nEDGE_SE2 0 1 1 0 0.1 100 0 0 100 0 400\n";
  std::size_t edges = 0;
  auto use = [&](long from, long to, const Eigen::VectorXd& z, const Eigen::MatrixXd& info) {
    CHECK(from == 0);
    CHECK(to == 1);
    CHECK(z == Eigen::Vector3d(1, 0, 0.1));
    CHECK(info(2, 2) == 400);
    ++edges;
  };
  // doc-snippet: include/wolfpack/io/g2o.hpp
  io::G2oGraph g = io::readG2o(path);                 // g.dim: 2 or 3
  for (const io::G2oEdge& e : g.edges) use(e.from, e.to, e.measurement, e.information);
  io::writeG2o(out_path, g);
  // doc-snippet-end
  CHECK(g.dim == 2);
  CHECK(edges == 1);
  CHECK(io::readG2o(out_path).edges.front().information == g.edges.front().information);
  std::filesystem::remove(path);
  std::filesystem::remove(out_path);
}

TEST_CASE("doc snippet: io/mrclam.hpp", "[io][docs]") {
  const std::string dir = test::dataPath("mrclam_dataset6");
  std::size_t landmark_sightings = 0;
  auto use = [&](int subject, const io::MrclamSighting& s) {
    CHECK(subject >= 6);
    CHECK(s.range > 0);
    ++landmark_sightings;
  };
  // doc-snippet: include/wolfpack/io/mrclam.hpp
  const io::MrclamDataset d = io::readMrclam(dir);          // e.g. ../shared/data/mrclam_dataset6
  for (const io::MrclamSighting& s : d.robots[0].sightings)
    if (auto subject = d.subjectOf(s.barcode); subject && d.isLandmark(*subject)) use(*subject, s);
  // doc-snippet-end
  CHECK(landmark_sightings > 1000);
  CHECK(landmark_sightings < d.robots[0].sightings.size());  // the others are robots
}

TEST_CASE("doc snippet: io/victoria_park.hpp", "[io][docs]") {
  const std::string path = test::dataPath("victoria_park/victoria_park.txt");
  double driven = 0;
  auto use = [&](int from, int to, const Eigen::Vector3d& delta, const Eigen::Matrix3d& covariance) {
    CHECK(to > from);  // the ids between are landmarks
    CHECK(covariance(0, 0) > 0);
    driven += delta.head<2>().norm();
  };
  // doc-snippet: include/wolfpack/io/victoria_park.hpp
  const io::VictoriaPark vp = io::readVictoriaPark(path);   // ../shared/data/victoria_park/victoria_park.txt
  for (const io::VpOdometry& o : vp.odometry) use(o.from, o.to, o.delta, o.covariance);
  // doc-snippet-end
  CHECK(driven > 100.0);
}

TEST_CASE("doc snippet: io/player.hpp", "[io][docs]") {
  io::MrclamRobot robot;
  robot.odometry = {{TimeStamp::fromSeconds(1.0), 0.1, 0.0}, {TimeStamp::fromSeconds(2.0), 0.2, 0.0}};
  robot.sightings = {{TimeStamp::fromSeconds(1.5), 63, 2.0, 0.1}, {TimeStamp::fromSeconds(1.5), 81, 3.0, -0.1}};
  std::vector<std::string> seen;
  auto odometry = [&](const io::MrclamOdometry& o) { seen.push_back("odometry " + std::to_string(o.v)); };
  auto image = [&](std::span<const io::MrclamSighting> s) { seen.push_back("image of " + std::to_string(s.size())); };
  // doc-snippet: include/wolfpack/io/player.hpp
  io::play([&](const auto& x) {
    if constexpr (std::is_same_v<std::decay_t<decltype(x)>, io::MrclamOdometry>) odometry(x);
    else image(x);                                   // std::span<const io::MrclamSighting>
  }, robot.odometry, io::groups(robot.sightings));
  // doc-snippet-end
  CHECK(seen == std::vector<std::string>{"odometry 0.100000", "image of 2", "odometry 0.200000"});
}
