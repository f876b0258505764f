// mrclam — MRCLAM Dataset 6, each robot: odometry + range-bearing landmark SLAM (issue 12, item 2).
//
// Usage: mrclam [--robot 1…5|all] [--map unknown|known|mixed] [--batch] [--seconds S]
//               [--no-calibration] [--params FILE] [--data DIR] [--trajectory PREFIX]
//   --no-calibration   the range bias b(β) = c₀ + c₂ β² fixed at 0 instead of estimated
//   --data DIR   the dataset (default WOLFPACK_DATA_DIR/mrclam_dataset6)
//   --trajectory PREFIX   write each robot's keyframe trajectory as TUM (PREFIX<robot>.tum: z = 0, yaw
//                         about z), for evo or any TUM tool
// Prints per robot: keyframes, keyframe ATE RMSE / max against the Vicon ground truth (no
// alignment), dead reckoning's, the estimated landmarks' RMSE, the solve time, what was not used
// (sightings of robots and unknown barcodes; every processor's refusals and drops: est.health()).
#include "mrclam.hpp"

#include "../common/data_dir.hpp"

#include <wolfpack/io/tum.hpp>
#include <wolfpack/lie/se2.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

namespace mr = wolfpack::examples::mrclam;

namespace {
int usage(const std::string& why) {
  std::fprintf(stderr, "mrclam: %s\nusage: mrclam [--robot 1..5|all] [--map unknown|known|mixed] [--batch] [--seconds S] "
                       "[--params FILE] [--data DIR] [--trajectory PREFIX]\n", why.c_str());
  return 2;
}
}  // namespace

int main(int argc, char** argv) try {
  mr::RunOptions o;
  std::vector<int> robots{1, 2, 3, 4, 5};
  std::string dir, trajectory;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> std::string { return k + 1 < argc ? argv[++k] : std::string(); };
    if (a == "--robot") {
      const std::string v = value();
      if (v == "all") continue;
      if (v.size() != 1 || v[0] < '1' || v[0] > '5') return usage("--robot takes 1…5 or all, got \"" + v + "\"");
      robots = {v[0] - '0'};
    } else if (a == "--map") {
      const std::string v = value();
      if (v == "unknown") o.map = mr::MapMode::kUnknown;
      else if (v == "known") o.map = mr::MapMode::kKnown;
      else if (v == "mixed") o.map = mr::MapMode::kMixed;
      else return usage("--map takes unknown, known or mixed, got \"" + v + "\"");
    } else if (a == "--batch") {
      o.batch = true;
    } else if (a == "--batch-solve-every") {
      o.batch_solve_every = static_cast<std::size_t>(std::atol(value().c_str()));
    } else if (a == "--seconds") {
      o.seconds = std::atof(value().c_str());
    } else if (a == "--params") {
      o.params = value();
    } else if (a == "--data") {
      dir = value();
    } else if (a == "--trajectory") {
      trajectory = value();
      if (trajectory.empty()) return usage("--trajectory takes a file prefix");
    } else if (a == "--no-calibration") {
      o.calibrate = false;
    } else {
      return usage("unknown argument " + a);
    }
  }
  if (dir.empty()) dir = wolfpack::examples::dataDir() + "/mrclam_dataset6";
  const wolfpack::io::MrclamDataset data = wolfpack::io::readMrclam(dir);
  std::printf("%-5s %9s %9s %9s %9s %9s %10s %4s %9s %9s %7s %7s %6s\n", "robot", "keyframes", "ATE rmse", "ATE max",
              "DR rmse", "DR max", "lm rmse", "lms", "solve ms", "max ms", "used", "robots", "failed");
  int status = 0;
  for (int robot : robots) {
    o.robot = robot;
    const mr::RunResult r = mr::run(data, o);
    std::printf("%-5d %9zu %9.3f %9.3f %9.3f %9.3f %10.3f %4zu %9.2f %9.1f %7zu %7zu %6zu\n", robot, r.keyframes,
                r.ate_rmse, r.ate_max, r.dr_rmse, r.dr_max, r.landmark_rmse, r.landmarks_estimated, r.solve_ms_median,
                r.solve_ms_max, r.sightings_used, r.sightings_of_robots, r.solves_failed);
    if (r.sightings_unknown_barcode) std::printf("      %zu sightings of barcodes not in Barcodes.dat\n", r.sightings_unknown_barcode);
    if (o.calibrate) std::printf("      range bias b(bearing) = %+.3f %+.3f bearing^2 m\n", r.range_bias[0], r.range_bias[1]);
    std::printf("%s", r.health.c_str());  // what each processor did not use, and why
    if (!trajectory.empty()) {
      std::vector<wolfpack::io::TumPose> poses;
      for (const auto& [ns, x] : r.trajectory)
        poses.push_back(wolfpack::io::tumPose(wolfpack::TimeStamp::fromNanoseconds(ns), wolfpack::lie::SE2d(x[0], x[1], x[2])));
      const std::string path = trajectory + std::to_string(robot) + ".tum";
      wolfpack::io::writeTum(path, poses);
      std::printf("      %zu keyframe poses written to %s\n", poses.size(), path.c_str());
    }
    if (r.solves_failed) status = 1;
  }
  return status;
} catch (const std::exception& e) {
  std::fprintf(stderr, "mrclam: %s\n", e.what());
  return 2;
}
