// diff_drive — a differential drive calibrated while it runs (the paper's Sec. V-B, issue 12 item 4):
// simulated wheel encoders (100 Hz) and a planar GNSS antenna (5 Hz, σ 2 cm) at an unknown lever arm;
// the wheel radii and track start 2 % / 4 % wrong (diff_drive.json) and are estimated.
//
// Usage: diff_drive [--seconds S] [--seed N] [--start rL,rR,b] [--fixed] [--params FILE]
//   --fixed   keep the calibration at its start (what calibrating buys)
#include "diff_drive.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace dd = wolfpack::examples::diff_drive;

int main(int argc, char** argv) try {
  dd::Truth truth;
  dd::RunOptions o;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> std::string { return k + 1 < argc ? argv[++k] : std::string(); };
    if (a == "--seconds") o.seconds = std::atof(value().c_str());
    else if (a == "--seed") o.seed = static_cast<std::uint32_t>(std::atol(value().c_str()));
    else if (a == "--params") o.params = value();
    else if (a == "--fixed") o.fix_calibration = true;
    else if (a == "--start") {
      o.set_start = true;
      if (std::sscanf(value().c_str(), "%lf,%lf,%lf", &o.start[0], &o.start[1], &o.start[2]) != 3) {
        std::fprintf(stderr, "diff_drive: --start takes rL,rR,b\n");
        return 2;
      }
    } else {
      std::fprintf(stderr, "diff_drive: unknown argument %s\nusage: diff_drive [--seconds S] [--seed N] [--start rL,rR,b] [--fixed] [--params FILE]\n", a.c_str());
      return 2;
    }
  }
  const dd::RunResult r = dd::run(truth, o);
  std::printf("calibration (r_L, r_R, b) [m]:\n  truth  %.5f %.5f %.5f\n  start  %.5f %.5f %.5f\n  end    %.5f %.5f %.5f"
              "  (σ %.1e %.1e %.1e)\n", truth.calib[0], truth.calib[1], truth.calib[2], r.calib_start[0], r.calib_start[1],
              r.calib_start[2], r.calib[0], r.calib[1], r.calib[2], r.calib_sigma[0], r.calib_sigma[1], r.calib_sigma[2]);
  std::printf("  error  %+.3f %% %+.3f %% %+.3f %%\n", 100 * (r.calib[0] / truth.calib[0] - 1), 100 * (r.calib[1] / truth.calib[1] - 1),
              100 * (r.calib[2] / truth.calib[2] - 1));
  std::printf("lever arm: truth %.3f %.3f, end %.3f %.3f m\n", truth.lever[0], truth.lever[1], r.lever[0], r.lever[1]);
  std::printf("keyframes %zu, position RMSE %.4f m (max %.4f), heading RMSE %.4f rad; dead reckoning with the start "
              "calibration ends %.2f m off\n", r.keyframes, r.position_rmse, r.position_max, r.heading_rmse, r.dr_final_error);
  std::printf("%s", r.health.c_str());
  return r.solves_failed ? 1 : 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "diff_drive: %s\n", e.what());
  return 2;
}
