// examples/imu_gnss/imu_gnss_soak.cpp — the soak (issue 14): a long simulated flight streamed through
// the imu_gnss estimator, one solve per keyframe, nothing stored per sample, so that what grows is the
// estimator's. Prints every minute of data: resident memory, keyframes, that minute's solve times per
// keyframe (median / p99 / max) and the newest keyframe's position error; then the summary.
//
//   imu_gnss_soak [--seconds 3600] [--imu-rate 1000] [--fix-rate 10] [--params FILE] [--max-growth-mb 2]
//
// Exit 1 when the resident memory grew by more than --max-growth-mb after the first minute (it must
// be flat once the window is full) or a solve failed; 2 on a bad argument.
#include "imu_gnss.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace ig = wolfpack::examples::imu_gnss;

int main(int argc, char** argv) try {
  ig::SoakOptions opt;
  std::string params = WOLFPACK_EXAMPLES_DIR "/imu_gnss/imu_gnss.json";
  double max_growth_mb = 2.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "imu_gnss_soak: %s needs a value\n", a.c_str());
      return 2;
    }
    const char* v = argv[++i];
    if (a == "--seconds") opt.seconds = std::stod(v);
    else if (a == "--imu-rate") opt.imu_rate_hz = std::stod(v);
    else if (a == "--fix-rate") opt.fix_rate_hz = std::stod(v);
    else if (a == "--params") params = v;
    else if (a == "--max-growth-mb") max_growth_mb = std::stod(v);
    else {
      std::fprintf(stderr, "imu_gnss_soak: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (!(opt.seconds >= 60 && opt.imu_rate_hz > 0 && opt.fix_rate_hz > 0 && opt.fix_rate_hz <= opt.imu_rate_hz)) {
    std::fprintf(stderr, "imu_gnss_soak: needs --seconds >= 60 and 0 < --fix-rate <= --imu-rate\n");
    return 2;
  }
  ig::Estimator::Params p = ig::loadParams(params);
  std::get<0>(p.processors).model = wolfpack::motion::Imu<double>(ig::imuModel(params, {}));
  std::printf("imu_gnss_soak: %.0f s of simulated flight, IMU %.0f Hz, fixes %.0f Hz (sigma %.2f m), parameters %s\n",
              opt.seconds, opt.imu_rate_hz, opt.fix_rate_hz, opt.fix_sigma, params.c_str());
  std::printf("  %8s %8s %9s %28s %9s\n", "data [s]", "RSS [MB]", "keyframes", "solve [ms] median/p99/max", "error [m]");
  const std::vector<ig::SoakMinute> minutes = ig::soak(p, opt, [](const ig::SoakMinute& m) {
    std::printf("  %8.0f %8.1f %9zu %10.2f %8.2f %8.2f %9.3f\n", m.t_s, m.rss_mb, m.keyframes, m.solve_ms.median,
                m.solve_ms.p99, m.solve_ms.max, m.error_m);
    std::fflush(stdout);
  });
  double rss_after_first = minutes.front().rss_mb, rss_max = 0, worst_p99 = 0, worst = 0;
  std::size_t failed = 0;
  for (std::size_t i = 0; i < minutes.size(); ++i) {
    failed += minutes[i].failed_solves;
    worst_p99 = std::max(worst_p99, minutes[i].solve_ms.p99);
    worst = std::max(worst, minutes[i].solve_ms.max);
    if (i > 0) rss_max = std::max(rss_max, minutes[i].rss_mb);
  }
  const double growth = minutes.size() > 1 ? rss_max - rss_after_first : 0.0;
  std::printf("  memory after the first minute: %.1f MB, at most %.1f MB later (growth %.2f MB, allowed %.2f)\n",
              rss_after_first, std::max(rss_max, rss_after_first), growth, max_growth_mb);
  std::printf("  solve per keyframe: worst minute's p99 %.2f ms, max %.2f ms; failed solves %zu; final error %.3f m\n",
              worst_p99, worst, failed, minutes.back().error_m);
  return growth > max_growth_mb || failed > 0 ? 1 : 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "imu_gnss_soak: %s\n", e.what());
  return 2;
}
