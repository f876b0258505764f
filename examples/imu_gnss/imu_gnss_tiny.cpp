// examples/imu_gnss/imu_gnss_tiny.cpp — runTiny(): the example's inputs and parameters through the
// fixed-capacity back-end of solver/tiny/ instead of the Problem with Ceres, so the two are compared
// on the same run (imu_gnss --backend tiny, benchmarks/backends_bench).
#include "imu_gnss.hpp"

#include <wolfpack/solver/tiny/imu_fix_window.hpp>

#include <chrono>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

namespace wolfpack::examples::imu_gnss {
namespace {
constexpr std::size_t kWindow = 10;
constexpr std::size_t kCapacity = 64;  // IMU samples between two fixes (the board's)
using Window = solver::tiny::ImuFixWindow<double, kWindow, kCapacity>;

// The Problem's parameters as the tiny window's; what it cannot do is named.
Window::Params tinyParams(const Estimator::Params& p, motion::NavState<double>& x0, Window::Bias& b0,
                          Window::BlockVec& sigma0) {
  auto fail = [](const std::string& why) { throw std::invalid_argument("imu_gnss --backend tiny: " + why); };
  if (p.manager.window != kWindow) fail("the window must be " + std::to_string(kWindow) + " keyframes (tree_manager.window)");
  if (p.manager.oldest != OldestPolicy::kMarginalize) fail("the oldest keyframe must be marginalized (tree_manager.oldest)");
  Window::Params w;
  w.imu = std::get<0>(p.processors).model.params();
  const BlockInit& lever = std::get<1>(p.sensors).static_params[meta::IndexOf<key::ExtrinsicP, GnssSensor::StaticKeys>];
  if (!lever.fixed || lever.sigma || !lever.value || lever.value->size() != 3)
    fail("the lever arm must be given and fixed (it is not estimated)");
  w.lever = *lever.value;
  const tree::Loss& loss = std::get<1>(p.processors).loss;
  if (loss.kind != tree::Loss::Kind::kHuber && loss.kind != tree::Loss::Kind::kNone) fail("the fix loss must be huber or none");
  w.huber = loss.kind == tree::Loss::Kind::kHuber ? loss.scale : 0.0;
  if (p.first_frame.mode != PriorMode::kFactor) fail("first_frame.mode must be \"factor\" (a prior)");
  using Keys = Estimator::Composition::FrameKeys;
  const BlockInit& bp = p.first_frame.blocks[meta::IndexOf<key::P, Keys>];
  const BlockInit& bv = p.first_frame.blocks[meta::IndexOf<key::V, Keys>];
  const BlockInit& bo = p.first_frame.blocks[meta::IndexOf<key::O, Keys>];
  const BlockInit& bb = std::get<0>(p.sensors).dynamic_params[meta::IndexOf<key::ImuBias, ImuSensor::DynamicKeys>];
  auto sized = [&](const BlockInit& b, int value, int sigma, const char* name) {
    if (!b.sigma) fail(std::string(name) + " needs a sigma (the tiny window's prior is on every block)");
    if ((b.value && b.value->size() != value) || b.sigma->size() != sigma) fail(std::string(name) + ": wrong size");
  };
  sized(bp, 3, 3, "first_frame P");
  sized(bv, 3, 3, "first_frame V");
  sized(bo, 4, 3, "first_frame O");
  sized(bb, 6, 6, "the IMU bias B");
  const Eigen::Vector4d q = bo.value ? Eigen::Vector4d(*bo.value) : Eigen::Vector4d(0, 0, 0, 1);  // (x, y, z, w)
  x0 = motion::NavState<double>(bp.value ? Eigen::Vector3d(*bp.value) : Eigen::Vector3d::Zero(),
                                bv.value ? Eigen::Vector3d(*bv.value) : Eigen::Vector3d::Zero(),
                                lie::SO3d(Eigen::Quaterniond(q(3), q(0), q(1), q(2)).normalized()));
  b0 = bb.value ? Window::Bias(*bb.value) : Window::Bias::Zero();
  sigma0 << *bp.sigma, *bv.sigma, *bo.sigma, *bb.sigma;
  w.first_sigma = sigma0;
  return w;
}
}  // namespace

Report runTiny(const Inputs& in, Estimator::Params params, const RunOptions& opt) {
  using Clock = std::chrono::steady_clock;
  if (opt.perturbation.bad_data || opt.perturbation.outage_start >= 0)
    throw std::invalid_argument("imu_gnss --backend tiny: clean streams only (no --bad-data, no --outage)");
  const std::optional<Report::Rest> rest = prepareParams(in, params, opt);
  motion::NavState<double> x0;
  Window::Bias b0;
  Window::BlockVec sigma0;
  const Window::Params wp = tinyParams(params, x0, b0, sigma0);
  const auto w = std::make_unique<Window>(wp);  // ~85 KB: not for the stack
  Report r;
  r.rest = rest;
  r.lever = wp.lever;
  r.lever_truth = in.lever;
  r.outliers = in.outliers;
  const bool have_truth = !in.truth.empty();
  auto truthAt = [&](TimeStamp t) { return io::interpolate(in.truth, t); };
  auto estimate = [](const Window::Keyframe& k) {
    return KeyframeEstimate{k.x.p(), k.x.v(), Eigen::Quaterniond(k.x.R.rotation())};
  };
  std::map<solver::tiny::FixResult, std::size_t> fix_refused;
  std::vector<double> solve_ms, latency_us;  // per fix; per IMU sample (addImu + stateNow)
  solve_ms.reserve(in.fixes.size());
  latency_us.reserve(in.imu.size());

  const auto wall0 = Clock::now();
  w->start(in.imu.front().t, x0, b0, sigma0);
  std::size_t next_fix = 0;
  for (std::size_t k = 0; k < in.imu.size(); ++k) {
    const ImuSample& s = in.imu[k];
    if (k > 0) {  // sample 0 is the first keyframe's stamp
      const auto t0 = Clock::now();
      const motion::Status st = w->addImu(s.t, s.u);
      static_cast<void>(w->stateNow());
      latency_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      if (st != motion::Status::kOk) ++r.refused.imu[st];
      if (st == motion::Status::kBufferFull)
        throw std::invalid_argument("imu_gnss --backend tiny: more than 64 IMU samples between two fixes at " +
                                    std::to_string((s.t - in.imu.front().t).seconds()) + " s");
      ++r.imu_samples;
    }
    const TimeStamp next_t = k + 1 < in.imu.size() ? in.imu[k + 1].t : TimeStamp::fromNanoseconds(INT64_MAX);
    for (; next_fix < in.fixes.size() && in.fixes[next_fix].t < next_t; ++next_fix) {
      const io::PositionFix& f = in.fixes[next_fix];
      if (f.t < in.imu.front().t) {
        ++r.fixes_outside_imu;
        continue;
      }
      const std::size_t marginalized = w->marginalized();
      const Window::Keyframe leaving = w->keyframe(0);
      const auto t0 = Clock::now();
      const solver::tiny::FixResult fr = w->addFix(f.t, f.p, f.sigma);
      solve_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      ++r.fixes;
      ++r.solves;
      if (fr != solver::tiny::FixResult::kOk) {
        ++fix_refused[fr];
        if (fr == solver::tiny::FixResult::kSolveFailed) ++r.failed_solves;
        continue;
      }
      if (w->marginalized() > marginalized) r.trajectory[leaving.t.ns()] = estimate(leaving);
      const Window::Keyframe& kf = w->newest();
      if (have_truth) {
        const io::EurocState x = truthAt(kf.t);
        const KeyframeEstimate e = estimate(kf);
        r.online.add((e.p - x.p).norm());
        r.online_yaw_deg.add(yawErrorDeg(e.q, x.q));
      }
    }
  }
  r.fixes_outside_imu += in.fixes.size() - next_fix;
  r.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  r.data_seconds = (in.imu.back().t - in.imu.front().t).seconds();
  r.keyframes = w->marginalized() + w->size();
  r.solve_ms = quantiles(solve_ms);
  r.imu_latency_us = quantiles(latency_us);
  for (std::size_t i = 0; i < w->size(); ++i) r.trajectory[w->keyframe(i).t.ns()] = estimate(w->keyframe(i));
  r.bias = w->newest().b;
  scoreAgainstTruth(in, opt.perturbation, w->newest().t, r);
  for (std::size_t i = 0; i < w->size(); ++i) {
    const Window::Keyframe& k = w->keyframe(i);
    if (k.hasFix()) r.fix_residuals_m.push_back((k.fix - (k.x.p() + k.fix_dt * k.x.v() + k.x.R.rotation() * wp.lever)).norm());
  }
  std::size_t refused = 0;
  for (const auto& [why, n] : fix_refused) refused += n;
  std::ostringstream health;
  health << "  tiny window: " << r.fixes - refused << " of " << r.fixes << " fixes used";
  for (const auto& [why, n] : fix_refused) health << ", " << n << ' ' << solver::tiny::toString(why);
  health << "; " << w->marginalized() << " keyframes marginalized (priors reset " << w->priorResets() << ")\n";
  r.health = health.str();
  return r;
}

}  // namespace wolfpack::examples::imu_gnss
