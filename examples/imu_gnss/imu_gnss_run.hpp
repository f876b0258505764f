// examples/imu_gnss/imu_gnss_run.hpp — run()'s body as a template over the Problem type, so that
// the same run compiles with each back-end in a TU of its own: imu_gnss_estimator.cpp (the
// Estimator, CeresBackend) and imu_gnss_eigen.cpp (EigenEstimator). Private to the example.
#pragma once

#include "imu_gnss.hpp"

#include <wolfpack/problem/profiler.hpp>

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <type_traits>
#include <vector>

namespace wolfpack::examples::imu_gnss::detail {

// The bad-data run's IMU gaps (imu_gnss_estimator.cpp).
bool droppedSample(const Perturbation& bad, std::size_t k);

template <class E>
KeyframeEstimate readFrame(const E& est, tree::Handle<typename E::FrameT> h) {
  const auto& f = *est.tree().frame(h);
  const auto& s = f.blocks.state;
  return {s.template get<key::P>().coeffs(), s.template get<key::V>().coeffs(),
          Eigen::Quaterniond(s.template get<key::O>().value().rotation())};
}

/// Every sample through an estimator of type E (see run()); `params` already prepared (prepareParams).
template <class E>
Report runWith(const Inputs& in, const typename E::Params& params, const std::optional<Report::Rest>& rest,
               const RunOptions& opt) {
  using Clock = std::chrono::steady_clock;
  E est(params);
  Report r;
  r.rest = rest;
  r.lever_truth = in.lever;
  r.outliers = in.outliers;
  const bool have_truth = !in.truth.empty();
  auto truthAt = [&](TimeStamp t) { return io::interpolate(in.truth, t); };

  std::vector<double> solve_ms, latency_us;
  solve_ms.reserve(in.fixes.size() + 1024);
  latency_us.reserve(in.imu.size());
  Profiler prof(in.imu.size() + 16);
  const Profiler::Section sec_imu = prof.add("imu process+state"), sec_fix = prof.add("gnss process"),
                          sec_solve = prof.add("solve"), sec_read = prof.add("read window");
  std::size_t made = 0;
  auto solveIfNewKeyframe = [&] {
    if (est.keyframesMade() == made) return;
    made = est.keyframesMade();
    const auto t0 = Clock::now();
    const SolveReport s = est.solve();
    const auto t1 = Clock::now();
    prof.record(sec_solve, t1 - t0);
    solve_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    const ScopedTimer read(prof, sec_read);
    ++r.solves;
    if (!s.solved && s.residuals > 0) ++r.failed_solves;  // no residual yet (first keyframe): nothing to solve
    for (const auto& [ns, h] : est.tree().trajectory()) r.trajectory[ns] = readFrame(est, h);
    if (have_truth) {
      const auto& last = *est.tree().frame(est.tree().lastFrame());
      const io::EurocState x = truthAt(last.t);
      const KeyframeEstimate e = readFrame(est, est.tree().lastFrame());
      r.online.add((e.p - x.p).norm());
      r.online_yaw_deg.add(yawErrorDeg(e.q, x.q));
      if (opt.nees) {
        // δ = truth ⊖ estimate in the blocks' tangents (p: vector, R: right, R = R̂ Exp(δθ)).
        const tree::NodeRef kf = E::TreeT::ref(est.tree().lastFrame());
        using Keys = typename E::Composition::FrameKeys;
        const std::vector<tree::BlockRef> pose{{kf, meta::IndexOf<key::P, Keys>}, {kf, meta::IndexOf<key::O, Keys>}};
        Eigen::MatrixXd P;
        if (est.backend().covariance(est.tree(), pose, P) && P.rows() == 6) {
          Vector6d d;
          d << x.p - e.p, lie::SO3d(e.q).inverse().compose(lie::SO3d(x.q)).log();
          r.nees.push_back(d.dot(P.ldlt().solve(d)));
          r.reported_p_sigma.push_back(std::sqrt(P.topLeftCorner<3, 3>().trace()));
        }
      }
    }
  };
  auto count = [](std::map<motion::Status, std::size_t>& m, motion::Status s) {
    if (s != motion::Status::kOk) ++m[s];
  };

  const Perturbation& bad = opt.perturbation;
  const Duration nominal = in.imu.size() > 1 ? in.imu[1].t - in.imu[0].t : Duration::fromSeconds(0.005);
  std::size_t next_fix = 0;
  const auto wall0 = Clock::now();
  const std::size_t every_percent = std::max<std::size_t>(1, in.imu.size() / 100);
  for (std::size_t k = 0; k < in.imu.size(); ++k) {
    const ImuSample& s = in.imu[k];
    // Bad data, when asked: IMU gaps (detail::droppedSample), a NaN and a stale sample every 10 s,
    // a NaN and a repeated fix every 50th fix.
    if (droppedSample(bad, k)) continue;
    if (k > 0 && (s.t - in.imu[k - 1].t) * 2 > nominal * 3) ++r.imu_gaps;
    if (bad.bad_data && (k % 6000 == 20 || k == 24300)) ++r.imu_gaps;
    const auto t0 = Clock::now();
    count(r.refused.imu, est.template process<"imu">(s.t, s.u));
    motion::NavState<double> x;
    static_cast<void>(est.state(s.t, x));
    const auto t1 = Clock::now();
    prof.record(sec_imu, t1 - t0);
    latency_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    ++r.imu_samples;
    if (bad.bad_data && k % 2000 == 1000) {
      Vector6d nan_u = s.u;
      nan_u[2] = std::nan("");
      count(r.refused.imu, est.template process<"imu">(s.t + Duration::fromNanoseconds(1), nan_u));
      count(r.refused.imu, est.template process<"imu">(in.imu[k - 1].t, in.imu[k - 1].u));
    }
    solveIfNewKeyframe();
    for (; next_fix < in.fixes.size() && in.fixes[next_fix].t <= s.t; ++next_fix) {
      const io::PositionFix& f = in.fixes[next_fix];
      if (f.t < in.imu.front().t) {  // before the IMU: no keyframe to join, reported as such
        ++r.fixes_outside_imu;
        continue;
      }
      const GnssFix fix{f.p, Eigen::Matrix3d::Identity() * (f.sigma * f.sigma)};
      {
        const ScopedTimer timer(prof, sec_fix);
        count(r.refused.gnss, est.template process<"gnss">(f.t, fix));
      }
      ++r.fixes;
      if (bad.bad_data && next_fix % 50 == 25) {
        count(r.refused.gnss, est.template process<"gnss">(f.t, fix));  // repeated
        GnssFix nan_fix = fix;
        nan_fix.p.x() = std::nan("");
        count(r.refused.gnss, est.template process<"gnss">(f.t + Duration::fromSeconds(0.01), nan_fix));
      }
      solveIfNewKeyframe();
    }
    if (opt.progress && k % every_percent == 0) opt.progress(static_cast<double>(k) / static_cast<double>(in.imu.size()));
  }
  r.fixes_outside_imu += in.fixes.size() - next_fix;  // after the last IMU sample
  r.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  r.data_seconds = (in.imu.back().t - in.imu.front().t).seconds();
  r.keyframes = est.keyframesMade();
  r.fixes_late = est.template processor<1>().stats().late;
  r.health = describe(est.health());
  r.imu_restarts = est.template processor<0>().stats().restarts;
  r.solve_ms = quantiles(solve_ms);
  r.imu_latency_us = quantiles(latency_us);
  std::ostringstream table;
  prof.print(table);
  r.profile = table.str();

  // Calibration: the newest keyframe's bias, the sensor's lever arm.
  const auto last = est.tree().lastFrame();
  est.tree().template captures<0>().forEach([&](auto, const auto& c) {
    if (c.frame == last && c.blocks.template active<key::ImuBias>()) r.bias = c.blocks.state.template get<key::ImuBias>().coeffs();
  });
  scoreAgainstTruth(in, opt.perturbation, est.tree().frame(last)->t, r);
  const Eigen::Vector3d lever = est.tree().template sensor<1>().blocks.state.template get<key::ExtrinsicP>().coeffs();
  r.lever = lever;
  // The final window's fix residuals, in metres.
  for (const auto& [ns, h] : est.tree().trajectory()) {
    const KeyframeEstimate e = readFrame(est, h);
    for (const auto& f : in.fixes)
      if (f.t.ns() == ns) r.fix_residuals_m.push_back((f.p - (e.p + e.q * lever)).norm());
  }
  if constexpr (std::is_same_v<E, Estimator>)
    if (opt.at_end) opt.at_end(est);
  return r;
}

}  // namespace wolfpack::examples::imu_gnss::detail
