// The differential drive calibrated through the Problem (issue 12, item 4): from a 2 % / 4 % wrong
// start (the JSON's) and from the opposite signs, on the seed it was written with and two others,
// the radii and the track converge to the truth within their reported σ-scale, the antenna's lever
// arm with them, and calibrating is what keeps the track: fixed at the wrong start it drifts.
#include "diff_drive.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace wolfpack::examples::diff_drive;

namespace {
void checkConverged(const Truth& truth, const RunResult& r) {
  for (int k = 0; k < 3; ++k) {
    INFO("calibration " << k << ": start " << r.calib_start[k] << ", end " << r.calib[k] << ", truth " << truth.calib[k]
                        << ", σ " << r.calib_sigma[k]);
    CHECK(std::abs(r.calib_start[k] / truth.calib[k] - 1) > 0.019);  // it did start wrong
    CHECK(std::abs(r.calib[k] / truth.calib[k] - 1) < 0.004);
    CHECK(r.calib_sigma[k] > 0);
    CHECK(std::abs(r.calib[k] - truth.calib[k]) < 4 * r.calib_sigma[k]);
  }
  CHECK((r.lever - truth.lever).norm() < 0.005);
  CHECK(r.position_rmse < 0.01);
  CHECK(r.solves_failed == 0);
}
}  // namespace

TEST_CASE("diff_drive: the calibration converges from the JSON's 2 %/4 % wrong start", "[diff_drive]") {
  const Truth truth;
  RunOptions o;  // diff_drive.json: r_L +2 %, r_R −2 %, b +4 %
  for (std::uint32_t seed : {42u, 7u, 123u}) {
    INFO("seed " << seed);
    o.seed = seed;
    checkConverged(truth, run(truth, o));
  }
}

TEST_CASE("diff_drive: the calibration converges from the opposite 4 %/2 % start", "[diff_drive]") {
  const Truth truth;
  RunOptions o;
  o.set_start = true;
  o.start = Eigen::Vector3d(truth.calib[0] * 0.96, truth.calib[1] * 1.04, truth.calib[2] * 0.98);
  for (std::uint32_t seed : {42u, 7u}) {
    INFO("seed " << seed);
    o.seed = seed;
    checkConverged(truth, run(truth, o));
  }
}

TEST_CASE("diff_drive: a calibration left at the wrong start costs the track", "[diff_drive]") {
  const Truth truth;
  RunOptions calibrated, fixed;
  fixed.fix_calibration = true;
  const RunResult a = run(truth, calibrated), b = run(truth, fixed);
  CHECK(b.calib == b.calib_start);  // not estimated
  CHECK(b.position_rmse > 3 * a.position_rmse);
  CHECK(b.heading_rmse > 3 * a.heading_rmse);
  CHECK(a.dr_final_error > 10.0);  // and dead reckoning with it is metres off
}
