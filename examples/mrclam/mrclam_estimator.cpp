// examples/mrclam/mrclam_estimator.cpp — the one TU that instantiates the MRCLAM Estimator
// (mrclam.hpp declares): the program and the tests link it.
#include "mrclam.hpp"

#include "../common/error_stats.hpp"

#include <wolfpack/io/player.hpp>
#include <wolfpack/motion/models/planar.hpp>

#include <wolfpack/plugins/odometry/odometry.hpp>
#include <wolfpack/plugins/range_bearing/range_bearing_biased.hpp>
#include <wolfpack/problem/health.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/problem/problem_json.hpp>
#include <wolfpack/problem/tree_manager.hpp>
#include <wolfpack/solver/ceres/backend.hpp>
#include <wolfpack/solver/ceres/backend_params_json.hpp>
#include <wolfpack/tree/estimates.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace wolfpack::examples::mrclam {

using Estimator = Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dTwistProcessor>,
                          Sensor<"rb", RangeBearingBiasedSensor, RangeBearingBiasedProcessor>, SlidingWindow, CeresBackend>;

namespace {

using Clock = std::chrono::steady_clock;

// The commanded (v, ω) held over [t_k, t_k+1), integrated exactly (an arc), from `start` at the
// first command: the pose at each of `stamps` (sorted).
std::vector<Eigen::Vector3d> deadReckoning(const std::vector<io::MrclamOdometry>& odo, const Eigen::Vector3d& start,
                                           const std::vector<TimeStamp>& stamps) {
  using K = motion::PlanarKinematics<double>;
  auto advance = [](motion::Pose2<double>& x, double v, double w, double dt) { x = K::compose(x, K::arc(v * dt, w * dt)); };
  std::vector<Eigen::Vector3d> out;
  motion::Pose2<double> x(start.head<2>(), lie::SO2d(start.z()));
  std::size_t k = 0;
  TimeStamp now = odo.front().t;
  for (const TimeStamp t : stamps) {
    while (k + 1 < odo.size() && odo[k + 1].t <= t) {  // the whole interval of command k
      advance(x, odo[k].v, odo[k].w, (odo[k + 1].t - now).seconds());
      now = odo[++k].t;
    }
    motion::Pose2<double> at = x;
    if (t > now) advance(at, odo[k].v, odo[k].w, (t - now).seconds());  // inside command k's interval
    out.emplace_back(at.p.x(), at.p.y(), at.R.angle());
  }
  return out;
}

}  // namespace

RunResult run(const io::MrclamDataset& data, const RunOptions& o) {
  if (o.robot < 1 || o.robot > 5) throw std::invalid_argument("mrclam: robot must be 1…5, got " + std::to_string(o.robot));
  const io::MrclamRobot& robot = data.robots[static_cast<std::size_t>(o.robot - 1)];
  if (robot.odometry.empty()) throw std::invalid_argument("mrclam: robot " + std::to_string(o.robot) + " has no odometry");
  const TimeStamp t0 = robot.odometry.front().t;
  const TimeStamp t_end = o.seconds > 0 ? t0 + Duration::fromSeconds(o.seconds) : robot.odometry.back().t;
  const auto start = io::groundTruthAt(robot.groundtruth, t0);
  if (!start) throw std::invalid_argument("mrclam: no ground truth at the first odometry stamp");

  Estimator::Params params = loadProblemParams<Estimator>(o.params.empty() ? WOLFPACK_EXAMPLES_DIR "/mrclam/mrclam.json" : o.params);
  params.first_frame.blocks[0].value = Eigen::Vector2d(start->x(), start->y());
  params.first_frame.blocks[1].value = Eigen::Matrix<double, 1, 1>(start->z());
  if (o.batch) {  // every keyframe kept, one solve of the whole graph at the end
    params.manager.window = std::numeric_limits<std::size_t>::max() / 2;
    params.backend.max_iterations = std::max(params.backend.max_iterations, 100);
  }
  auto known = [&](int subject) {
    return o.map == MapMode::kKnown || (o.map == MapMode::kMixed && subject % 2 == 0);
  };
  for (const auto& l : data.landmarks) {
    if (!known(l.subject)) continue;
    BlockInit b;
    b.value = l.p;
    b.sigma = l.sigma;
    params.map.push_back({"PointLandmark2d", l.subject, {b}});
  }
  if (!o.calibrate) {  // the range bias not modelled: c fixed at 0
    BlockInit none;
    none.value = Eigen::Vector2d::Zero();
    none.fixed = true;
    std::get<1>(params.sensors).static_params[2] = none;
  }
  Estimator est(params);

  RunResult r;
  std::vector<double> solve_ms;
  std::map<int, Eigen::Vector2d> landmarks;
  // Each keyframe as it leaves the window (the tree's removal hook), the rest at the end.
  auto keep = [&](const Estimator::FrameT& f) {
    const Eigen::Vector2d p = f.blocks.state.get<key::P>().coeffs();
    r.trajectory[f.t.ns()] = Eigen::Vector3d(p.x(), p.y(), f.blocks.state.get<key::O>().value().angle());
  };
  est.tree().onFrameRemoval(keep);
  auto solve = [&] {
    const auto s0 = Clock::now();
    const SolveReport s = est.solve();
    solve_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - s0).count());
    ++r.solves;
    if (!s.solved && s.residuals > 0) ++r.solves_failed;  // none: the first keyframe, nothing to solve yet
  };

  const Eigen::Matrix2d cov = Eigen::Vector2d(o.sigma_range * o.sigma_range, o.sigma_bearing * o.sigma_bearing).asDiagonal();
  const auto w0 = Clock::now();
  std::size_t made = est.keyframesMade();
  std::vector<RangeBearingObservation> obs;
  io::play([&](const auto& x) {
    if constexpr (std::is_same_v<std::decay_t<decltype(x)>, io::MrclamOdometry>) {
      if (x.t > t_end) return false;
      (void)est.process<"odom">(x.t, Eigen::Vector2d(x.v, x.w));  // refusals: est.health()
    } else {  // one image's sightings
      if (x.front().t > t_end) return false;
      obs.clear();
      for (const io::MrclamSighting& s : x) {
        const auto subject = data.subjectOf(s.barcode);
        if (!subject) {
          ++r.sightings_unknown_barcode;
          continue;
        }
        if (!io::MrclamDataset::isLandmark(*subject)) {
          ++r.sightings_of_robots;
          continue;
        }
        obs.push_back({.id = *subject, .range = s.range, .bearing = s.bearing, .covariance = cov});
      }
      r.sightings_used += obs.size();
      if (!obs.empty()) (void)est.process<"rb">(x.front().t, std::span<const RangeBearingObservation>(obs));
    }
    // Online: a solve per keyframe. Batch: the whole graph is kept, and solved every
    // batch_solve_every keyframes so that each new keyframe and landmark starts from a corrected
    // estimate (a batch from dead reckoning alone falls into local minima: robots 1 and 3).
    if (est.keyframesMade() != made && (!o.batch || (o.batch_solve_every > 0 && est.keyframesMade() % o.batch_solve_every == 0))) {
      made = est.keyframesMade();
      solve();
    }
    return true;
  }, robot.odometry, io::groups(robot.sightings));
  solve();
  r.seconds_total = std::chrono::duration<double>(Clock::now() - w0).count();
  for (const auto& [ns, h] : est.tree().trajectory()) keep(*est.tree().frame(h));  // those still in the window
  for (const auto& l : tree::landmarkEstimates<PointLandmark2d>(est.tree()))  // the window keeps every one
    landmarks[l.id] = l.state.get<key::P>().coeffs();
  r.keyframes = est.keyframesMade();
  r.solve_ms_median = examples::percentile(solve_ms, 0.5);
  r.solve_ms_max = solve_ms.empty() ? 0 : *std::max_element(solve_ms.begin(), solve_ms.end());
  r.health = describe(est.health());
  r.range_bias = est.tree().sensor<1>().blocks.state.get<key::Intrinsics<2>>().coeffs();

  // Errors at the keyframes, against the Vicon poses (no alignment: the start is the truth's).
  std::vector<TimeStamp> stamps;
  for (const auto& [ns, x] : r.trajectory) stamps.push_back(TimeStamp::fromNanoseconds(ns));
  const std::vector<Eigen::Vector3d> dr = deadReckoning(robot.odometry, *start, stamps);
  ErrorStats ate, ate_dr, lm;
  for (std::size_t k = 0; k < stamps.size(); ++k) {
    const auto gt = io::groundTruthAt(robot.groundtruth, stamps[k]);
    if (!gt) continue;
    ate.add((r.trajectory[stamps[k].ns()].head<2>() - gt->head<2>()).norm());
    ate_dr.add((dr[k].head<2>() - gt->head<2>()).norm());
  }
  r.ate_rmse = ate.rmse();
  r.ate_max = ate.max;
  r.dr_rmse = ate_dr.rmse();
  r.dr_max = ate_dr.max;
  for (const auto& [id, p] : landmarks) {
    if (known(id)) continue;
    if (const io::MrclamLandmark* truth = data.landmark(id)) lm.add((p - truth->p).norm());
  }
  r.landmarks_estimated = lm.n;
  r.landmark_rmse = lm.rmse();
  return r;
}

}  // namespace wolfpack::examples::mrclam
