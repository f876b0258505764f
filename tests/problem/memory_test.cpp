// The Problem's heap: no allocation per sample between keyframes, a bounded number per keyframe,
// and flat memory over a long sliding window (pool slots, bytes live on the heap, the back-end's
// mirror). This executable owns the global operator new (tests/support/counting_allocator.hpp).
#include "problem/imu_pose.hpp"
#include "support/counting_allocator.hpp"  // this executable's global operator new (one TU only)
#include "support/pool_capacity.hpp"

#include <wolfpack/plugins/odometry/odometry.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace wolfpack::test {
namespace {

using ImuWindow = imupose::Estimator<SlidingWindow>;

/// The IMU + pose Problem of imu_pose.hpp in a window of 10 keyframes, fed cycle by cycle: the IMU
/// votes a keyframe every `per_keyframe` samples, the pose fix joins it, the back-end is updated.
struct ImuRun {
  std::int64_t per_keyframe;
  imupose::AtRest imu;
  std::vector<imupose::Vector6d> u;
  PoseMeasurement<Space3d> fix = imupose::fixAtOrigin();
  ImuWindow est;
  std::int64_t k = 0;  // the last sample's index

  static ImuWindow::Params params(std::int64_t per_keyframe) {
    ImuWindow::Params p = imupose::params<ImuWindow>(double(per_keyframe) / 200.0);
    p.manager.window = 10;
    return p;
  }
  explicit ImuRun(std::int64_t n) : per_keyframe(n), u(imu.samples(20000)), est(params(n)) {
    REQUIRE(est.process<"imu">(imu.stamp(0), u[0]) == motion::Status::kOk);
  }
  const imupose::Vector6d& data(std::int64_t i) const { return u[static_cast<std::size_t>(i) % u.size()]; }
  motion::Status sample() {
    ++k;
    return est.process<"imu">(imu.stamp(k), data(k));
  }
  /// One keyframe cycle (no allocation counting); false if anything was refused or no keyframe came.
  bool cycle() {
    const std::size_t made = est.keyframesMade();
    for (std::int64_t i = 0; i < per_keyframe; ++i)
      if (sample() != motion::Status::kOk) return false;
    if (est.process<"pose">(imu.stamp(k), fix) != motion::Status::kOk) return false;
    est.backend().update(est.tree());
    return est.keyframesMade() == made + 1;
  }
};

}  // namespace

TEST_CASE("problem: no heap allocation on IMU samples between keyframes; a bounded count on keyframe samples") {
  ImuRun run(200);  // a keyframe every second at 200 Hz
  for (int c = 0; c < 20; ++c) {  // warm-up: the window fills, slides, and is solved
    REQUIRE(run.cycle());
    if (c % 5 == 4) REQUIRE(run.est.solve().solved);
  }
  std::int64_t plain_samples = 0, plain_allocations = 0, keyframe_samples = 0, keyframe_max = 0;
  for (int c = 0; c < 20; ++c) {
    for (std::int64_t i = 0; i < run.per_keyframe; ++i) {
      const std::size_t made = run.est.keyframesMade();
      const heap::Snapshot before = heap::snapshot();
      const motion::Status s = run.sample();
      const heap::Snapshot d = heap::snapshot() - before;
      REQUIRE(s == motion::Status::kOk);
      if (run.est.keyframesMade() == made) {
        ++plain_samples;
        plain_allocations += d.allocations;
      } else {
        ++keyframe_samples;
        keyframe_max = std::max(keyframe_max, d.allocations);
      }
    }
    REQUIRE(run.est.process<"pose">(run.imu.stamp(run.k), run.fix) == motion::Status::kOk);
    run.est.backend().update(run.est.tree());
    if (c % 5 == 4) REQUIRE(run.est.solve().solved);  // a solve moves the bias: the buffer re-integrates
  }
  CHECK(plain_samples == 20 * 199);
  CHECK(plain_allocations == 0);
  CHECK(keyframe_samples == 20);
  // Measured (g++ 12, libstdc++, Release): 18 allocations at most per keyframe sample — the new
  // frame's time-index node, the link lists of the new frame, capture, feature and factor, the
  // feature's Eigen measurement and covariance, the change log's growth.
  INFO("allocations of the costliest keyframe sample: " << keyframe_max);
  CHECK(keyframe_max <= 18);
  CHECK(run.est.tree().check().ok());
}

TEST_CASE("problem: a tree-only sliding window keeps its pools and its heap flat over 10^5 keyframes") {
  using Odom = Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>, SlidingWindow>;
  Odom::Params p;
  p.first_frame.mode = PriorMode::kFactor;
  p.first_frame.blocks[0].value = Eigen::Vector2d::Zero();
  p.first_frame.blocks[0].sigma = Eigen::Vector2d::Constant(0.01);
  p.first_frame.blocks[1].value = Eigen::Matrix<double, 1, 1>::Zero();
  p.first_frame.blocks[1].sigma = Eigen::Matrix<double, 1, 1>::Constant(0.01);
  auto& odom = std::get<0>(p.processors);
  odom.vote.max_time_span = 0;
  odom.vote.max_buffer_length = 4;  // a keyframe every 4 samples (25 Hz at 100 Hz)
  odom.time_tolerance = 0.005;
  p.manager.window = 10;
  Odom est(p);
  const Eigen::Vector3d increment(0.005, 0.0001, 0.001);  // 0.5 m/s, 0.1 rad/s
  std::int64_t k = 0;
  auto keyframes = [&](std::size_t until) {
    while (est.keyframesMade() < until) {
      if (est.process<"odom">(TimeStamp::fromNanoseconds(k * 10'000'000), increment) != motion::Status::kOk) return false;
      ++k;
    }
    return true;
  };
  REQUIRE(keyframes(20));  // the first window and its slide
  const PoolCapacity pools = poolCapacity(est.tree());
  REQUIRE(keyframes(10'000));
  CHECK(poolCapacity(est.tree()) == pools);
  const heap::Snapshot at_1e4 = heap::snapshot();
  REQUIRE(keyframes(100'000));
  const heap::Snapshot grown = heap::snapshot() - at_1e4;
  CHECK(poolCapacity(est.tree()) == pools);
  INFO("pool slots " << pools.total() << "; bytes live grew by " << grown.live() << " over 9·10^4 keyframes ("
                     << grown.allocations << " allocations)");
  // Measured: exactly 0 bytes between keyframes 10^4 and 10^5 — every node, list and Eigen buffer
  // of a keyframe is freed when the window drops it; a byte per keyframe would show as 9·10^4.
  // (Before the Problem drained a tree-only change log, it grew by 29 MB here: 326 B/keyframe.)
  CHECK(grown.live() == 0);
  CHECK(est.tree().numFrames() == 10);
  CHECK(est.tree().check().ok());
}

TEST_CASE("problem: the Ceres back-end's mirror stays flat over 2000 keyframes of an IMU sliding window") {
  // A keyframe every 0.1 s, so that 2000 keyframes stay quick; a solve every 10 keyframes, so that
  // every keyframe is solved at least once before the window fixes it as its oldest (solving less
  // often than once per window fixes dead-reckoned keyframes, and the estimate drifts away).
  ImuRun run(20);
  std::size_t checked = 0;
  PoolCapacity pools;
  for (int kf = 1; kf <= 2000; ++kf) {
    REQUIRE(run.cycle());
    if (kf >= 20) {  // the window is full: 10 keyframes × (P, V, O, bias), 9 IMU factors + 10 pose fixes
      CHECK(run.est.backend().numBlocks() == 40);
      CHECK(run.est.backend().numFactors() == 19);
      ++checked;
    }
    if (kf % 10 != 0) continue;
    const SolveReport r = run.est.solve();
    INFO("keyframe " << kf << ": " << r.brief);
    REQUIRE(r.solved);
    if (kf >= 20) CHECK(r.blocks == 40);
    if (kf == 20) {
      pools = poolCapacity(run.est.tree());
    } else if (kf > 20) {
      CHECK(poolCapacity(run.est.tree()) == pools);
    }
  }
  CHECK(checked == 1981);
  CHECK(run.est.tree().numFrames() == 10);
  CHECK(run.est.tree().check().ok());
}

}  // namespace wolfpack::test
