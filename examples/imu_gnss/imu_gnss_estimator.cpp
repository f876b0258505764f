// examples/imu_gnss/imu_gnss_estimator.cpp — the one translation unit that instantiates the
// example's Estimator (imu_gnss.hpp declares, this defines): its program and its tests link it
// (target imu_gnss_estimator) instead of compiling the estimator again each.
#include "imu_gnss.hpp"
#include "imu_gnss_run.hpp"

#include <wolfpack/params/reader.hpp>
#include <wolfpack/problem/problem_json.hpp>
#include <wolfpack/solver/ceres/backend_params_json.hpp>
#include <wolfpack/tree/tree_dot.hpp>
#include <wolfpack/problem/profiler.hpp>
#include <wolfpack/tree/tree_io.hpp>
#include <wolfpack/io/noise.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <numeric>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>

#include <unistd.h>  // sysconf

namespace wolfpack::examples::imu_gnss {
std::vector<io::PositionFix> synthesizeFixes(const std::vector<io::EurocState>& truth, const FixSynthesis& s) {
  return io::synthesizeFixes(truth, s.rate_hz, s.sigma, s.lever, s.seed);
}

// --- the simulated flight ------------------------------------------------------------------------
namespace detail {
struct Kinematics {
  Eigen::Vector3d p, v, a;
  Eigen::Quaterniond q;
};
// A 3D figure-of-eight with climbs, yaw sweeps, roll and pitch: every axis of the IMU is excited.
inline Kinematics flight(double t) {
  constexpr double kPi = 3.14159265358979323846;
  const double w = 2 * kPi / 30, wz = 2 * kPi / 20;
  Kinematics k;
  k.p = {10 * std::sin(w * t), 6 * std::sin(2 * w * t), 1.5 + std::sin(wz * t)};
  k.v = {10 * w * std::cos(w * t), 12 * w * std::cos(2 * w * t), wz * std::cos(wz * t)};
  k.a = {-10 * w * w * std::sin(w * t), -24 * w * w * std::sin(2 * w * t), -wz * wz * std::sin(wz * t)};
  const double yaw = 0.8 * std::sin(2 * kPi * t / 25) + 0.2 * t, pitch = 0.15 * std::sin(2 * kPi * t / 11),
               roll = 0.2 * std::sin(2 * kPi * t / 7);
  k.q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
        Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  return k;
}
inline Eigen::Vector3d bodyRate(double t) {  // ω_b = Log(R(t−h)ᵀ R(t+h)) / 2h
  constexpr double h = 1e-4;
  const Eigen::AngleAxisd d(flight(t - h).q.conjugate() * flight(t + h).q);
  return d.angle() * d.axis() / (2 * h);
}
}  // namespace detail

FlightSimulator::FlightSimulator(double rate_hz, std::uint32_t seed, const motion::ImuParams<double>& noise)
    : period_ns_(std::llround(1e9 / rate_hz)), dt_(1.0 / rate_hz), noise_(noise), rng_(seed) {
  const detail::Kinematics x = detail::flight(0.0);
  truth_ = {TimeStamp{}, x.p, x.q, x.v, b_g_, b_a_};
}

ImuSample FlightSimulator::next() {
  auto white = [&] { return wolfpack::io::drawVector<3>(normal_, rng_); };
  const TimeStamp t = TimeStamp::fromNanoseconds(++k_ * period_ns_);
  const double dt = dt_;
  const detail::Kinematics x = detail::flight(t.seconds());
  truth_ = {t, x.p, x.q, x.v, b_g_, b_a_};
  // The sample at t stands for (t − dt, t]: the kinematics at the interval's middle.
  const double tm = t.seconds() - dt / 2;
  const detail::Kinematics m = detail::flight(tm);
  ImuSample s{t, {}};
  s.u.head<3>() = m.q.conjugate() * (m.a - noise_.gravity) + b_a_ + noise_.acc_noise / std::sqrt(dt) * white();
  s.u.tail<3>() = detail::bodyRate(tm) + b_g_ + noise_.gyro_noise / std::sqrt(dt) * white();
  b_a_ += noise_.acc_drift * std::sqrt(dt) * white();
  b_g_ += noise_.gyro_drift * std::sqrt(dt) * white();
  return s;
}

Inputs simulatedFlight(double seconds, const FixSynthesis& fixes, std::uint32_t seed,
                       const motion::ImuParams<double>& noise) {
  constexpr double kRate = 200.0;
  Inputs in;
  in.name = "simulated flight";
  in.lever = fixes.lever;
  in.imu_noise = noise;
  FlightSimulator sim(kRate, seed, noise);
  in.truth.push_back(sim.truth());
  const auto count = static_cast<std::int64_t>(seconds * kRate);
  for (std::int64_t k = 1; k <= count; ++k) {
    in.imu.push_back(sim.next());
    in.truth.push_back(sim.truth());
  }
  in.fixes = synthesizeFixes(in.truth, fixes);
  return in;
}

Inputs euroc(const std::string& dir, const std::string& truth_file, const FixSynthesis& fixes) {
  Inputs in;
  in.name = "EuRoC " + truth_file;
  in.truth = io::readEurocGroundTruth(dir + "/" + truth_file);
  const io::EurocImuSensor sensor = io::readEurocImuSensor(dir + "/mav0/imu0/sensor.yaml");
  motion::ImuParams<double> noise;
  noise.acc_noise = sensor.acc_noise;
  noise.gyro_noise = sensor.gyro_noise;
  noise.acc_drift = sensor.acc_drift;
  noise.gyro_drift = sensor.gyro_drift;
  noise.R_b_s = sensor.T_B_S.topLeftCorner<3, 3>();
  in.imu_noise = noise;
  for (const auto& s : io::readEurocImu(dir + "/mav0/imu0/data.csv")) {
    if (s.t < in.truth.front().t || s.t > in.truth.back().t) continue;
    ImuSample x{s.t, {}};
    x.u << s.acc, s.gyro;
    in.imu.push_back(x);
  }
  in.lever = fixes.lever;
  in.fixes = synthesizeFixes(in.truth, fixes);
  return in;
}

void perturb(Inputs& in, const Perturbation& p) {
  if (in.fixes.empty()) return;
  const TimeStamp t0 = in.fixes.front().t;
  if (p.outage_start >= 0) {
    const TimeStamp a = t0 + Duration::fromSeconds(p.outage_start), b = a + Duration::fromSeconds(p.outage_seconds);
    std::erase_if(in.fixes, [&](const io::PositionFix& f) { return f.t >= a && f.t < b; });
  }
  if (p.outlier_fraction > 0) {
    std::mt19937 rng(p.seed);
    std::vector<std::size_t> idx(in.fixes.size());
    std::iota(idx.begin(), idx.end(), std::size_t{0});
    std::shuffle(idx.begin() + 1, idx.end(), rng);  // the first fix stays clean: it anchors the start
    const auto n = static_cast<std::size_t>(std::llround(p.outlier_fraction * static_cast<double>(in.fixes.size())));
    std::normal_distribution<double> g(0.0, 1.0);
    for (std::size_t k = 1; k <= n && k < idx.size(); ++k) {
      const Eigen::Vector3d dir = wolfpack::io::drawVector<3>(g, rng).normalized();
      in.fixes[idx[k]].p += p.outlier_distance * dir;
    }
    in.outliers = n;
  }
}

void initializeFromTruth(Estimator::Params& params, const io::EurocState& x) {
  using Keys = Estimator::Composition::FrameKeys;
  auto& b = params.first_frame.blocks;
  b[meta::IndexOf<key::P, Keys>].value = x.p;
  b[meta::IndexOf<key::V, Keys>].value = x.v;
  b[meta::IndexOf<key::O, Keys>].value = Eigen::Vector4d(x.q.x(), x.q.y(), x.q.z(), x.q.w());
}

namespace detail {
// The bad-data run's IMU gaps: 0.1 s every 30 s (from the second sample) and once 1.5 s at 120 s,
// longer than max_gap. Those samples are not sent.
bool droppedSample(const Perturbation& bad, std::size_t k) {
  return bad.bad_data && ((k > 0 && k % 6000 < 20) || (k >= 24000 && k < 24300));
}

// The gyro bias of a start at rest (imu_rest.hpp), fused into the first keyframe's prior on B. It
// reads the samples the estimator is sent, less the NaN and stale ones run() injects (which the
// detector would skip as the estimator refuses them).
Report::Rest restPrior(const Inputs& in, const Perturbation& bad, Estimator::Params& params) {
  motion::ImuRest<double> detector;
  for (std::size_t k = 0; k < in.imu.size(); ++k)
    if (!droppedSample(bad, k) && detector.add(in.imu[k].t, in.imu[k].u) != motion::RestState::kCollecting) break;
  Report::Rest rest;
  rest.state = detector.close();
  rest.seconds = (detector.end() - detector.begin()).seconds();
  if (rest.state != motion::RestState::kRest) return rest;
  BlockInit& b = std::get<0>(params.sensors).dynamic_params[meta::IndexOf<key::ImuBias, ImuSensor::DynamicKeys>];
  rest.applied = applyRestPrior(b, detector);  // plugins/imu/rest_prior.hpp
  if (!rest.applied) return rest;
  rest.prior_mean = b.value->tail<3>();
  rest.prior_sigma = b.sigma->tail<3>();
  return rest;
}
}  // namespace detail

std::optional<Report::Rest> prepareParams(const Inputs& in, Estimator::Params& params, const RunOptions& opt) {
  if (in.imu.empty()) throw std::invalid_argument("imu_gnss: no IMU samples");
  if (opt.init_from_truth && !in.truth.empty()) initializeFromTruth(params, io::interpolate(in.truth, in.imu.front().t));
  if (in.initial) initializeFromTruth(params, *in.initial);
  if (in.imu_noise) std::get<0>(params.processors).model = motion::Imu<double>(*in.imu_noise);
  if (!opt.rest_prior) return std::nullopt;
  return detail::restPrior(in, opt.perturbation, params);
}

void scoreAgainstTruth(const Inputs& in, const Perturbation& p, TimeStamp newest, Report& r) {
  if (in.truth.empty()) return;
  const bool has_outage = !in.fixes.empty() && p.outage_start >= 0;
  const TimeStamp outage_a = has_outage ? in.fixes.front().t + Duration::fromSeconds(p.outage_start) : TimeStamp{};
  const TimeStamp outage_b = outage_a + Duration::fromSeconds(has_outage ? p.outage_seconds : 0.0);
  for (const auto& [ns, e] : r.trajectory) {
    const TimeStamp t = TimeStamp::fromNanoseconds(ns);
    const io::EurocState x = io::interpolate(in.truth, t);
    const double err = (e.p - x.p).norm();
    r.at_exit.add(err);
    r.at_exit_yaw_deg.add(yawErrorDeg(e.q, x.q));
    if (has_outage && t >= outage_a && t < outage_b) r.outage.add(err);
    if (has_outage && t >= outage_b && t < outage_b + Duration::fromSeconds(20)) r.after_outage.add(err);
  }
  const io::EurocState x = io::interpolate(in.truth, newest);
  r.bias_truth = (Vector6d() << x.b_a, x.b_g).finished();
}

Report run(const Inputs& in, Estimator::Params params, const RunOptions& opt) {
  const std::optional<Report::Rest> rest = prepareParams(in, params, opt);
  return detail::runWith<Estimator>(in, params, rest, opt);
}

namespace detail {
double residentMegabytes() {  // /proc/self/statm: size, resident (pages)
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}
}  // namespace detail

std::vector<SoakMinute> soak(Estimator::Params params, const SoakOptions& opt,
                             const std::function<void(const SoakMinute&)>& minute) {
  using Clock = std::chrono::steady_clock;
  const motion::ImuParams<double> noise;  // the simulation's densities, which the parameters' model keeps
  FlightSimulator sim(opt.imu_rate_hz, opt.seed, noise);
  ImuSample s = sim.next();
  initializeFromTruth(params, sim.truth());
  Estimator est(params);
  std::mt19937 rng(opt.seed + 1);
  std::normal_distribution<double> n(0.0, 1.0);
  const auto fix_every = std::max<std::int64_t>(1, std::llround(opt.imu_rate_hz / opt.fix_rate_hz));
  const auto samples = static_cast<std::int64_t>(opt.seconds * opt.imu_rate_hz);
  const auto per_minute = static_cast<std::int64_t>(60 * opt.imu_rate_hz);
  std::vector<SoakMinute> minutes;
  std::vector<double> solve_ms;
  solve_ms.reserve(1024);
  SoakMinute m;
  std::size_t made = 0;
  for (std::int64_t k = 1; k <= samples; ++k, s = sim.next()) {
    static_cast<void>(est.process<"imu">(s.t, s.u));
    if (k % fix_every == 0) {
      const io::EurocState& x = sim.truth();
      const Eigen::Vector3d z = x.p + x.q * opt.lever + opt.fix_sigma * wolfpack::io::drawVector<3>(n, rng);
      static_cast<void>(est.process<"gnss">(s.t, GnssFix{z, Eigen::Matrix3d::Identity() * (opt.fix_sigma * opt.fix_sigma)}));
    }
    if (est.keyframesMade() != made) {
      made = est.keyframesMade();
      const auto t0 = Clock::now();
      const SolveReport r = est.solve();
      solve_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      if (!r.solved && r.residuals > 0) ++m.failed_solves;
      const auto& last = *est.tree().frame(est.tree().lastFrame());
      if (last.t == s.t) m.error_m = (detail::readFrame(est, est.tree().lastFrame()).p - sim.truth().p).norm();
    }
    if (k % per_minute == 0 || k == samples) {
      m.t_s = s.t.seconds();
      m.rss_mb = detail::residentMegabytes();
      m.keyframes = made;
      m.solve_ms = quantiles(solve_ms);
      minutes.push_back(m);
      if (minute) minute(m);
      solve_ms.clear();
      m = SoakMinute{};
    }
  }
  return minutes;
}

std::vector<io::TumPose> tumOf(const Report& r) {
  std::vector<io::TumPose> poses;
  for (const auto& [ns, e] : r.trajectory) {
    Eigen::Matrix<double, 7, 1> c;
    c << e.p, e.q.x(), e.q.y(), e.q.z(), e.q.w();
    poses.push_back({TimeStamp::fromNanoseconds(ns), lie::SE3d(c)});
  }
  return poses;
}

Estimator::Params loadParams(const std::string& path) { return loadProblemParams<Estimator>(path); }

motion::ImuParams<double> imuModel(const std::string& params_path, motion::ImuParams<double> dataset,
                                   std::vector<std::string>* from_params) {
  // /sensors/imu/processors/imu_preintegrator/model, walked with the compiled reader (params/reader.hpp:
  // this TU then compiles none of nlohmann-json).
  params::Reader node = params::Reader::fromFile(params_path);
  for (const char* key : {"sensors", "imu", "processors", "imu_preintegrator", "model"}) {
    if (!node.has(key)) return dataset;
    node = node.child(key);
  }
  readParams(node, dataset);  // motion::readParams (problem_json.hpp): each key it names, over the data's figure
  if (from_params) *from_params = node.keys();
  return dataset;
}

void printTree(std::ostream& os, const Estimator& est) {
  tree::print(os, est.tree(), {.depth = 4, .states = true, .constrained_by = true});
}

void writeDot(std::ostream& os, const Estimator& est) { tree::writeDot(os, est.tree()); }

}  // namespace wolfpack::examples::imu_gnss
