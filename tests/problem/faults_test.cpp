// Faults a deployed estimator meets (issue 14; docs/tree.md §3, rules 6 and 10): an IMU that stops
// and resumes, its clock jumping back or forward by an hour, a stream of only NaN, a pose stream in
// another frame than the IMU's (a frame mix-up). Each is handled
// by a named rule, shows in health(), and the estimate stays valid: finite, at rest at the origin.
#include "support/time.hpp"

#include "problem/imu_pose.hpp"

#include <wolfpack/problem/health.hpp>

#include <catch2/catch.hpp>

#include <iostream>
#include <limits>
#include <numbers>
#include <string>

namespace wolfpack::test {
namespace {

using FaultEstimator = imupose::Estimator<SlidingWindow>;

/// An IMU at rest (200 Hz) with a pose fix at the origin every 20th sample (10 Hz), 10-keyframe window.
struct Rig {
  imupose::AtRest imu;
  FaultEstimator est{[] {
    auto p = imupose::params<FaultEstimator>(0.5);
    p.manager.window = 10;
    return p;
  }()};
  std::int64_t k = 0;            // the next sample's index on the true clock
  Duration imu_clock_error{};    // what the IMU's clock adds to the true stamp
  PoseMeasurement<Space3d> fix = imupose::fixAtOrigin();  // what the pose sensor reports
  ProcessorHealth health(std::size_t i) const { return est.health().processors[i]; }

  /// `seconds` of data; returns how many IMU samples came back with `expect` (and REQUIREs the rest kOk).
  std::size_t run(double seconds, motion::Status expect = motion::Status::kOk, bool imu_on = true) {
    std::size_t n_expect = 0;
    const std::int64_t end = k + static_cast<std::int64_t>(seconds * imu.rate);
    for (; k < end; ++k) {
      const TimeStamp t = imu.stamp(k);
      if (imu_on) {
        const motion::Status s = est.process<"imu">(t + imu_clock_error, imu.sample());
        if (s == expect) ++n_expect;
        else REQUIRE(s == motion::Status::kOk);
      }
      if (k % 20 == 0) static_cast<void>(est.process<"pose">(t, fix));  // 10 Hz on IMU stamps: each keyframe (0.5 s) gets one
      if (k % 100 == 0) {
        const SolveReport s = est.solve();
        INFO(s.brief);
        REQUIRE((s.solved || s.residuals == 0));  // nothing to solve yet at the first sample
      }
    }
    return n_expect;
  }

  /// The newest keyframe: finite, at rest at the origin (the fixes hold it there).
  void checkValid() {
    REQUIRE(est.tree().check().ok());
    const auto last = est.tree().lastFrame();
    const auto& b = est.tree().frame(last)->blocks.state;
    INFO("p " << b.get<key::P>().coeffs().transpose() << "  v " << b.get<key::V>().coeffs().transpose());
    CHECK(b.get<key::P>().coeffs().allFinite());
    CHECK(b.get<key::V>().coeffs().allFinite());
    CHECK(b.get<key::P>().coeffs().norm() < 0.05);
    CHECK(b.get<key::V>().coeffs().norm() < 0.05);
  }
};

}  // namespace

TEST_CASE("faults: an IMU that stops for 5 s and resumes restarts its chain; the fixes hold the state") {
  Rig r;
  r.run(5.0);
  r.run(5.0, motion::Status::kOk, /*imu_on=*/false);  // only fixes: no keyframe to join while the IMU is silent
  CHECK(r.run(5.0, motion::Status::kGap) == 1);        // the first sample after the gap restarts the chain
  const ProcessorHealth imu = r.health(0);
  CHECK(imu.stats.restarts == 1);
  CHECK(imu.statuses[static_cast<std::size_t>(motion::Status::kGap)] == 1);
  CHECK(r.health(1).stats.late > 0);  // the fixes of the silence found no keyframe: counted, not lost silently
  r.checkValid();
}

TEST_CASE("faults: an IMU clock that jumps back an hour is refused as out of order, and nothing else changes") {
  Rig r;
  r.run(5.0);
  const std::size_t frames = r.est.tree().numFrames();
  r.imu_clock_error = Duration::fromSeconds(-3600.0);
  CHECK(r.run(3.0, motion::Status::kOutOfOrder) == 600);
  CHECK(r.est.tree().numFrames() == frames);  // no keyframe from a clock in the past
  CHECK(r.health(0).statuses[static_cast<std::size_t>(motion::Status::kOutOfOrder)] == 600);
  r.checkValid();
  r.imu_clock_error = Duration{};  // the clock comes back: the stream continues after its last sample
  CHECK(r.run(3.0, motion::Status::kGap) == 1);  // 3 s without an accepted sample: the chain restarts
  r.checkValid();
}

TEST_CASE("faults: an IMU clock that jumps ahead an hour restarts the chain there; fixes on the true clock go late") {
  Rig r;
  r.run(5.0);
  r.imu_clock_error = Duration::fromSeconds(3600.0);
  CHECK(r.run(3.0, motion::Status::kGap) == 1);
  const ProcessorHealth imu = r.health(0);
  CHECK(imu.stats.restarts == 1);
  // The fixes, an hour behind the IMU's keyframes, can join none of them: late, counted.
  CHECK(r.health(1).stats.late > 0);
  REQUIRE(r.est.tree().check().ok());
  const auto last = r.est.tree().lastFrame();
  CHECK(r.est.tree().frame(last)->blocks.state.get<key::P>().coeffs().allFinite());
}

TEST_CASE("faults: a stream of only NaN is refused sample by sample; the state stays valid") {
  Rig r;
  r.run(5.0);
  const std::size_t frames = r.est.tree().numFrames();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 400; ++i, ++r.k)
    CHECK(r.est.process<"imu">(r.imu.stamp(r.k), imupose::Vector6d::Constant(nan)) == motion::Status::kNonFinite);
  CHECK(r.est.tree().numFrames() == frames);
  CHECK(r.health(0).statuses[static_cast<std::size_t>(motion::Status::kNonFinite)] == 400);
  r.checkValid();
  CHECK(r.run(2.0, motion::Status::kGap) == 1);  // 2 s of NaN is a gap: the chain restarts on the first real sample
  r.checkValid();
}

TEST_CASE("faults: a pose stream in another frame (a frame mix-up) is named by health(), a consistent one is not") {
  // No datum of a mix-up is wrong on its own; after a solve every factor kind's χ²/dim shows it.
  Rig good;
  good.run(10.0);
  const Health ok = good.est.health();
  REQUIRE_FALSE(ok.factors.empty());
  for (const FactorConsistency& c : ok.factors) {
    CAPTURE(c.factor, c.chi2PerDim());
    CHECK_FALSE(c.disagrees());
  }
  CHECK(describe(ok).find("DISAGREEMENT") == std::string::npos);
  {
    auto& est = good.est;
    // doc-snippet: include/wolfpack/problem/consistency.hpp
    for (const FactorConsistency& c : factorConsistency(est.tree()))
      if (c.disagrees()) std::cerr << c.factor << ": chi2/dim " << c.chi2PerDim() << '\n';
    // doc-snippet-end
  }
  CHECK(describe(ok).find("factors after the last solve: Motion") != std::string::npos);

  Rig mixed;  // the pose source's frame is y-up, the IMU's z-up: the fixes say "tilted 90°"
  mixed.fix.R = lie::SO3d::exp(Eigen::Vector3d(std::numbers::pi / 2, 0.0, 0.0));
  mixed.run(10.0);
  const Health bad = mixed.est.health();
  bool named = false;
  for (const FactorConsistency& c : bad.factors) {
    CAPTURE(c.factor, c.chi2PerDim());
    named = named || c.disagrees();
  }
  CHECK(named);
  INFO(describe(bad));
  CHECK(describe(bad).find("DISAGREEMENT: ") != std::string::npos);
  CHECK(bad.processors[1].refused() == 0);  // nothing is refused: each fix is a plausible datum
  REQUIRE(mixed.est.tree().check().ok());
  CHECK(mixed.est.tree().frame(mixed.est.tree().lastFrame())->blocks.state.get<key::P>().coeffs().allFinite());
}

}  // namespace wolfpack::test
