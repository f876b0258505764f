// imu_gnss — the paper's GNSS + IMU application (Sec. V-C): 3D, IMU pre-integration with bias
// tracking, GNSS fixes with the antenna lever arm estimated, a sliding window, Ceres; one solve per
// keyframe. The README's main command runs it with no arguments.
//
// Usage: imu_gnss [options]
//   (no data option)        a built-in simulated 60 s flight (deterministic seeds)
//   --rover DIR             canada_planetary_rover (real IMU + GNSS; use --params imu_gnss_rover.json)
//   --euroc DIR             EuRoC V1_01 (e.g. ../shared/data/euroc_v1_01_easy): the real IMU, fixes
//                           made from the 20 Hz full-state ground truth (see --rate/--sigma/--lever/--seed)
//   --fixes FILE            replay fixes from a CSV `t_ns,x,y,z,sigma` (local ENU frame, metres)
//   --write-fixes FILE      write the fixes used (then --fixes FILE replays this run exactly)
//   --params FILE           parameters (default: imu_gnss.json next to this file)
//   --init truth|json       the first frame's value: the ground truth at the first sample (default
//                           when there is one) or the parameters' first_frame (its sigmas always)
//   --rate HZ --sigma M --lever X,Y,Z --seed N     the synthesized fixes (5 Hz, 0.2 m, (0.12,-0.08,0.10), 42)
//   --outliers FRACTION     replace that share of the fixes by fixes 20 m away
//   --outage START,SECONDS  drop the fixes in [START, START+SECONDS) s after the first fix
//   --bad-data              also send NaN and repeated fixes, NaN and stale IMU samples, IMU gaps
//   --out DIR               write trajectory.tum (keyframes as they left the window), truth.tum,
//                           window.dot (the final window's factor graph) and tree.txt
//   --quiet                 no progress line (there is none when stderr is not a terminal)
//   --nees                  after each solve, the newest keyframe's pose NEES against its covariance
//   --rest on|off           a start at rest gives the first gyro bias prior (default on; none found:
//                           the parameters' prior, said in the output)
//   --backend ceres|eigen|tiny  the Problem with Ceres (default), the same Problem on solver/eigen/'s
//                           back-end, or solver/tiny/'s fixed-capacity window configured from the
//                           same parameters (window 10, lever arm fixed, clean data)
#include "imu_gnss.hpp"
#include "rover.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <unistd.h>  // isatty

using namespace wolfpack;
namespace ig = wolfpack::examples::imu_gnss;

namespace {

struct Cli {
  std::string euroc, rover, fixes_in, fixes_out, params = WOLFPACK_EXAMPLES_DIR "/imu_gnss/imu_gnss.json", out, init;
  ig::FixSynthesis synth;
  ig::Perturbation perturb;
  bool quiet = false;
  bool nees = false;
  std::string rest = "on";
  std::string backend = "ceres";
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "imu_gnss: " << why << "\n(see the usage at the top of examples/imu_gnss/imu_gnss.cpp)\n";
  std::exit(2);
}

Eigen::Vector3d parse3(const std::string& s, const std::string& what) {
  Eigen::Vector3d v;
  char c1 = 0, c2 = 0;
  std::istringstream in(s);
  if (!(in >> v.x() >> c1 >> v.y() >> c2 >> v.z()) || c1 != ',' || c2 != ',') usage(what + " wants X,Y,Z, got \"" + s + "\"");
  return v;
}
double parseNumber(const std::string& s, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !std::isfinite(v)) usage(what + " wants a number, got \"" + s + "\"");
  return v;
}

Cli parse(int argc, char** argv) {
  Cli c;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--euroc") c.euroc = value();
    else if (a == "--rover") c.rover = value();
    else if (a == "--fixes") c.fixes_in = value();
    else if (a == "--write-fixes") c.fixes_out = value();
    else if (a == "--params") c.params = value();
    else if (a == "--out") c.out = value();
    else if (a == "--init") c.init = value();
    else if (a == "--rate") c.synth.rate_hz = parseNumber(value(), a);
    else if (a == "--sigma") c.synth.sigma = parseNumber(value(), a);
    else if (a == "--lever") c.synth.lever = parse3(value(), a);
    else if (a == "--seed") c.synth.seed = static_cast<std::uint32_t>(parseNumber(value(), a));
    else if (a == "--outliers") c.perturb.outlier_fraction = parseNumber(value(), a);
    else if (a == "--outage") {
      const std::string v = value();
      const auto comma = v.find(',');
      if (comma == std::string::npos) usage("--outage wants START,SECONDS, got \"" + v + "\"");
      c.perturb.outage_start = parseNumber(v.substr(0, comma), a);
      c.perturb.outage_seconds = parseNumber(v.substr(comma + 1), a);
    } else if (a == "--bad-data") c.perturb.bad_data = true;
    else if (a == "--quiet") c.quiet = true;
    else if (a == "--nees") c.nees = true;
    else if (a == "--rest") c.rest = value();
    else if (a == "--backend") c.backend = value();
    else usage("unknown option \"" + a + "\"");
  }
  if (!c.init.empty() && c.init != "truth" && c.init != "json") usage("--init wants truth or json, got \"" + c.init + "\"");
  if (c.rest != "on" && c.rest != "off") usage("--rest wants on or off, got \"" + c.rest + "\"");
  if (c.backend != "ceres" && c.backend != "eigen" && c.backend != "tiny")
    usage("--backend wants ceres, eigen or tiny, got \"" + c.backend + "\"");
  if (c.backend == "eigen" && !c.out.empty()) usage("--out writes the Ceres estimator's tree and graph: use --backend ceres");
  if (!(c.synth.rate_hz > 0) || !(c.synth.sigma > 0)) usage("--rate and --sigma must be > 0");
  return c;
}

// The EuRoC full-state ground truth in `dir`: groundtruth_*_fullstate_20hz.csv.
std::string eurocTruthFile(const std::string& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.starts_with("groundtruth_") && n.ends_with("_fullstate_20hz.csv")) return n;
  }
  throw std::runtime_error(dir + ": no groundtruth_*_fullstate_20hz.csv (the 20 Hz full-state ground truth)");
}

void printRefusals(const char* what, const std::map<motion::Status, std::size_t>& m) {
  std::printf("  %-5s refused:", what);
  if (m.empty()) std::printf(" none");
  for (const auto& [s, n] : m) std::printf(" %zu %s", n, std::string(motion::shortName(s)).c_str());
  std::printf("\n");
}

void summary(const ig::Inputs& in, const ig::Report& r, const Cli& cli) {
  std::printf("\n=== imu_gnss: %s ===\n", in.name.c_str());
  std::printf("  data: %.1f s, %zu IMU samples, %zu fixes (%zu outliers injected), %zu keyframes, %zu solves (%zu failed)\n",
              r.data_seconds, r.imu_samples, r.fixes, r.outliers, r.keyframes, r.solves, r.failed_solves);
  if (r.online.n) {
    std::printf("  keyframe position error, online (after its own solve): RMSE %.3f m, max %.3f m (%zu keyframes)\n",
                r.online.rmse(), r.online.max, r.online.n);
    std::printf("  keyframe position error, leaving the window:           RMSE %.3f m, max %.3f m\n", r.at_exit.rmse(), r.at_exit.max);
    std::printf("  heading error: online RMSE %.2f deg, leaving the window RMSE %.2f deg\n", r.online_yaw_deg.rmse(),
                r.at_exit_yaw_deg.rmse());
  }
  if (r.rest && r.rest->applied)
    std::printf("  start at rest: %.2f s; gyro bias prior %+.5f %+.5f %+.5f rad/s, sigma %.5f %.5f %.5f (the rest's mean"
                " fused with the parameters')\n", r.rest->seconds, r.rest->prior_mean.x(), r.rest->prior_mean.y(),
                r.rest->prior_mean.z(), r.rest->prior_sigma.x(), r.rest->prior_sigma.y(), r.rest->prior_sigma.z());
  else if (r.rest)
    std::printf("  no rest prior (the rest at the start: %s, %.2f s): the gyro bias prior is the parameters'\n",
                motion::toString(r.rest->state), r.rest->seconds);
  if (r.outage.n)
    std::printf("  GNSS outage %.0f s: error in it RMSE %.3f m, max %.3f m; in the 20 s after: RMSE %.3f m, max %.3f m\n",
                cli.perturb.outage_seconds, r.outage.rmse(), r.outage.max, r.after_outage.rmse(), r.after_outage.max);
  std::printf("  acc bias  [m/s²]  estimated %+.4f %+.4f %+.4f", r.bias[0], r.bias[1], r.bias[2]);
  if (r.bias_truth) std::printf("   truth %+.4f %+.4f %+.4f", (*r.bias_truth)[0], (*r.bias_truth)[1], (*r.bias_truth)[2]);
  std::printf("\n  gyro bias [rad/s] estimated %+.5f %+.5f %+.5f", r.bias[3], r.bias[4], r.bias[5]);
  if (r.bias_truth) std::printf("   truth %+.5f %+.5f %+.5f", (*r.bias_truth)[3], (*r.bias_truth)[4], (*r.bias_truth)[5]);
  std::printf("\n  lever arm [m]     estimated %+.3f %+.3f %+.3f", r.lever.x(), r.lever.y(), r.lever.z());
  if (r.lever_truth)
    std::printf("   used %+.3f %+.3f %+.3f   error %.3f m", r.lever_truth->x(), r.lever_truth->y(), r.lever_truth->z(),
                (r.lever - *r.lever_truth).norm());
  std::printf("\n");
  if (!r.fix_residuals_m.empty()) {
    const ig::Quantiles q = ig::quantiles(r.fix_residuals_m);
    std::printf("  final window fix residuals: median %.3f m, max %.3f m (%zu fixes)\n", q.median, q.max, q.n);
  }
  if (!r.nees.empty()) {
    // NEES of a consistent estimator: χ²(6) per keyframe (95 % of them in [1.237, 14.449]), its mean
    // over n keyframes within 6 ± 1.96·√(12/n) (independent draws; neighbouring keyframes are not).
    const double n = static_cast<double>(r.nees.size());
    double mean = 0, inside = 0;
    for (double v : r.nees) mean += v / n, inside += (v >= 1.237 && v <= 14.449) / n;
    const double half = 1.96 * std::sqrt(12.0 / n);
    std::printf("  newest keyframe's pose NEES (6 dof): mean %.2f over %zu solves (band of the mean [%.2f, %.2f]); "
                "%.0f %% inside the per-keyframe 95 %% interval [1.24, 14.45]\n",
                mean, r.nees.size(), 6 - half, 6 + half, 100 * inside);
    double ms = 0;  // the RMSE a consistent estimator expects: √(mean of tr Σ_pp)
    for (double v : r.reported_p_sigma) ms += v * v / static_cast<double>(r.reported_p_sigma.size());
    std::printf("  the back-end's own position sigma of the newest keyframe (sqrt tr Sigma_pp): RMS %.3f m"
                " (the online RMSE it expects)\n", std::sqrt(ms));
  }
  std::printf("  solve per keyframe: median %.2f ms, p99 %.2f ms, max %.2f ms\n", r.solve_ms.median, r.solve_ms.p99, r.solve_ms.max);
  std::printf("  IMU process()+state(t): median %.2f us, p99 %.2f us, max %.1f us\n", r.imu_latency_us.median,
              r.imu_latency_us.p99, r.imu_latency_us.max);
  std::printf("  wall %.2f s for %.1f s of data: %.0fx faster than real time\n", r.wall_seconds, r.data_seconds, r.realtimeFactor());
  if (!r.profile.empty()) std::printf("  profile (wall time per call):\n%s", r.profile.c_str());
  std::printf("  data, by processor:\n%s", r.health.c_str());
  printRefusals("IMU", r.refused.imu);
  printRefusals("GNSS", r.refused.gnss);
  std::printf("  IMU gaps: %zu (%zu longer than max_gap: the motion chain restarted); fixes too late for any keyframe: %zu;"
              " outside the IMU's span: %zu\n",
              r.imu_gaps, r.imu_restarts, r.fixes_late, r.fixes_outside_imu);
}

}  // namespace

int main(int argc, char** argv) try {
  const Cli cli = parse(argc, argv);
  ig::Inputs in = !cli.rover.empty() ? ig::planetaryRover(cli.rover)
                 : cli.euroc.empty() ? ig::simulatedFlight(60.0, cli.synth) : ig::euroc(cli.euroc, eurocTruthFile(cli.euroc), cli.synth);
  if (!cli.fixes_in.empty()) {
    in.fixes = io::readPositionFixes(cli.fixes_in);
    if (in.fixes.empty()) throw std::runtime_error(cli.fixes_in + ": no fix in the file (only comments and empty lines)");
    in.lever.reset();  // unknown: someone else's fixes
    in.name += ", fixes from " + cli.fixes_in;
  }
  ig::perturb(in, cli.perturb);
  if (!cli.fixes_out.empty()) io::writePositionFixes(cli.fixes_out, in.fixes);

  ig::RunOptions opt;
  opt.init_from_truth = cli.init.empty() ? !in.truth.empty() : cli.init == "truth";
  opt.perturbation = cli.perturb;
  opt.nees = cli.nees;
  opt.rest_prior = cli.rest == "on";
  const bool show_progress = !cli.quiet && isatty(fileno(stderr));  // a log (CI) gets no \r lines
  if (show_progress)
    opt.progress = [](double f) { std::fprintf(stderr, "\r  %3.0f %%", 100 * f); };
  if (!cli.out.empty()) {
    std::filesystem::create_directories(cli.out);
    opt.at_end = [&](const ig::Estimator& est) {
      std::ofstream tree(cli.out + "/tree.txt");
      ig::printTree(tree, est);
      std::ofstream dot(cli.out + "/window.dot");
      ig::writeDot(dot, est);
    };
  }
  std::printf("imu_gnss: %s; parameters %s; first frame from the %s\n", in.name.c_str(), cli.params.c_str(),
              in.initial ? "data (rover.hpp)" : opt.init_from_truth ? "ground truth" : "parameters");
  const ig::Estimator::Params params = ig::loadParams(cli.params);
  if (in.imu_noise) {  // the data's own figures, each key the parameters name taking precedence
    std::vector<std::string> keys;
    in.imu_noise = ig::imuModel(cli.params, *in.imu_noise, &keys);
    std::string named;
    for (const std::string& k : keys) named += (named.empty() ? "" : ", ") + k;
    std::printf("  IMU model: the data's figures%s%s\n", keys.empty() ? "" : ", from the parameters: ", named.c_str());
  }
  const ig::Report r = cli.backend == "tiny"    ? ig::runTiny(in, params, opt)
                       : cli.backend == "eigen" ? ig::runEigen(in, params, opt)
                                                : ig::run(in, params, opt);
  if (show_progress) std::fprintf(stderr, "\r        \r");
  summary(in, r, cli);
  if (!in.fixes.empty() && r.fixes == 0) {  // e.g. µs stamps read as ns: a run of dead reckoning, not a result
    std::fprintf(stderr, "imu_gnss: none of the %zu fixes lies in the IMU's span [%.3f, %.3f] s: stamps must be integer ns"
                 " on the IMU's clock\n", in.fixes.size(), in.imu.front().t.seconds(), in.imu.back().t.seconds());
    return 3;
  }
  if (!cli.rover.empty()) {  // canada_planetary_rover: no truth; fix residuals and the reference poses
    const ig::RoverFigures f = ig::roverFigures(in, r, ig::roverReference(cli.rover));
    const Eigen::Vector3d& p0 = in.initial->p;
    std::printf("  first frame from the data: p %.2f %.2f %.2f m, yaw %.1f deg\n", p0.x(), p0.y(), p0.z(),
                std::atan2(in.initial->q.toRotationMatrix()(1, 0), in.initial->q.toRotationMatrix()(0, 0)) * 180 / 3.14159265358979);
    std::printf("  fix residuals |z - (p + R l)|, keyframes as they left the window: median %.2f m, p95 %.2f m, max %.2f m"
                " (%zu fixes); rms E/N/U %.2f %.2f %.2f m\n", f.fix_median, f.fix_p95, f.fix_max, f.fixes,
                f.fix_rms_enu.x(), f.fix_rms_enu.y(), f.fix_rms_enu.z());
    std::printf("  distance to the reference poses (global-pose-utm.txt in ENU): median %.2f m (horizontal %.2f m), max %.2f m,"
                " last %.2f m (%zu keyframes); heading minus the reference's: median %+.1f deg, |.| median %.1f deg\n",
                f.ref_median, f.ref_horizontal_median, f.ref_max, f.ref_final, f.keyframes, f.ref_yaw_median_deg, f.ref_yaw_abs_median_deg);
  }
  if (!cli.out.empty()) {
    io::writeTum(cli.out + "/trajectory.tum", ig::tumOf(r));
    if (!in.truth.empty()) {
      std::vector<io::TumPose> truth;
      for (const auto& [ns, e] : r.trajectory) {
        const io::EurocState x = io::interpolate(in.truth, TimeStamp::fromNanoseconds(ns));
        truth.push_back({x.t, lie::SE3d(x.p, x.q)});
      }
      io::writeTum(cli.out + "/truth.tum", truth);
    }
    std::printf("  wrote %s/{trajectory.tum, truth.tum, tree.txt, window.dot}\n", cli.out.c_str());
  }
  return r.failed_solves == 0 ? 0 : 1;
} catch (const std::exception& e) {
  std::cerr << "imu_gnss: " << e.what() << '\n';
  return 2;
}
