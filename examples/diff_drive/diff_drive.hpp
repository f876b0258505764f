// examples/diff_drive/diff_drive.hpp — the paper's second application (Sec. V-B, issue 12 item 4): a
// differential-drive robot whose wheel radii and track are calibrated while it runs, through the
// Problem: DiffDriveProcessor (wheel angle increments, static calibration c = (r_L, r_R, b)) and a
// planar GNSS antenna at an unknown lever arm (GnssPlanarFixProcessor), a marginalizing window.
//
// The drive is simulated with known truth: speed and yaw rate vary so that both wheel-speed ratios
// (left faster, right faster) and straight runs occur — with one ratio only, r_L, r_R and b are not
// separable. Declarations only: diff_drive_estimator.cpp instantiates the Estimator once.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace wolfpack::examples::diff_drive {

struct Truth {
  Eigen::Vector3d calib{0.100, 0.102, 0.50};  // r_L, r_R [m], b [m]
  Eigen::Vector2d lever{0.30, -0.10};         // the antenna in the body [m]
};

struct RunOptions {
  double seconds = 180;
  double wheel_rate_hz = 100, fix_rate_hz = 5;
  double fix_sigma = 0.02;                     // [m], RTK-like
  double wheel_noise = 1e-4;                   // encoder increment variance per rad turned [rad²/rad]
  std::uint32_t seed = 42;
  std::string params;                          // JSON (default: diff_drive.json next to this file)
  bool set_start = false;                      // replace the JSON's calibration guess by `start`
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  bool fix_calibration = false;                // c fixed at its guess (what calibrating buys)
};

struct RunResult {
  Eigen::Vector3d calib_start = Eigen::Vector3d::Zero(), calib = Eigen::Vector3d::Zero();
  Eigen::Vector3d calib_sigma = Eigen::Vector3d::Zero();  // from the back-end's covariance at the end
  Eigen::Vector2d lever = Eigen::Vector2d::Zero();
  double position_rmse = 0, position_max = 0;  // keyframes as they left the window [m]
  double heading_rmse = 0;                     // [rad]
  double dr_final_error = 0;                   // dead reckoning with the calibration guess, at the end [m]
  std::size_t keyframes = 0, solves = 0, solves_failed = 0;
  std::string health;
};

RunResult run(const Truth& truth, const RunOptions& options);

}  // namespace wolfpack::examples::diff_drive
