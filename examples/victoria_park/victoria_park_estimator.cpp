// examples/victoria_park/victoria_park_estimator.cpp — the one TU that instantiates the Victoria
// Park Estimator (victoria_park.hpp declares).
#include "victoria_park.hpp"

#include "../common/error_stats.hpp"

#include <wolfpack/plugins/odometry/odometry.hpp>
#include <wolfpack/plugins/range_bearing/range_bearing_processor.hpp>
#include <wolfpack/problem/health.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/problem/problem_json.hpp>
#include <wolfpack/problem/tree_manager.hpp>
#include <wolfpack/solver/ceres/backend.hpp>
#include <wolfpack/solver/ceres/backend_params_json.hpp>
#include <wolfpack/tree/tree_dot.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <span>
#include <stdexcept>
#include <vector>

namespace wolfpack::examples::victoria_park {

using Estimator = Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>,
                          Sensor<"lm", RangeBearingSensor, RangeBearingProcessor>, SlidingWindow, CeresBackend>;

RunResult run(const io::VictoriaPark& data, const RunOptions& o) {
  using Clock = std::chrono::steady_clock;
  Estimator est(loadProblemParams<Estimator>(o.params.empty() ? WOLFPACK_EXAMPLES_DIR "/victoria_park/victoria_park.json" : o.params));
  RunResult r;
  std::vector<double> solve_ms;
  auto stamp = [&](int pose) { return TimeStamp::fromNanoseconds(std::llround(pose * o.pose_period * 1e9)); };
  const std::size_t poses = o.max_poses ? std::min(o.max_poses, data.poses.size()) : data.poses.size();
  std::size_t s = 0, made = est.keyframesMade();
  std::vector<RangeBearingObservation> obs;
  SolveReport last;
  const auto t0 = Clock::now();
  for (std::size_t pose = 0; pose < poses; ++pose) {
    const TimeStamp t = stamp(static_cast<int>(pose));
    // The increment that reaches this pose (none for pose 0: the first datum starts the chain).
    const Eigen::Vector3d u = pose == 0 ? Eigen::Vector3d::Zero() : data.odometry[pose - 1].delta;
    (void)est.process<"odom">(t, u);  // refusals: est.health()
    // Its sightings as range and bearing, the covariance carried through d(r, b)/d(x, y).
    obs.clear();
    for (; s < data.sightings.size() && data.sightings[s].pose == data.poses[pose]; ++s) {
      const io::VpSighting& v = data.sightings[s];
      const double range = v.p.norm();
      if (!(range > 1e-6)) continue;  // at the sensor: no bearing (none in the file)
      Eigen::Matrix2d J;
      J << v.p.x() / range, v.p.y() / range, -v.p.y() / (range * range), v.p.x() / (range * range);
      obs.push_back({.id = v.landmark, .range = range, .bearing = std::atan2(v.p.y(), v.p.x()),
                     .covariance = J * v.covariance * J.transpose()});
    }
    r.sightings += obs.size();
    if (!obs.empty()) (void)est.process<"lm">(t, std::span<const RangeBearingObservation>(obs));
    if (est.keyframesMade() != made) {
      made = est.keyframesMade();
      const auto s0 = Clock::now();
      last = est.solve();
      solve_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - s0).count());
      ++r.solves;
      if (!last.solved && last.residuals > 0) ++r.solves_failed;
    }
  }
  last = est.solve();
  ++r.solves;
  if (!last.solved && last.residuals > 0) ++r.solves_failed;
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.poses = poses;
  r.keyframes = est.keyframesMade();
  r.landmarks = est.processorOf<"lm">().landmarksCreated();
  r.final_chi2 = 2.0 * last.final_cost;
  r.final_residuals = static_cast<double>(last.residuals);
  const Quantiles q = quantiles(solve_ms);
  r.solve_ms_median = q.median;
  r.solve_ms_max = q.max;
  for (std::size_t k = 0; k + 1 < poses; ++k) r.odometry_length += data.odometry[k].delta.head<2>().norm();
  r.health = describe(est.health());
  if (!o.dot.empty()) {
    std::ofstream out(o.dot);
    tree::writeDot(out, est.tree());
    if (!out) throw std::runtime_error("victoria_park: cannot write " + o.dot);
  }
  return r;
}

}  // namespace wolfpack::examples::victoria_park
