// examples/diff_drive/diff_drive_estimator.cpp — the simulated drive and the one TU that
// instantiates the Estimator (diff_drive.hpp declares).
#include "diff_drive.hpp"

#include "../common/error_stats.hpp"

#include <wolfpack/motion/models/diffdrive.hpp>
#include <wolfpack/motion/models/planar.hpp>
#include <wolfpack/plugins/gnss/planar_fix.hpp>
#include <wolfpack/plugins/odometry/odometry.hpp>
#include <wolfpack/problem/health.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/problem/problem_json.hpp>
#include <wolfpack/problem/tree_manager.hpp>
#include <wolfpack/solver/ceres/backend.hpp>
#include <wolfpack/solver/ceres/backend_params_json.hpp>
#include <wolfpack/io/noise.hpp>

#include <cmath>
#include <map>
#include <random>

namespace wolfpack::examples::diff_drive {

using Estimator = Problem<Space2d, Sensor<"wheels", DiffDriveSensor, DiffDriveProcessor>,
                          Sensor<"gnss", GnssSensor, GnssPlanarFixProcessor>, SlidingWindow, CeresBackend>;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Body speed and yaw rate: a slalom whose turns alternate sides, and a tighter loop every 45 s, so
// that both wheels lead in turn and the track is seen at several curvatures.
Eigen::Vector2d twist(double t) {
  const double v = 0.6 + 0.3 * std::sin(2 * kPi * t / 23.0);
  const double w = 0.5 * std::sin(2 * kPi * t / 17.0) + (std::fmod(t, 45.0) < 6.0 ? 0.9 : 0.0);
  return {v, w};
}

// x ⊕ arc(s, θ): the exact pose after a constant-curvature step, (x, y, θ).
Eigen::Vector3d advance(const Eigen::Vector3d& x, double s, double th) {
  using K = motion::PlanarKinematics<double>;
  const motion::Pose2<double> y = K::compose(motion::Pose2<double>(x.head<2>(), lie::SO2d(x.z())), K::arc(s, th));
  return {y.p.x(), y.p.y(), x.z() + th};  // the heading unwrapped, as the truth's
}

}  // namespace

RunResult run(const Truth& truth, const RunOptions& o) {
  Estimator::Params params = loadProblemParams<Estimator>(o.params.empty() ? WOLFPACK_EXAMPLES_DIR "/diff_drive/diff_drive.json" : o.params);
  BlockInit& calib_init = std::get<0>(params.sensors).static_params[0];
  if (o.set_start) calib_init.value = o.start;
  if (o.fix_calibration) {
    calib_init.fixed = true;
    calib_init.sigma.reset();
  }
  RunResult r;
  r.calib_start = calib_init.value ? Eigen::Vector3d(*calib_init.value) : Eigen::Vector3d::Zero();
  const auto& ff = params.first_frame.blocks;
  Eigen::Vector3d x(ff[0].value ? (*ff[0].value)[0] : 0.0, ff[0].value ? (*ff[0].value)[1] : 0.0,
                    ff[1].value ? (*ff[1].value)[0] : 0.0);  // the truth starts where the JSON says
  Estimator est(params);

  std::mt19937 rng(o.seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double dt = 1.0 / o.wheel_rate_hz;
  const long steps = std::lround(o.seconds * o.wheel_rate_hz);
  const long fix_every = std::lround(o.wheel_rate_hz / o.fix_rate_hz);
  std::map<std::int64_t, Eigen::Vector3d> truth_at, estimate_at;
  Eigen::Vector3d dr = x;  // dead reckoning with the calibration guess
  std::size_t made = est.keyframesMade();
  // Each keyframe as it leaves the window (the tree's removal hook), the rest at the end.
  auto keep = [&](const Estimator::FrameT& f) {
    const auto& s = f.blocks.state;
    estimate_at[f.t.ns()] = Eigen::Vector3d(s.get<key::P>().coeffs().x(), s.get<key::P>().coeffs().y(), s.get<key::O>().value().angle());
  };
  est.tree().onFrameRemoval(keep);
  for (long k = 0; k <= steps; ++k) {
    const TimeStamp t = TimeStamp::fromNanoseconds(std::llround(k * dt * 1e9));
    Eigen::Vector2d u = Eigen::Vector2d::Zero();  // the first sample carries no motion
    if (k > 0) {
      // The true wheel turns over the last step, from the true twist at its midpoint.
      const Eigen::Vector2d tw = twist((k - 0.5) * dt);
      const double s = tw[0] * dt, th = tw[1] * dt;
      const Eigen::Vector2d phi((s - 0.5 * th * truth.calib[2]) / truth.calib[0], (s + 0.5 * th * truth.calib[2]) / truth.calib[1]);
      x = advance(x, s, th);
      for (int w = 0; w < 2; ++w) u[w] = phi[w] + std::sqrt(o.wheel_noise * std::abs(phi[w])) * n01(rng);
      const Eigen::Vector2d st = motion::DiffDrive<double>().calibrate(u, r.calib_start);  // (s, θ) with the guess
      dr = advance(dr, st[0], st[1]);
    }
    truth_at[t.ns()] = x;
    (void)est.process<"wheels">(t, u);
    if (k % fix_every == 0) {
      const Eigen::Matrix2d R = Eigen::Rotation2Dd(x.z()).toRotationMatrix();
      const Eigen::Vector2d z = x.head<2>() + R * truth.lever + o.fix_sigma * wolfpack::io::drawVector<2>(n01, rng);
      (void)est.process<"gnss">(t, GnssPlanarFix{.p = z, .covariance = Eigen::Matrix2d::Identity() * o.fix_sigma * o.fix_sigma});
    }
    if (est.keyframesMade() != made) {
      made = est.keyframesMade();
      const SolveReport s = est.solve();
      ++r.solves;
      if (!s.solved && s.residuals > 0) ++r.solves_failed;
    }
  }
  for (const auto& [ns, h] : est.tree().trajectory()) keep(*est.tree().frame(h));
  r.keyframes = est.keyframesMade();
  const auto& sensor = est.tree().sensor<0>();
  r.calib = sensor.blocks.state.get<key::Intrinsics<3>>().coeffs();
  r.lever = est.tree().sensor<1>().blocks.state.get<key::ExtrinsicP>().coeffs();
  Eigen::MatrixXd P;
  if (!o.fix_calibration && est.backend().covariance(est.tree(), Estimator::TreeT::sensorRef(0), 0, P))
    r.calib_sigma = P.diagonal().cwiseSqrt();
  ErrorStats position, heading;
  for (const auto& [ns, e] : estimate_at) {
    const Eigen::Vector3d& gt = truth_at.at(ns);
    position.add((e.head<2>() - gt.head<2>()).norm());
    heading.add(std::abs(std::remainder(e.z() - gt.z(), 2 * kPi)));
  }
  r.position_rmse = position.rmse();
  r.position_max = position.max;
  r.heading_rmse = heading.rmse();
  r.dr_final_error = (dr.head<2>() - x.head<2>()).norm();
  r.health = describe(est.health());
  return r;
}

}  // namespace wolfpack::examples::diff_drive
