// examples/mrclam/mrclam.hpp — the paper's planar application on real data (Sec. V-A, issue 12
// item 2): MRCLAM Dataset 6, one robot at a time — its commanded (v, ω) as Odom2dTwist motion held
// forward, its camera's range-bearing sightings of the 15 barcoded landmarks (sightings of the other
// robots are not landmarks here, and are counted), a Huber loss, and three maps: unknown (SLAM),
// known (Landmark_Groundtruth.dat with its σ as priors) and mixed (the even subjects known).
// Online: a marginalizing sliding window, one solve per keyframe; batch: every keyframe kept, the
// growing graph solved every batch_solve_every keyframes and once more at the end.
//
// Declarations only: mrclam_estimator.cpp instantiates the Estimator once; the program and the tests
// link it (target mrclam_estimator).
#pragma once

#include <wolfpack/io/mrclam.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <map>
#include <string>

namespace wolfpack::examples::mrclam {

enum class MapMode { kUnknown, kKnown, kMixed };

struct RunOptions {
  int robot = 1;                    // 1…5
  MapMode map = MapMode::kUnknown;
  bool batch = false;               // false: the JSON's window, a solve per keyframe
  std::size_t batch_solve_every = 50;  // batch: solve the growing graph every that many keyframes (0: only at the end)
  double sigma_range = 0.15;        // [m]
  double sigma_bearing = 0.05;      // [rad]
  std::string params;               // the JSON file (default: mrclam.json next to this file)
  double seconds = 0;               // only the first seconds of the robot's data (0: all)
  bool calibrate = true;            // estimate the range bias c (prior from the JSON); false: c = 0, fixed
};

struct RunResult {
  std::size_t keyframes = 0;
  double ate_rmse = 0, ate_max = 0;          // keyframe positions (as they left the window / batch), no alignment [m]
  double dr_rmse = 0, dr_max = 0;            // dead reckoning from the same start at the same stamps [m]
  double landmark_rmse = 0;                  // the estimated landmarks (not the known ones) [m]
  std::size_t landmarks_estimated = 0;
  std::size_t sightings_used = 0, sightings_of_robots = 0, sightings_unknown_barcode = 0;
  double solve_ms_median = 0, solve_ms_max = 0, seconds_total = 0;
  std::size_t solves = 0, solves_failed = 0;
  Eigen::Vector2d range_bias = Eigen::Vector2d::Zero();  // c = (c₀, c₂) at the end: b(β) = c₀ + c₂ β²
  std::string health;                        // describe(est.health()): every datum per processor
  std::map<std::int64_t, Eigen::Vector3d> trajectory;  // keyframe stamp [ns] → (x, y, θ)
};

/// One robot of the dataset through the Estimator; io::ReadError / params::Error name what is wrong.
RunResult run(const io::MrclamDataset& data, const RunOptions& options);

}  // namespace wolfpack::examples::mrclam
