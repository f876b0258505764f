// examples/imu_gnss/imu_gnss.hpp — the paper's GNSS + IMU application (Sec. V-C): IMU
// pre-integration with bias tracking, GNSS position fixes with an estimated antenna lever arm, a
// sliding window and Ceres. Shared by the example's main (imu_gnss.cpp) and its tests.
//
// What:
//   * Inputs — the IMU samples, the fixes (local ENU frame) and, when there is one, the IMU-frame
//     ground truth and the lever arm that made the fixes. Made by simulatedFlight() (deterministic),
//     euroc() (the real IMU of EuRoC V1_01 with fixes synthesized from its 20 Hz full-state ground
//     truth by synthesizeFixes()) or a fix CSV (io/position_fixes.hpp) next to either.
//   * perturb() — gross outliers and an outage in the fixes (robustness runs).
//   * run() — every sample through Problem::process in time order, one solve per new keyframe, and
//     a Report: keyframe position errors online (right after the keyframe's own solve) and when
//     the keyframe leaves the window, final biases, lever arm, solve times, the IMU
//     process()+state(t) latency, the real-time factor, and what was refused, by status.
//
// The fix of an antenna at lever arm l (body frame) is z = p_w_b + R_w_b l + n, n ~ N(0, σ² I),
// at the ground-truth stamps nearest to the fix rate (EuRoC's 20 Hz ground truth is on IMU stamps).
//
// WARNING: the world frame is the fixes' local frame (ENU, z up, gravity (0, 0, −9.81)). For EuRoC
// that is the Vicon frame, whose z is up, so the ground truth is directly comparable: no alignment
// is done, and none is needed — GNSS makes position and heading observable.
//
// Compile time: this header only declares. Everything that instantiates the Estimator (run(),
// loadParams(), the tree printers) is compiled once, in imu_gnss_estimator.cpp (target
// imu_gnss_estimator), which the program and its tests link: the pattern docs/tree.md describes
// for a user's own estimator.
#pragma once

#include "../common/error_stats.hpp"

#include <wolfpack/io/euroc.hpp>
#include <wolfpack/io/position_fixes.hpp>
#include <wolfpack/io/tum.hpp>
#include <wolfpack/motion/models/imu_rest.hpp>
#include <wolfpack/plugins/gnss/fix_processor.hpp>
#include <wolfpack/plugins/imu/imu.hpp>
#include <wolfpack/plugins/imu/rest_prior.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/problem/tree_manager.hpp>
#include <wolfpack/solver/ceres/backend.hpp>
#include <wolfpack/solver/eigen/eigen_backend.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace wolfpack::examples::imu_gnss {

using Estimator = Problem<Space3d, Sensor<"imu", ImuSensor, ImuProcessor>, Sensor<"gnss", GnssSensor, GnssFixProcessor>,
                          SlidingWindow, CeresBackend>;
/// The same estimator on the Eigen back-end (solver/eigen/): runEigen(), imu_gnss --backend eigen.
using EigenEstimator = Problem<Space3d, Sensor<"imu", ImuSensor, ImuProcessor>, Sensor<"gnss", GnssSensor, GnssFixProcessor>,
                               SlidingWindow, EigenBackend>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

struct ImuSample {
  TimeStamp t;
  Vector6d u;  // (acc [m/s²], gyro [rad/s]) in the IMU frame
};

struct Inputs {
  std::string name;
  std::vector<ImuSample> imu;
  std::vector<io::PositionFix> fixes;
  std::vector<io::EurocState> truth;                   // IMU-frame ground truth; empty: none
  std::optional<Eigen::Vector3d> lever;                // the lever arm that made the fixes
  std::optional<motion::ImuParams<double>> imu_noise;  // the sensor's own noise figures
  std::size_t outliers = 0;                            // fixes replaced by perturb()
  std::optional<io::EurocState> initial;               // the first frame's value when there is no truth (P, V, O)
};

struct FixSynthesis {
  double rate_hz = 5.0;
  double sigma = 0.2;                                   // [m] per axis
  Eigen::Vector3d lever = Eigen::Vector3d(0.12, -0.08, 0.10);  // antenna in the body [m], 18 cm
  std::uint32_t seed = 42;
};

/// Fixes of an antenna at `s.lever`, at the truth's stamps closest to `s.rate_hz`, with white noise.
std::vector<io::PositionFix> synthesizeFixes(const std::vector<io::EurocState>& truth, const FixSynthesis& s);

/// The simulated flight as a stream (a figure of eight with climbs, yaw sweeps, roll and pitch,
/// periodic, so it runs for any time): next() is the IMU sample at the next stamp, k / rate_hz for
/// k = 1, 2, …, at the densities of `noise`, with biases that random-walk at them; truth() is the
/// state and biases at the last stamp (at t = 0 before the first). Deterministic for a given seed.
class FlightSimulator {
 public:
  FlightSimulator(double rate_hz, std::uint32_t seed, const motion::ImuParams<double>& noise = {});
  ImuSample next();
  const io::EurocState& truth() const { return truth_; }

 private:
  std::int64_t period_ns_, k_ = 0;
  double dt_;
  motion::ImuParams<double> noise_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Vector3d b_a_{0.05, -0.08, 0.10}, b_g_{0.003, -0.002, 0.004};
  io::EurocState truth_;
};

/// `seconds` of flight at 200 Hz (FlightSimulator): the IMU, the truth at every sample, and the
/// fixes of `fixes`. Deterministic for a given seed.
Inputs simulatedFlight(double seconds = 60.0, const FixSynthesis& fixes = {}, std::uint32_t seed = 1,
                       const motion::ImuParams<double>& noise = {});

/// EuRoC (e.g. V1_01_easy): the IMU, its sensor.yaml noise, the 20 Hz full-state ground truth
/// (`groundtruth_*_fullstate_20hz.csv` in `dir`), fixes synthesized from it. The IMU is trimmed to
/// the ground truth's span.
Inputs euroc(const std::string& dir, const std::string& truth_file, const FixSynthesis& fixes = {});

// --- robustness ----------------------------------------------------------------------------------
struct Perturbation {
  double outlier_fraction = 0.0;  // of the fixes, replaced by a fix `outlier_distance` away
  double outlier_distance = 20.0; // [m], in a random direction
  double outage_start = -1.0;     // [s] after the first fix; < 0: no outage
  double outage_seconds = 0.0;
  bool bad_data = false;          // run() also sends NaN and repeated fixes, NaN and stale IMU samples, IMU gaps
  std::uint32_t seed = 7;
};

/// The fixes with outliers and an outage applied (what a receiver with multipath and a tunnel gives).
void perturb(Inputs& in, const Perturbation& p);

// --- the run -------------------------------------------------------------------------------------
using examples::ErrorStats;  // examples/common/error_stats.hpp
using examples::percentile;
using examples::Quantiles;
using examples::quantiles;

/// Counts of what process() returned, by status.
struct Refusals {
  std::map<motion::Status, std::size_t> imu, gnss;
};

struct KeyframeEstimate {
  Eigen::Vector3d p, v;
  Eigen::Quaterniond q;
};

struct Report {
  std::size_t imu_samples = 0, fixes = 0, keyframes = 0, solves = 0, failed_solves = 0;
  ErrorStats online, at_exit;                      // keyframe position error [m]
  ErrorStats online_yaw_deg, at_exit_yaw_deg;      // heading error [deg]
  ErrorStats outage, after_outage;                 // at-exit error in the outage, and in the 20 s after it
  Vector6d bias = Vector6d::Zero();                // final (b_a, b_g) of the newest keyframe
  std::optional<Vector6d> bias_truth;              // the ground truth's at that stamp
  Eigen::Vector3d lever = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> lever_truth;
  Quantiles solve_ms, imu_latency_us;
  double data_seconds = 0, wall_seconds = 0;
  double realtimeFactor() const { return wall_seconds > 0 ? data_seconds / wall_seconds : 0; }
  Refusals refused;
  std::size_t imu_gaps = 0;                        // steps longer than 1.5 nominal periods
  std::size_t imu_restarts = 0;                    // of them, longer than max_gap: the chain restarted
  std::size_t outliers = 0;
  std::size_t fixes_late = 0;
  std::string health;                               // describe(est.health()) at the end (problem/health.hpp)
  std::size_t fixes_outside_imu = 0;                // before the first or after the last IMU sample: not processed
  std::map<std::int64_t, KeyframeEstimate> trajectory;  // every keyframe, as it left the window (or now)
  std::vector<double> fix_residuals_m;              // |z − (p + R l)| of the final window's fixes
  std::string profile;                              // the Profiler's table (problem/profiler.hpp)
  std::vector<double> nees;                         // RunOptions::nees: per solve, δᵀ Σ⁻¹ δ of (p, R), 6 dof
  std::vector<double> reported_p_sigma;             // and √tr Σ_pp [m], what the back-end says its error is
  struct Rest {                                     // RunOptions::rest_prior: what the start's rest gave
    motion::RestState state = motion::RestState::kCollecting;
    bool applied = false;                           // the bias prior was changed (plugins/imu/rest_prior.hpp)
    double seconds = 0;                             // its length
    Eigen::Vector3d prior_mean = Eigen::Vector3d::Zero(), prior_sigma = Eigen::Vector3d::Zero();  // fused with the parameters'
  };
  std::optional<Rest> rest;
};

struct RunOptions {
  bool init_from_truth = true;   // first frame's value from the truth (sigmas stay the parameters')
  Perturbation perturbation{};   // bad_data is applied here; outliers/outage by perturb()
  std::function<void(double fraction)> progress;  // called every 1 % of the IMU samples
  std::function<void(const Estimator&)> at_end;   // the final window, before the estimator goes
  bool nees = false;  // after each solve, the newest keyframe's pose NEES against its covariance (truth needed)
  // The run starts at rest: its gyroscope mean (motion/models/imu_rest.hpp) is a measurement of the
  // first keyframe's gyro bias, fused with the parameters' prior. No rest found: the parameters'.
  bool rest_prior = true;
};

/// The parameters with the first frame's values from the truth at t (its sigmas are the parameters').
void initializeFromTruth(Estimator::Params& params, const io::EurocState& x);

/// Every sample through the estimator in time order, one solve per new keyframe (see the top).
Report run(const Inputs& in, Estimator::Params params, const RunOptions& opt = {});

/// The same run with EigenEstimator (imu_gnss_eigen.cpp): the Problem, its parameters and the data
/// are the same; the solver's options are the Ceres back-end's that EigenBackend shares (iterations,
/// tolerances, initial trust region). RunOptions::at_end is for the Ceres Estimator only
/// (std::invalid_argument here).
Report runEigen(const Inputs& in, Estimator::Params params, const RunOptions& opt = {});

/// The same inputs through the fixed-capacity back-end, solver::tiny::ImuFixWindow<double, 10>
/// (imu_gnss_tiny.cpp), configured from the same parameters: the first frame's and the bias's priors,
/// the IMU model, the lever arm (fixed), the fix loss's Huber scale. It needs the window to be 10,
/// marginalized, the lever arm fixed, and a clean stream with a fix at least every 64 IMU samples
/// (std::invalid_argument otherwise, naming which): it makes keyframes at fixes only. Its solve_ms is
/// per fix (keyframe, marginalization, solve); refusals are in `health`.
Report runTiny(const Inputs& in, Estimator::Params params, const RunOptions& opt = {});

/// What both runs do with the truth at the end: each keyframe of r.trajectory (as it left the window)
/// into at_exit, at_exit_yaw_deg and, with an outage in `p`, outage and after_outage; bias_truth at
/// `newest`. Nothing without a truth.
void scoreAgainstTruth(const Inputs& in, const Perturbation& p, TimeStamp newest, Report& r);

/// What both runs do to the parameters first: the first frame from the truth (or the data), the
/// data's IMU model, the rest prior (RunOptions::rest_prior).
std::optional<Report::Rest> prepareParams(const Inputs& in, Estimator::Params& params, const RunOptions& opt);

/// |heading of a − heading of b| [deg], about the world's z.
inline double yawErrorDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Vector3d x = (a * b.conjugate()) * Eigen::Vector3d::UnitX();  // heading of a in b's
  return std::abs(std::atan2(x.y(), x.x())) * 180.0 / 3.14159265358979323846;
}

// --- the soak: a long run, streamed, with memory and latency over time ----------------------------
struct SoakOptions {
  double seconds = 3600;      // of data
  double imu_rate_hz = 1000;  // FlightSimulator's
  double fix_rate_hz = 10;    // fixes on IMU stamps, at `lever`, white noise `fix_sigma` per axis
  double fix_sigma = 0.2;     // [m]
  Eigen::Vector3d lever = Eigen::Vector3d(0.12, -0.08, 0.10);
  std::uint32_t seed = 1;
};
/// One minute of data: the process' resident memory at its end, the keyframes so far, the solve time
/// of each keyframe made in it, and the newest keyframe's position error at its end.
struct SoakMinute {
  double t_s = 0, rss_mb = 0, error_m = 0;
  std::size_t keyframes = 0, failed_solves = 0;
  Quantiles solve_ms;
};
/// Streams opt.seconds of FlightSimulator data (no sample is stored: memory is the estimator's) through
/// the estimator, one solve per keyframe, calling `minute` at the end of every minute of data (and of
/// the run) and returning every minute's figures.
std::vector<SoakMinute> soak(Estimator::Params params, const SoakOptions& opt,
                             const std::function<void(const SoakMinute&)>& minute = {});

/// The trajectory of a report in TUM format (keyframes as they left the window).
std::vector<io::TumPose> tumOf(const Report& r);

/// The parameters from a JSON file (problem_json.hpp: errors name the JSON path).
Estimator::Params loadParams(const std::string& path);
/// The IMU model of a run on recorded or simulated data: the data's own figures (`dataset`:
/// sensor.yaml, the simulation's), each key that the parameters' sensors/imu/processors/
/// imu_preintegrator/model names replacing its figure (those keys are appended to `from_params`).
/// Call it after loadParams(path), which has checked the file.
motion::ImuParams<double> imuModel(const std::string& params_path, motion::ImuParams<double> dataset,
                                   std::vector<std::string>* from_params = nullptr);
/// The estimator's tree as tree_io.hpp prints it (depth 4, states, constrained-by), and as DOT.
void printTree(std::ostream& os, const Estimator& est);
void writeDot(std::ostream& os, const Estimator& est);

}  // namespace wolfpack::examples::imu_gnss
