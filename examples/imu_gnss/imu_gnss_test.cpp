// The imu_gnss example's runs, with bounds measured on this machine type (each bound's measured
// value and margin beside it; commands in the session note): the simulated default flight, and
// EuRoC V1_01 (real IMU, fixes from the ground truth: 5 Hz, σ = 0.2 m, lever arm (0.12, −0.08, 0.10)
// m, seed 42) clean, with 5 % gross outliers, and with a 20 s outage plus bad data.
#include "imu_gnss.hpp"
#include "support/data.hpp"
#include "support/temp_files.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

using namespace wolfpack;
namespace ig = wolfpack::examples::imu_gnss;

namespace {
ig::Estimator::Params defaults() { return ig::loadParams(WOLFPACK_EXAMPLES_DIR "/imu_gnss/imu_gnss.json"); }

ig::Inputs eurocV101() {
  const std::string dir = test::dataPath("euroc_v1_01_easy");
  return ig::euroc(dir, "groundtruth_V1_01_easy_fullstate_20hz.csv");
}

Eigen::Vector3d accError(const ig::Report& r) { return r.bias.head<3>() - r.bias_truth->head<3>(); }
Eigen::Vector3d gyroError(const ig::Report& r) { return r.bias.tail<3>() - r.bias_truth->tail<3>(); }
}  // namespace

TEST_CASE("imu_gnss: the simulated default flight tracks the truth and the biases", "[example][imu_gnss]") {
  const ig::Report r = ig::run(ig::simulatedFlight(), defaults());
  INFO("online " << r.online.rmse() << " at exit " << r.at_exit.rmse() << " acc " << accError(r).transpose()
                 << " gyro " << gyroError(r).transpose());
  CHECK(r.failed_solves == 0);
  CHECK(r.keyframes == 301);              // a keyframe per fix (5 Hz, 60 s) and the first
  CHECK(r.online.rmse() < 0.25);          // measured 0.164 m
  CHECK(r.at_exit.rmse() < 0.13);         // measured 0.061 m (fix σ 0.2 m; 0.089 m fixing the oldest)
  CHECK(r.at_exit_yaw_deg.rmse() < 2.0);  // measured 0.78°
  CHECK(accError(r).norm() < 0.05);       // measured 0.030 m/s² (x; 0.015 fixing the oldest)
  CHECK(gyroError(r).norm() < 0.005);     // measured 0.0004 rad/s
  REQUIRE(r.rest);                        // it takes off at once: no rest, the parameters' prior
  CHECK(r.rest->state == motion::RestState::kTooShort);
}

// Issue 11: is the reported covariance honest? The newest keyframe's pose error against its own
// covariance (NEES, 6 dof) is χ²(6) for a consistent estimator: 95 % of keyframes inside
// [1.24, 14.45], mean 6. Measured (seeds 42, 7, 123): mean 5.71, 6.30, 6.44, inside 96, 95, 97 %;
// with "oldest": "fix" 11.5 and 68 % (overconfident: the information before the window is dropped
// while its anchor is fixed). Consecutive keyframes are correlated, so the mean's band is wider
// than the independent 6 ± 0.39; the bounds below are the per-keyframe interval's.
TEST_CASE("imu_gnss: the marginalizing window's covariance is consistent (NEES)", "[example][imu_gnss]") {
  ig::RunOptions opt;
  opt.nees = true;
  const ig::Report r = ig::run(ig::simulatedFlight(), defaults(), opt);
  REQUIRE(r.nees.size() == 300);
  double mean = 0, inside = 0;
  for (double v : r.nees) mean += v / 300.0, inside += (v >= 1.237 && v <= 14.449) / 300.0;
  INFO("NEES mean " << mean << ", inside the 95 % interval " << inside);
  CHECK(inside >= 0.90);  // not overconfident
  CHECK(inside <= 0.99);  // nor inflated
  CHECK(mean > 5.0);
  CHECK(mean < 7.2);
  // The error it reports is the error it makes: the RMS of √tr Σ_pp against the online RMSE.
  REQUIRE(r.reported_p_sigma.size() == 300);
  double ms = 0;
  for (double v : r.reported_p_sigma) ms += v * v / 300.0;
  INFO("reported " << std::sqrt(ms) << " m, online RMSE " << r.online.rmse() << " m");
  CHECK(std::abs(std::sqrt(ms) / r.online.rmse() - 1) < 0.1);  // measured 0.161 / 0.164 m
}

TEST_CASE("imu_gnss: fixes written to CSV replay the run exactly", "[example][imu_gnss]") {
  ig::Inputs in = ig::simulatedFlight(20.0);
  const ig::Report first = ig::run(in, defaults());
  const std::string path = std::filesystem::temp_directory_path().string() + "/wp_imu_gnss_fixes.csv";
  io::writePositionFixes(path, in.fixes);
  in.fixes = io::readPositionFixes(path);
  const ig::Report replay = ig::run(in, defaults());
  REQUIRE(replay.trajectory.size() == first.trajectory.size());
  for (auto a = first.trajectory.begin(), b = replay.trajectory.begin(); a != first.trajectory.end(); ++a, ++b) {
    CHECK(a->first == b->first);
    CHECK(a->second.p == b->second.p);  // bit for bit
  }
  CHECK(replay.bias == first.bias);
}

// --rate 1e10 hung (the period rounded to 0 ns and the grid never advanced); 1e9 Hz stepped the grid
// one nanosecond at a time. A zero period is refused by name; any other rate takes one step per fix.
TEST_CASE("imu_gnss: fix synthesis refuses a zero period and jumps the grid at any rate", "[example][imu_gnss]") {
  const ig::Inputs in = ig::simulatedFlight(5.0);
  ig::FixSynthesis s;
  s.rate_hz = 1e10;
  CHECK_THROWS_WITH(ig::synthesizeFixes(in.truth, s), Catch::Contains("period of at least 1 ns"));
  s.rate_hz = 0.0;
  CHECK_THROWS_WITH(ig::synthesizeFixes(in.truth, s), Catch::Contains("must be > 0"));
  s.rate_hz = 1e9;  // every truth stamp is a fix
  CHECK(ig::synthesizeFixes(in.truth, s).size() == in.truth.size());
  s.rate_hz = 1e-10;  // a period of 317 years saturates: the first truth stamp only
  CHECK(ig::synthesizeFixes(in.truth, s).size() == 1);
  s.rate_hz = 5.0;
  CHECK(ig::synthesizeFixes(in.truth, s).size() == in.fixes.size());  // the grid of the flight itself
}

TEST_CASE("imu_gnss: EuRoC V1_01, clean and with 5 % outliers", "[example][imu_gnss][data]") {
  ig::Inputs in = eurocV101();
  const ig::Report clean = ig::run(in, defaults());
  INFO("online " << clean.online.rmse() << " at exit " << clean.at_exit.rmse() << " acc "
                 << accError(clean).transpose() << " gyro " << gyroError(clean).transpose());
  CHECK(clean.failed_solves == 0);
  CHECK(clean.fixes == 724);
  CHECK(clean.online.rmse() < 0.25);       // measured 0.160 m (GTSAM iSAM2, such inputs: ~0.16 m)
  CHECK(clean.at_exit.rmse() < 0.18);      // measured 0.081 m (iSAM2 smoothed: ~0.08 m)
  CHECK(clean.at_exit.max < 0.35);         // measured 0.175 m
  CHECK(accError(clean).norm() < 0.15);    // measured 0.065 m/s² (z is the weak axis)
  CHECK(gyroError(clean).norm() < 0.03);   // measured 0.0007 rad/s (0.015 fixing the oldest)
  CHECK(std::abs(gyroError(clean).z()) < 0.01);  // measured 0.0005 rad/s
  // The heading: the 5.06 s rest at the start gives the gyro bias about gravity, which nothing else
  // observes before the drone moves (without it: 9.05° online, 4.45° leaving).
  REQUIRE(clean.rest);
  CHECK(clean.rest->state == motion::RestState::kRest);
  CHECK(clean.rest->applied);
  CHECK(clean.rest->seconds > 4.5);               // measured 5.06 s; it lifts off at 5.2 s
  CHECK(clean.online_yaw_deg.rmse() < 3.0);       // measured 1.47°
  CHECK(clean.at_exit_yaw_deg.rmse() < 3.0);      // measured 1.37°

  ig::Perturbation outliers_5;
  outliers_5.outlier_fraction = 0.05;
  ig::perturb(in, outliers_5);
  REQUIRE(in.outliers == 36);
  const ig::Report outliers = ig::run(in, defaults());
  INFO("with outliers: online " << outliers.online.rmse() << " at exit " << outliers.at_exit.rmse());
  CHECK(outliers.at_exit.rmse() < 1.5 * clean.at_exit.rmse());  // the issue's bound; measured ×1.04
  CHECK(outliers.online.rmse() < 1.5 * clean.online.rmse());    // measured ×1.14
}

// Issue 11: the fixed-capacity back-end (solver/tiny/) on the same inputs and parameters as the
// Problem on Ceres, window 10: the same estimate (the same factors, both marginalizing), and what it
// cannot do is refused by name.
TEST_CASE("imu_gnss: EuRoC V1_01, window 10, the tiny back-end gives the Ceres back-end's estimate", "[example][imu_gnss][data]") {
  const ig::Inputs in = eurocV101();
  ig::Estimator::Params p = defaults();
  CHECK_THROWS_WITH(ig::runTiny(in, p), Catch::Contains("window must be 10"));
  p.manager.window = 10;
  const ig::Report ceres = ig::run(in, p), tiny = ig::runTiny(in, p);
  INFO("ceres " << ceres.online.rmse() << " / " << ceres.at_exit.rmse() << " / " << ceres.online_yaw_deg.rmse()
                << ", tiny " << tiny.online.rmse() << " / " << tiny.at_exit.rmse() << " / " << tiny.online_yaw_deg.rmse());
  CHECK(tiny.failed_solves == 0);
  CHECK(tiny.keyframes == ceres.keyframes);  // 724: one per fix
  CHECK(std::abs(tiny.online.rmse() - ceres.online.rmse()) < 1e-3);          // measured 0.16118 / 0.16112 m
  CHECK(std::abs(tiny.at_exit.rmse() - ceres.at_exit.rmse()) < 1e-3);        // 0.08097 / 0.08097 m
  CHECK(std::abs(tiny.online_yaw_deg.rmse() - ceres.online_yaw_deg.rmse()) < 0.05);  // 1.4534 / 1.4534°
  CHECK((tiny.bias - ceres.bias).norm() < 1e-3);
  CHECK(tiny.health.find("724 of 724 fixes used") != std::string::npos);
  ig::RunOptions bad;
  bad.perturbation.bad_data = true;
  CHECK_THROWS_WITH(ig::runTiny(in, p, bad), Catch::Contains("clean streams only"));
  p.manager.oldest = OldestPolicy::kFix;
  CHECK_THROWS_WITH(ig::runTiny(in, p), Catch::Contains("must be marginalized"));
}

// Issue 11: the same Problem on the Eigen back-end (solver/eigen/), window 10: the same estimate as
// on Ceres — clean, and with bad data and the lever arm estimated from 0 (what the tiny window
// refuses: EigenBackend is a back-end of the Problem, so everything the Problem does, it does).
TEST_CASE("imu_gnss: EuRoC V1_01, window 10, the Eigen back-end gives the Ceres back-end's estimate", "[example][imu_gnss][data]") {
  const ig::Inputs in = eurocV101();
  ig::Estimator::Params p = defaults();
  p.manager.window = 10;
  const ig::Report ceres = ig::run(in, p), eigen = ig::runEigen(in, p);
  INFO("ceres " << ceres.online.rmse() << " / " << ceres.at_exit.rmse() << " / " << ceres.online_yaw_deg.rmse()
                << ", eigen " << eigen.online.rmse() << " / " << eigen.at_exit.rmse() << " / " << eigen.online_yaw_deg.rmse());
  CHECK(eigen.failed_solves == 0);
  CHECK(eigen.keyframes == ceres.keyframes);
  CHECK(std::abs(eigen.online.rmse() - ceres.online.rmse()) < 1e-4);          // measured 0.161119 / 0.161120 m
  CHECK(std::abs(eigen.at_exit.rmse() - ceres.at_exit.rmse()) < 1e-4);        // 0.0809656 / 0.0809654 m
  CHECK(std::abs(eigen.online_yaw_deg.rmse() - ceres.online_yaw_deg.rmse()) < 0.01);  // 1.45337 / 1.45336°
  CHECK((eigen.bias - ceres.bias).norm() < 1e-4);

  ig::Estimator::Params cal = ig::loadParams(WOLFPACK_EXAMPLES_DIR "/imu_gnss/imu_gnss_calibrate.json");
  cal.manager.window = 10;
  ig::RunOptions bad;
  bad.perturbation.bad_data = true;
  const ig::Report ceres_cal = ig::run(in, cal, bad), eigen_cal = ig::runEigen(in, cal, bad);
  INFO("lever arm: ceres " << ceres_cal.lever.transpose() << ", eigen " << eigen_cal.lever.transpose());
  CHECK(eigen_cal.failed_solves == 0);
  CHECK(eigen_cal.refused.imu == ceres_cal.refused.imu);
  CHECK(eigen_cal.refused.gnss == ceres_cal.refused.gnss);
  CHECK((eigen_cal.lever - ceres_cal.lever).norm() < 1e-3);
  CHECK(std::abs(eigen_cal.online.rmse() - ceres_cal.online.rmse()) < 1e-3);
  ig::RunOptions at_end;
  at_end.at_end = [](const ig::Estimator&) {};
  CHECK_THROWS_WITH(ig::runEigen(in, p, at_end), Catch::Contains("at_end takes the Ceres Estimator only"));
}

TEST_CASE("imu_gnss: EuRoC V1_01 through a 20 s outage, with bad data counted", "[example][imu_gnss][data]") {
  ig::Inputs in = eurocV101();
  ig::Perturbation p;
  p.outage_start = 60.0;
  p.outage_seconds = 20.0;
  p.bad_data = true;
  ig::perturb(in, p);
  ig::RunOptions opt;
  opt.perturbation = p;
  const ig::Report r = ig::run(in, defaults(), opt);
  INFO("outage " << r.outage.rmse() << " / " << r.outage.max << ", after " << r.after_outage.rmse());
  CHECK(r.failed_solves == 0);
  CHECK(r.fixes == 624);                  // 100 fixes fall in the outage
  CHECK(r.outage.n == 40);                // the IMU's keyframes every 0.5 s carry the estimate through it
  CHECK(r.outage.max < 3.0);              // measured 0.59 m: IMU alone for 20 s, smoothed once fixes return
  CHECK(r.after_outage.rmse() < 0.25);    // measured 0.106 m: recovered
  // Every bad datum is refused with its status and counted (run()'s schedule: 14 IMU NaN + 14
  // stale, 12 repeated + 12 NaN fixes); the four 0.1 s IMU gaps are integrated.
  using S = motion::Status;
  CHECK(r.refused.imu.at(S::kNonFinite) == 14);
  CHECK(r.refused.imu.at(S::kOutOfOrder) == 14);
  CHECK(r.refused.gnss.at(S::kDuplicate) == 12);
  CHECK(r.refused.gnss.at(S::kNonFinite) == 12);
  CHECK(r.imu_gaps == 5);
  // The 1.5 s IMU gap (longer than max_gap) restarts the motion chain: the IMU is not lost.
  CHECK(r.imu_restarts == 1);
  CHECK(r.refused.imu.at(S::kGap) == 1);
  // All but the dropped samples reached process(): k = 1…19, 6000…6019, 12000…12019, 18000…18019
  // and 24000…24299 (the 0.1 s gap at 120 s lies inside the 1.5 s one).
  CHECK(r.imu_samples == in.imu.size() - 19 - 3 * 20 - 300);
}

TEST_CASE("imu_gnss: the IMU model keys the parameters name replace the data's figures, the others stay",
          "[example][imu_gnss]") {
  std::string text = test::readAll(WOLFPACK_EXAMPLES_DIR "/imu_gnss/imu_gnss.json");
  const std::string proc = R"("imu_preintegrator": {)";
  const auto at = text.find(proc);
  REQUIRE(at != std::string::npos);
  text.insert(at + proc.size(), R"("model": {"acc_noise": 0.5, "gyro_drift": 2e-5}, )");
  const std::string path = test::writeTemp("wolfpack_imu_gnss_model.json", text);
  static_cast<void>(ig::loadParams(path));  // the whole file is valid

  motion::ImuParams<double> data;  // e.g. sensor.yaml's
  data.acc_noise = 0.02;
  data.gyro_noise = 1.7e-4;
  data.gyro_drift = 1.9e-5;
  std::vector<std::string> keys;
  const motion::ImuParams<double> m = ig::imuModel(path, data, &keys);
  CHECK(m.acc_noise == 0.5);
  CHECK(m.gyro_drift == 2e-5);
  CHECK(m.gyro_noise == 1.7e-4);
  CHECK(keys == std::vector<std::string>{"acc_noise", "gyro_drift"});

  // Without a model in the parameters, the data's figures as they are.
  keys.clear();
  const motion::ImuParams<double> d = ig::imuModel(WOLFPACK_EXAMPLES_DIR "/imu_gnss/imu_gnss.json", data, &keys);
  CHECK(d.acc_noise == 0.02);
  CHECK(keys.empty());
}

// problem/composition.hpp's "Minimal use" block (cmake/check_doc_snippets.cmake compares them): the
// example's two sensors, composed.
TEST_CASE("doc snippet: problem/composition.hpp", "[docs]") {
  // doc-snippet: include/wolfpack/problem/composition.hpp
  using C = Composition<Space3d, Sensor<"imu", ImuSensor, ImuProcessor>, Sensor<"gnss", GnssSensor, GnssFixProcessor>>;
  static_assert(meta::Contains<key::V, C::FrameKeys>);
  constexpr std::size_t gnss = C::kSensorIndex<"gnss">;
  // doc-snippet-end
  CHECK(gnss == 1);
  static_assert(std::is_same_v<C::FrameKeys, ig::Estimator::Composition::FrameKeys>);
}
