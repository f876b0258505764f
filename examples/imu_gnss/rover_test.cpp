// The imu_gnss example on canada_planetary_rover (examples/imu_gnss/rover.hpp): the readers (counts,
// axes, malformed lines named by file and line), the first frame made from the data, and the whole
// run with imu_gnss_rover.json. Bounds measured on this machine type, value and margin beside each
// (command: imu_gnss --rover ../shared/data/canada_planetary_rover --params examples/imu_gnss/imu_gnss_rover.json).
#include "imu_gnss.hpp"
#include "rover.hpp"
#include "support/data.hpp"


#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

using namespace wolfpack;
namespace ig = wolfpack::examples::imu_gnss;

namespace {
std::string roverDir() {
  const std::string dir = test::dataPath("canada_planetary_rover");
  static_cast<void>(test::dataPath("canada_planetary_rover/imu_planetary_part2.csv"));
  return dir;
}
double yawDeg(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0)) * 180.0 / 3.14159265358979323846;
}
std::string readError(const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / "wolfpack_rover_imu.csv").string();
  std::ofstream(path) << text;
  std::string what;
  try {
    static_cast<void>(ig::rover::readImu(path));
  } catch (const io::ReadError& e) {
    what = e.what();
  }
  std::filesystem::remove(path);
  return what;
}
}  // namespace

TEST_CASE("imu_gnss rover: malformed IMU lines are reported with file and line", "[example][imu_gnss][rover]") {
  const std::string header = "t_s,wx_rad_s,wy_rad_s,wz_rad_s,ax_m_s2,ay_m_s2,az_m_s2\n";
  CHECK(readError(header + "0,0,0,0,0,0,-9.8\n0.005,0,0,0,0,0\n").find("wolfpack_rover_imu.csv:3: expected 7") != std::string::npos);
  CHECK(readError(header + "0,0,0,0,0,abc,-9.8\n").find("wolfpack_rover_imu.csv:2: field 6") != std::string::npos);
  CHECK(readError(header + "0.01,0,0,0,0,0,-9.8\n0.005,0,0,0,0,0,-9.8\n").find(":3: time stamp 0.005 does not increase") != std::string::npos);
  CHECK(readError("t,a,b\n").find("wolfpack_rover_imu.csv:1: expected the header") != std::string::npos);
  CHECK(readError(header + "0,1,2,3,4,5,6\n").empty());
}

TEST_CASE("imu_gnss rover: the rotation between two directions (the first frame's tilt)", "[example][imu_gnss][rover]") {
  std::mt19937 rng(11);
  std::normal_distribution<double> n;
  auto unit = [&] { return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized(); };
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d a = unit(), b = k < 100 ? unit() : Eigen::Vector3d(-a + 1e-7 * unit()).normalized();
    const Eigen::Quaterniond q = ig::rover::rotationBetween(a, b);
    CHECK(std::abs(q.norm() - 1.0) < 1e-12);
    CHECK((q * a - b).norm() < 1e-6);
    // The smallest such rotation: its angle is the angle between a and b, its axis ⟂ both.
    const double angle = 2.0 * std::atan2(q.vec().norm(), q.w());
    CHECK(std::abs(angle - std::acos(std::clamp(a.dot(b), -1.0, 1.0))) < 1e-6);
    CHECK(std::abs(q.vec().dot(a)) < 1e-6);
  }
  for (const Eigen::Vector3d& a : {Eigen::Vector3d::UnitZ().eval(), Eigen::Vector3d(1, 2, 3).normalized().eval()}) {
    const Eigen::Quaterniond q = ig::rover::rotationBetween(a, -a);  // exactly opposite: a half turn
    CHECK(std::abs(q.norm() - 1.0) < 1e-12);
    CHECK((q * a + a).norm() < 1e-12);
    CHECK(ig::rover::rotationBetween(a, a).angularDistance(Eigen::Quaterniond::Identity()) < 1e-12);
  }
}

TEST_CASE("imu_gnss rover: inputs, axes and the first frame from the data", "[example][imu_gnss][rover]") {
  const ig::Inputs in = ig::planetaryRover(roverDir());
  CHECK(in.imu.size() == 73453);
  CHECK(in.fixes.size() == 7238);
  REQUIRE(in.initial);
  // At rest the body's specific force is up (IMU z down mapped to base_link z up): measured (−0.408, −0.296, 9.801).
  const Eigen::Vector3d f = in.imu.front().u.head<3>();
  CHECK(f.z() > 9.5);
  // The first frame: level to the rest gravity, yaw from the GNSS course, measured −11.0° (±3°: the method's noise).
  CHECK(std::abs(yawDeg(in.initial->q) + 11.0) < 3.0);
  CHECK(in.initial->v.norm() == 0.0);
  CHECK((in.fixes.front().t - in.imu.front().t).seconds() == Approx(4.1).margin(1e-6));  // the clock offset used
  const std::vector<io::TumPose> ref = ig::roverReference(roverDir());
  CHECK(ref.size() == 800);
  // The reference starts within a few metres of the first second of fixes: measured 4.4 m (the fixes' 5 m noise).
  // The reference starts near the mean of the first second of fixes: measured 3.9 m (5 m fix noise, 1 m of driving).
  CHECK((ref.front().T_w_b.translation() - in.initial->p).head<2>().norm() < 10.0);
}

TEST_CASE("imu_gnss rover: the whole run stays on the fixes and near the reference", "[example][imu_gnss][rover]") {
  const ig::Inputs in = ig::planetaryRover(roverDir());
  const ig::Report r = ig::run(in, ig::loadParams(WOLFPACK_EXAMPLES_DIR "/imu_gnss/imu_gnss_rover.json"));
  const ig::RoverFigures f = ig::roverFigures(in, r, ig::roverReference(roverDir()));
  INFO("fix median " << f.fix_median << " rms " << f.fix_rms_enu.transpose() << " ref median " << f.ref_median << " max "
                     << f.ref_max << " heading |.| median " << f.ref_yaw_abs_median_deg);
  CHECK(r.failed_solves == 0);
  CHECK(r.keyframes == 366);                                  // one a second
  CHECK(f.fixes >= 7200);                                     // measured 7238: all joined
  CHECK(f.fix_rms_enu.maxCoeff() < 5.4);                      // measured 5.05 m (U): the data's 5 m noise
  CHECK(f.fix_rms_enu.minCoeff() > 4.5);                      // measured 4.88 m (E)
  CHECK(f.ref_median < 0.8);                                  // measured 0.52 m
  CHECK(f.ref_max < 4.0);                                     // measured 2.80 m
  CHECK(f.ref_yaw_abs_median_deg < 9.0);                      // measured 5.5°
}
