// victoria_park — Victoria Park end to end online (issue 12, item 3): odometry and tree landmarks
// (association given) through a marginalizing window; prints the landmark count, the final window's
// χ², the times, and writes the final window's factor graph.
//
// Usage: victoria_park [--data FILE] [--out graph.dot] [--params FILE] [--poses N]
#include "victoria_park.hpp"

#include "../common/data_dir.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace vp = wolfpack::examples::victoria_park;

int main(int argc, char** argv) try {
  vp::RunOptions o;
  std::string file;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> std::string { return k + 1 < argc ? argv[++k] : std::string(); };
    if (a == "--data") file = value();
    else if (a == "--out") o.dot = value();
    else if (a == "--params") o.params = value();
    else if (a == "--poses") o.max_poses = static_cast<std::size_t>(std::atol(value().c_str()));
    else {
      std::fprintf(stderr, "victoria_park: unknown argument %s\nusage: victoria_park [--data FILE] [--out graph.dot] [--params FILE] [--poses N]\n", a.c_str());
      return 2;
    }
  }
  if (file.empty()) file = wolfpack::examples::dataDir() + "/victoria_park/victoria_park.txt";
  const vp::RunResult r = vp::run(wolfpack::io::readVictoriaPark(file), o);
  std::printf("poses %zu (%.0f m driven), keyframes %zu, sightings %zu, landmarks %zu\n", r.poses, r.odometry_length,
              r.keyframes, r.sightings, r.landmarks);
  std::printf("final window: chi2 %.2f over %.0f residual blocks; %zu solves (%zu failed), median %.2f ms, max %.1f ms; "
              "%.2f s in all\n", r.final_chi2, r.final_residuals, r.solves, r.solves_failed, r.solve_ms_median,
              r.solve_ms_max, r.seconds);
  if (!o.dot.empty()) std::printf("final window's factor graph: %s\n", o.dot.c_str());
  std::printf("%s", r.health.c_str());
  return r.solves_failed ? 1 : 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "victoria_park: %s\n", e.what());
  return 2;
}
