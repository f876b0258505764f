// examples/victoria_park/victoria_park.hpp — Victoria Park (issue 12, item 3): a car's odometry and
// laser-extracted tree landmarks (association given), end to end online with a marginalizing window.
// Declarations only: victoria_park_estimator.cpp instantiates the Estimator once.
#pragma once

#include <wolfpack/io/victoria_park.hpp>

#include <cstddef>
#include <string>

namespace wolfpack::examples::victoria_park {

struct RunOptions {
  std::string params;        // JSON (default: victoria_park.json next to this file)
  double pose_period = 0.1;  // [s] the stamps the poses are given (the file has none)
  std::string dot;           // write the final window's factor graph there (Graphviz DOT), if not empty
  std::size_t max_poses = 0; // only the first poses (0: all)
};

struct RunResult {
  std::size_t poses = 0, keyframes = 0, sightings = 0, landmarks = 0;
  std::size_t solves = 0, solves_failed = 0;
  double final_chi2 = 0;                 // 2 × the last solve's cost (its window, whitened)
  double final_residuals = 0;            // residual blocks in that solve
  double seconds = 0, solve_ms_median = 0, solve_ms_max = 0;
  double odometry_length = 0;            // [m] the distance driven, by the odometry
  std::string health;
};

RunResult run(const io::VictoriaPark& data, const RunOptions& options);

}  // namespace wolfpack::examples::victoria_park
