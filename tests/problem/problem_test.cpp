// A whole Problem: processors, keyframe broadcast and join, buffer split, Ceres back-end.
#include "support/jacobian_check.hpp"
#include "support/time.hpp"

#include "problem/hello_world.hpp"

#include <wolfpack/io/tum.hpp>
#include <wolfpack/tree/estimates.hpp>
#include <wolfpack/tree/tree_dot.hpp>
#include <wolfpack/tree/tree_io.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <sstream>

namespace wolfpack::test {
namespace {
using hello::Estimator;
using hello::World;

// Runs the hello world for `seconds`: odometry at 10 Hz, range-bearing at 1 Hz (offset 0.5 s, so
// its captures wait for the odometry's keyframes or vote their own).
template <class E>
void run(E& est, const World& w, double seconds, std::mt19937* rng = nullptr) {
  for (int k = 1; k <= static_cast<int>(seconds * 10); ++k) {
    const double t0 = 0.1 * (k - 1), t1 = 0.1 * k;
    REQUIRE(est.template process<"odom">(at(t1), World::increment(t0, t1)) == motion::Status::kOk);
    if (k % 10 == 0) {
      const auto obs = w.observe(t1, rng, rng ? 0.01 : 0, rng ? 0.002 : 0);
      REQUIRE(est.template process<"rb">(at(t1), std::span<const RangeBearingObservation>(obs)) == motion::Status::kOk);
    }
  }
}

// Odometry alone for 1.5 s (keyframes at 0 … 1 s), and a pose fix with σ 0.1 to feed the "fix" sensor.
void driveOdometryOnly(Estimator& est) {
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  for (int k = 1; k <= 15; ++k) est.process<"odom">(at(0.1 * k), World::increment(0.1 * (k - 1), 0.1 * k));
}
PoseMeasurement<Space2d> someFix() {
  PoseMeasurement<Space2d> fix;
  fix.covariance = 0.01 * Eigen::Matrix3d::Identity();
  return fix;
}

// A position fix with a per-capture offset b (a dynamic parameter: z = p + b), to check that
// processors other than the motion ones make factors on their captures' blocks (issue 11).
struct FixOffset {
  static constexpr meta::FixedString kName{"b"};
  template <class S, int Dim>
  using Group = lie::Rn<S, Dim>;
};
struct OffsetFixSensor {
  using StaticKeys = meta::TypeList<>;
  using DynamicKeys = meta::TypeList<FixOffset>;
};
struct OffsetFix : FactorOn<Space2d, 2, FrameBlock<key::P>, CaptureBlock<FixOffset>> {
  static constexpr meta::FixedString kName{"OffsetFix"};
  Eigen::Vector2d z = Eigen::Vector2d::Zero();
  Eigen::Matrix2d sqrt_info = Eigen::Matrix2d::Identity();
  bool operator()(const lie::Map<const lie::R2d>& p, const lie::Map<const lie::R2d>& b, Residual& r,
                  Jacobian<lie::R2d>* J_p, Jacobian<lie::R2d>* J_b) const {
    r = sqrt_info * (p.coeffs() + b.coeffs() - z);
    if (J_p) *J_p = sqrt_info;
    if (J_b) *J_b = sqrt_info;
    return true;
  }
};
struct OffsetFixPolicy {
  using Measurement = PositionMeasurement<Space2d>;
  using Factor = OffsetFix;
  static std::optional<Factor> factor(const Measurement& m) {
    const auto W = sqrtInformation(m.covariance);
    if (!W) return std::nullopt;
    OffsetFix f;
    f.z = m.p;
    f.sqrt_info = *W;
    return f;
  }
  static const auto& vector(const Measurement& m) { return m.p; }
  static const auto& covariance(const Measurement& m) { return m.covariance; }
};
using OffsetFixEstimator = Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>,
                                   Sensor<"fix", OffsetFixSensor, AbsoluteProcessor<"offset_fix", OffsetFixPolicy>>,
                                   KeepAll, CeresBackend>;

}  // namespace

TEST_CASE("problem: hello world — odometry keyframes, range-bearing joins them, Ceres recovers the extrinsics") {
  World w;
  Estimator est(hello::params(/*estimate_extrinsics=*/true));
  // A wrong initial guess of the sensor's position: the solve must find (0.2, 0).
  est.tree().sensor<1>().blocks.state.get<key::ExtrinsicP>().setValue(lie::R2d(Eigen::Vector2d(0.35, -0.1)));
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());  // the first datum makes the first keyframe
  run(est, w, 10.0);
  INFO([&] { std::ostringstream s; tree::print(s, est.tree(), {.depth = 4}); return s.str(); }());
  REQUIRE(est.tree().check().ok());
  CHECK(est.tree().numFrames() == 11);  // t = 0 … 10
  CHECK(est.tree().factors<RangeBearing2d>().size() > 20);
  CHECK(est.processor<1>().landmarksCreated() == 5);
  const SolveReport r = est.solve();
  INFO(r.brief);
  REQUIRE(r.solved);
  CHECK(r.final_cost < 1e-12);
  CHECK((est.tree().sensor<1>().blocks.state.get<key::ExtrinsicP>().coeffs() - Eigen::Vector2d(0.2, 0.0)).norm() < 1e-6);
  for (const auto& [ns, h] : est.tree().trajectory()) {
    const auto& f = *est.tree().frame(h);
    const auto truth = World::pose(f.t.seconds());
    CHECK((f.blocks.state.get<key::P>().coeffs() - truth.p).norm() < 1e-6);
  }
  // Landmarks are where the world has them.
  est.tree().landmarks<PointLandmark2d>().forEach([&](auto, const auto& n) {
    CHECK((n.blocks.state.template get<key::P>().coeffs() - w.landmarks[n.data.id]).norm() < 1e-6);
  });
  // The same estimate as plain values (tree/estimates.hpp), as a user writes it out.
  std::vector<io::TumPose> poses;
  std::map<int, Eigen::Vector2d> map;
  // doc-snippet: include/wolfpack/tree/estimates.hpp
  for (const auto& k : tree::keyframeEstimates(est.tree()))
    poses.push_back(io::tumPose(k.t, lie::SE2d(k.state.get<key::P>().coeffs(), k.state.get<key::O>())));
  for (const auto& l : tree::landmarkEstimates<PointLandmark2d>(est.tree())) map[l.id] = l.state.get<key::P>().coeffs();
  // doc-snippet-end
  REQUIRE(poses.size() == 11);
  for (const auto& p : poses) {
    CHECK((p.T_w_b.translation().head<2>() - World::pose(p.t.seconds()).p).norm() < 1e-6);
    CHECK(std::abs(io::planarPose(p).angle() - World::pose(p.t.seconds()).R.angle()) < 1e-6);
  }
  CHECK(poses.front().t < poses.back().t);
  REQUIRE(map.size() == 5);
  for (const auto& [id, p] : map) CHECK((p - w.landmarks[static_cast<std::size_t>(id)]).norm() < 1e-6);
  // state(t) inside the window, between two older keyframes (issue 11): from the interval's samples
  // and both keyframes' estimates; the odometry is exact here, so it is the truth at the sample.
  for (const double t : {0.05, 2.35, 5.0, 7.99, 9.3}) {
    motion::Pose2<double> x_past;
    REQUIRE(est.state(at(t), x_past));
    const double t_sample = std::floor(t * 10.0 + 1e-9) / 10.0;  // odometry at 10 Hz: the sample at or before t
    INFO("t " << t);
    CHECK((x_past.p - World::pose(t_sample).p).norm() < 1e-6);
    CHECK(std::abs(x_past.R.minus(World::pose(t_sample).R)[0]) < 1e-6);
  }
  motion::Pose2<double> before_start;
  CHECK_FALSE(est.state(at(-1.0), before_start));  // before the first keyframe
  // state(t) between keyframes: last keyframe ⊞ the odometry since.
  est.process<"odom">(at(10.05), World::increment(10.0, 10.05));
  motion::Pose2<double> x;
  REQUIRE(est.state(at(10.05), x));
  CHECK((x.p - World::pose(10.05).p).norm() < 1e-6);
}

// Issue 11, item 6: state(t) anywhere in the window. With odometry 3 % long and pose fixes of 0.1 mm
// at the keyframes, the keyframes sit at the truth, 1.5 cm from dead reckoning each; between two of
// them state(t) follows the odometry from the older one and meets both estimates (the misfit is
// shared by time).
TEST_CASE("problem: state(t) between older keyframes meets both keyframes' estimates") {
  Estimator est(hello::params(false));
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  PoseMeasurement<Space2d> fix;
  fix.covariance = 1e-8 * Eigen::Matrix3d::Identity();
  for (int k = 1; k <= 100; ++k) {
    const double t0 = 0.1 * (k - 1), t1 = 0.1 * k;
    REQUIRE(est.process<"odom">(at(t1), Eigen::Vector3d(World::increment(t0, t1) * 1.03)) == motion::Status::kOk);
    if (k % 10 == 0) {
      fix.p = World::pose(t1).p;
      fix.R = World::pose(t1).R;
      REQUIRE(est.process<"fix">(at(t1), fix) == motion::Status::kOk);
    }
  }
  REQUIRE(est.solve().solved);
  std::vector<std::pair<double, motion::Pose2<double>>> keyframes;
  for (const auto& [ns, h] : est.tree().trajectory()) {
    const auto& b = est.tree().frame(h)->blocks.state;
    keyframes.emplace_back(TimeStamp::fromNanoseconds(ns).seconds(),
                           motion::Pose2<double>(b.get<key::P>().coeffs(), b.get<key::O>().value()));
  }
  REQUIRE(keyframes.size() == 11);
  for (std::size_t i = 0; i + 1 < keyframes.size(); ++i) {
    const auto& [t_i, x_i] = keyframes[i];
    const auto& [t_j, x_j] = keyframes[i + 1];
    INFO("keyframes at " << t_i << " and " << t_j << " s");
    motion::Pose2<double> a, b, mid;
    REQUIRE(est.state(at(t_i), a));
    CHECK(a.minus(x_i).norm() < 1e-12);  // at the keyframe: its estimate
    REQUIRE(est.state(at(t_j - 0.01), b));  // the last sample before t_j: one sample short of x_j
    const double step = World::increment(t_j - 0.1, t_j).head<2>().norm() * 1.03;
    CHECK((b.p - x_j.p).norm() < 1.5 * step);
    REQUIRE(est.state(at(0.5 * (t_i + t_j)), mid));  // near the truth in between, as the keyframes are
    // Dead reckoning alone from x_i would be 1.5 % of 0.5 m (7.5 mm) off at mid-interval.
    CHECK((mid.p - World::pose(std::floor(5.0 * (t_i + t_j) + 1e-9) / 10.0).p).norm() < 0.002);
  }
}

// Issue 11: the covariance was one block's marginal only. The joint covariance of several blocks
// (two keyframes, the sensor's extrinsics, a fixed block) holds the cross terms.
TEST_CASE("problem: the back-end answers the joint covariance of a set of blocks, cross terms included") {
  World w;
  std::mt19937 rng(7);
  Estimator est(hello::params(/*estimate_extrinsics=*/true));
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  run(est, w, 10.0, &rng);
  REQUIRE(est.solve().solved);
  const auto& traj = est.tree().trajectory();
  const tree::NodeRef a = Estimator::TreeT::ref(std::next(traj.begin(), 4)->second);
  const tree::NodeRef b = Estimator::TreeT::ref(std::next(traj.begin(), 5)->second);
  const tree::NodeRef rb = Estimator::TreeT::sensorRef(1);
  // P of keyframes 4 and 5 (2 + 2), the extrinsic position (2), the fixed extrinsic orientation (1).
  const std::vector<tree::BlockRef> blocks{{a, 0}, {b, 0}, {rb, 0}, {rb, 1}};
  Eigen::MatrixXd P;
  REQUIRE(est.backend().covariance(est.tree(), blocks, P));
  REQUIRE(P.rows() == 7);
  REQUIRE(P.cols() == 7);
  INFO("joint covariance\n" << P);
  CHECK((P - P.transpose()).norm() <= 1e-12 * P.norm());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(P.topLeftCorner<6, 6>());
  CHECK(eig.eigenvalues().minCoeff() > 0.0);  // the estimated blocks are determined
  CHECK(P.row(6).norm() == 0.0);              // the fixed one has no uncertainty
  CHECK(P.col(6).norm() == 0.0);
  // Its diagonal blocks are the single-block marginals.
  for (int i = 0; i < 3; ++i) {
    Eigen::MatrixXd Pi;
    REQUIRE(est.backend().covariance(est.tree(), blocks[i].owner, blocks[i].key, Pi));
    CHECK((P.block<2, 2>(2 * i, 2 * i) - Pi).norm() <= 1e-9 * Pi.norm());
  }
  // Consecutive keyframes of an odometry chain move together: their x (and y) are correlated.
  const double corr_x = P(0, 2) / std::sqrt(P(0, 0) * P(2, 2)), corr_y = P(1, 3) / std::sqrt(P(1, 1) * P(3, 3));
  CHECK(corr_x > 0.5);
  CHECK(corr_y > 0.5);
  // Refused: a block twice, a block not in the solver.
  const std::vector<tree::BlockRef> twice{{a, 0}, {a, 0}};
  CHECK_FALSE(est.backend().covariance(est.tree(), twice, P));
  const std::vector<tree::BlockRef> absent{{a, 0}, {tree::NodeRef{}, 0}};
  CHECK_FALSE(est.backend().covariance(est.tree(), absent, P));
  CHECK(P.rows() == 7);  // untouched
}

TEST_CASE("problem: a keyframe voted inside the odometry buffer splits it there") {
  World w;
  auto p = hello::params(false);
  std::get<0>(p.processors).vote.max_time_span = 5.0;  // odometry would wait 5 s
  std::get<1>(p.processors).min_tracked = 100;         // range-bearing votes at every capture
  std::get<1>(p.processors).time_tolerance = 0.001;
  Estimator est(p);
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  for (int k = 1; k <= 20; ++k) est.process<"odom">(at(0.1 * k), World::increment(0.1 * (k - 1), 0.1 * k));
  // A range-bearing capture at 1.25 s (between odometry samples): its keyframe lands in the buffer.
  const auto obs = w.observe(1.25);
  REQUIRE(est.process<"rb">(at(1.25), std::span<const RangeBearingObservation>(obs)) == motion::Status::kOk);
  CHECK(est.processor<0>().stats().splits == 1);
  CHECK(est.processor<1>().stats().keyframes_voted == 1);
  CHECK(est.tree().numFrames() == 2);
  CHECK(est.tree().factors<Odom2dProcessor::Factor>().size() == 1);
  REQUIRE(est.tree().check().ok());
  // The motion factor covers exactly 0 → 1.25 s; the buffer now starts at 1.25 s.
  CHECK(est.processor<0>().preintegrator().origin() == at(1.25));
  const auto kf = est.tree().frameNear(at(1.25), Duration::fromSeconds(0.001));
  REQUIRE(kf);
  // The keyframe's initial guess came from the odometry: the true pose at 1.25 s (the split
  // sample is shared at constant twist, which is exact on this constant-twist path).
  CHECK((est.tree().frame(kf)->blocks.state.get<key::P>().coeffs() - World::pose(1.25).p).norm() < 1e-9);
  motion::Pose2<double> x;
  REQUIRE(est.state(at(2.0), x));
  CHECK((x.p - World::pose(2.0).p).norm() < 1e-9);
  const SolveReport r = est.solve();
  CHECK(r.final_cost < 1e-12);
}

// Found on MRCLAM (4 breaks of robot 2's chain): a keyframe just after the odometry's origin, with
// no sample integrated since, closed an empty buffer into a singular factor that was not made.
TEST_CASE("problem: a keyframe just after the motion origin waits for the data, the chain stays linked") {
  World w;
  auto p = hello::params(false);
  std::get<0>(p.processors).vote.max_time_span = 0.999;
  std::get<0>(p.processors).time_tolerance = 0.05;
  std::get<1>(p.processors).keyframes = TrackerKeyframes::kOwn;  // a keyframe at every capture
  std::get<1>(p.processors).time_tolerance = 0.001;
  Estimator est(p);
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  for (int k = 1; k <= 10; ++k) est.process<"odom">(at(0.1 * k), World::increment(0.1 * (k - 1), 0.1 * k));
  REQUIRE(est.tree().numFrames() == 2);  // the odometry's keyframe at 1.0 s: its buffer is now empty
  const auto obs = w.observe(1.02);
  REQUIRE(est.process<"rb">(at(1.02), std::span<const RangeBearingObservation>(obs)) == motion::Status::kOk);
  CHECK(est.tree().numFrames() == 3);
  for (int k = 11; k <= 12; ++k) est.process<"odom">(at(0.1 * k), World::increment(0.1 * (k - 1), 0.1 * k));
  CHECK(est.processor<0>().stats().invalid_factors == 0);
  CHECK(est.tree().factors<Odom2dProcessor::Factor>().size() == 2);  // 0 → 1.0 and 1.0 → 1.02 s
  CHECK(est.processor<0>().preintegrator().origin() == at(1.02));
  REQUIRE(est.tree().check().ok());
  CHECK(est.solve().final_cost < 1e-12);
}

TEST_CASE("problem: captures that arrive late join the keyframe within tolerance, or are counted late") {
  World w;
  auto p = hello::params(false);
  Estimator est(p);
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  for (int k = 1; k <= 15; ++k) est.process<"odom">(at(0.1 * k), World::increment(0.1 * (k - 1), 0.1 * k));
  // Keyframes exist at 0 and 1 s. A range-bearing capture stamped 1.02 s arrives now: it joins 1 s.
  auto obs = w.observe(1.02);
  est.process<"rb">(at(1.02), std::span<const RangeBearingObservation>(obs));
  CHECK(est.tree().factors<RangeBearing2d>().size() == obs.size());
  // One stamped 0.5 s (no keyframe within 0.05 s, older than the newest keyframe): it waits, and
  // the next keyframe (2 s) tells it it will never be joined.
  obs = w.observe(0.5);
  est.process<"rb">(at(0.5), std::span<const RangeBearingObservation>(obs));
  for (int k = 16; k <= 21; ++k) est.process<"odom">(at(0.1 * k), World::increment(0.1 * (k - 1), 0.1 * k));
  CHECK(est.processor<1>().stats().late == 1);
  CHECK(est.tree().factors<RangeBearing2d>().size() == w.observe(1.02).size());
  REQUIRE(est.tree().check().ok());
}

TEST_CASE("problem: bad data is refused with its status and changes nothing") {
  Estimator est(hello::params(false));
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  REQUIRE(est.process<"odom">(at(0.1), Eigen::Vector3d(0.05, 0, 0)) == motion::Status::kOk);
  CHECK(est.process<"odom">(at(0.2), Eigen::Vector3d(std::nan(""), 0, 0)) == motion::Status::kNonFinite);
  CHECK(est.process<"odom">(at(0.05), Eigen::Vector3d(0.05, 0, 0)) == motion::Status::kOutOfOrder);
  CHECK(est.process<"odom">(at(0.1), Eigen::Vector3d(0.05, 0, 0)) == motion::Status::kDuplicate);
  CHECK(est.processor<0>().stats().refused == 3);
  CHECK(est.processor<0>().preintegrator().size() == 1);
  std::vector<RangeBearingObservation> bad(1);
  bad[0].covariance = -Eigen::Matrix2d::Identity();
  CHECK(est.process<"rb">(at(0.1), std::span<const RangeBearingObservation>(bad)) == motion::Status::kBadCovariance);
  bad[0].range = std::numeric_limits<double>::infinity();
  CHECK(est.process<"rb">(at(0.1), std::span<const RangeBearingObservation>(bad)) == motion::Status::kNonFinite);
  PoseMeasurement<Space2d> m;
  m.p = Eigen::Vector2d(std::nan(""), 0);
  CHECK(est.process<"fix">(at(0.1), m) == motion::Status::kNonFinite);
  CHECK(est.tree().numFrames() == 1);
  // A fix (waiting for a keyframe at 0.1 s); the same reading again, or an older one, would count twice.
  PoseMeasurement<Space2d> good;
  good.covariance = 0.01 * Eigen::Matrix3d::Identity();
  const std::size_t factors = est.tree().factors<AbsolutePose<Space2d>>().size();
  REQUIRE(est.process<"fix">(at(0.1), good) == motion::Status::kOk);
  CHECK(est.process<"fix">(at(0.1), good) == motion::Status::kDuplicate);
  CHECK(est.process<"fix">(at(0.0), good) == motion::Status::kOutOfOrder);
  CHECK(est.tree().factors<AbsolutePose<Space2d>>().size() == factors);
  CHECK(est.processor<2>().stats().refused == 3);
  CHECK(est.tree().check().ok());
  motion::Pose2<double> x;
  REQUIRE(est.state(at(0.1), x));
  CHECK(x.p.x() == Approx(0.05));

  // Where the user looks: every datum by its status, per processor (health.hpp).
  const Health h = est.health();
  REQUIRE(h.processors.size() == 3);
  CHECK(h.processors[0].statuses[static_cast<std::size_t>(motion::Status::kDuplicate)] == 1);
  CHECK(h.processors[1].refused() == 2);
  CHECK(h.unused() == 8);
  CHECK_FALSE(h.clean());
  CHECK(describe(h) ==
        "  odom/odom2d: 5 data, 2 ok, 3 refused (1 non-finite, 1 out of order, 1 duplicate); late 0, factors not made 0, "
        "restarts 0\n"
        "  rb/range_bearing: 2 data, 0 ok, 2 refused (1 non-finite, 1 bad covariance); late 0, factors not made 0, "
        "restarts 0\n"
        "  fix/absolute_pose: 4 data, 1 ok, 3 refused (1 non-finite, 1 out of order, 1 duplicate); late 0, factors not "
        "made 0, restarts 0\n");
}

// One fix stamped an hour ahead made every later fix "out of order" (issue 14): a datum that would
// wait further than max_lead after the newest keyframe is refused and does not move the order.
TEST_CASE("problem: a fix far ahead of the newest keyframe is refused and blocks nothing") {
  Estimator est(hello::params(false));
  driveOdometryOnly(est);
  PoseMeasurement<Space2d> fix = someFix();
  const std::size_t factors = est.tree().factors<AbsolutePose<Space2d>>().size();
  CHECK(est.process<"fix">(at(3600.0), fix) == motion::Status::kTooFarAhead);
  CHECK(motion::describe(motion::Status::kTooFarAhead) ==
        "datum refused: stamped too far ahead of the newest keyframe (max_lead)");
  CHECK(est.processor<2>().stats().refused == 1);
  REQUIRE(est.process<"fix">(at(1.0), fix) == motion::Status::kOk);  // joins the keyframe at 1 s
  CHECK(est.tree().factors<AbsolutePose<Space2d>>().size() == factors + 1);
  // Within max_lead (60 s) a datum waits, as before.
  CHECK(est.process<"fix">(at(30.0), fix) == motion::Status::kOk);
  CHECK(est.tree().check().ok());
}

// One finite fix at 1e300 m, joined, corrupted the run for good (issue 14): a measurement longer
// than max_norm (1e7 by default) is refused as beyond the sensor's range and changes nothing.
TEST_CASE("problem: an implausibly far fix is refused and the estimate stays valid") {
  Estimator est(hello::params(false));
  driveOdometryOnly(est);
  PoseMeasurement<Space2d> fix = someFix();
  const std::size_t factors = est.tree().factors<AbsolutePose<Space2d>>().size();
  for (const double far : {1e300, 2e7}) {
    fix.p = Eigen::Vector2d(far, 0.0);
    CHECK(est.process<"fix">(at(1.0), fix) == motion::Status::kBeyondRange);
  }
  CHECK(est.processor<2>().stats().refused == 2);
  CHECK(est.tree().factors<AbsolutePose<Space2d>>().size() == factors);
  fix.p = World::pose(1.0).p;
  fix.R = World::pose(1.0).R;
  REQUIRE(est.process<"fix">(at(1.0), fix) == motion::Status::kOk);  // not blocked: refused data set no order
  CHECK(est.tree().factors<AbsolutePose<Space2d>>().size() == factors + 1);
  // The limit is a parameter (JSON "max_norm"); 0 turns it off.
  auto p = hello::params(false);
  std::get<2>(p.processors).max_norm = 0.0;
  Estimator open(p);
  open.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  fix.p = Eigen::Vector2d(2e7, 0.0);
  CHECK(open.process<"fix">(at(0.0), fix) == motion::Status::kOk);
  CHECK(est.tree().check().ok());
}

// A time tolerance longer than the buffer's span made the vote reuse the origin keyframe: nothing
// closed, the buffer filled, and every later sample was refused (issue 14: the IMU was lost).
TEST_CASE("problem: a time tolerance longer than the buffer's span does not stop the keyframes") {
  for (const double tolerance : {0.05, 100.0}) {
    auto p = hello::params(false);
    std::get<0>(p.processors).vote.max_time_span = 1e6;  // only the full-buffer vote fires
    std::get<0>(p.processors).time_tolerance = tolerance;
    Estimator est(p);
    REQUIRE(est.process<"odom">(at(0.0), Eigen::Vector3d::Zero()) == motion::Status::kOk);
    constexpr std::size_t kCapacity = std::remove_cvref_t<decltype(est.processor<0>().preintegrator())>::kCapacity;
    const int n = static_cast<int>(2 * kCapacity + 10);
    std::size_t refused = 0;
    for (int k = 1; k <= n; ++k)
      if (est.process<"odom">(TimeStamp::fromNanoseconds(k * 1'000'000LL), Eigen::Vector3d(1e-3, 0, 0)) != motion::Status::kOk)
        ++refused;
    INFO("time_tolerance " << tolerance);
    CHECK(refused == 0);
    // The vote fires one sample before the buffer is full: keyframes at (C − 1) and 2 (C − 1) ms.
    std::vector<std::int64_t> frames;
    for (const auto& [ns, h] : est.tree().trajectory()) frames.push_back(ns);
    const auto ms = [](std::size_t k) { return static_cast<std::int64_t>(k) * 1'000'000LL; };
    CHECK(frames == std::vector<std::int64_t>{0, ms(kCapacity - 1), ms(2 * (kCapacity - 1))});
    CHECK(est.processor<0>().stats().keyframes_voted == 2);
    CHECK(est.processor<0>().preintegrator().size() == static_cast<std::size_t>(n) - 2 * (kCapacity - 1));
    motion::Pose2<double> x;
    REQUIRE(est.state(TimeStamp::fromNanoseconds(n * 1'000'000LL), x));
    CHECK(x.p.x() == Approx(n * 1e-3));  // no sample lost
    CHECK(est.tree().check().ok());
  }
}

TEST_CASE("problem: a gap longer than max_gap restarts the motion chain instead of losing the sensor") {
  Estimator est(hello::params(false));
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  REQUIRE(est.process<"odom">(at(0.1), Eigen::Vector3d(0.05, 0, 0)) == motion::Status::kOk);
  CHECK(est.process<"odom">(at(5.0), Eigen::Vector3d(0.05, 0, 0)) == motion::Status::kGap);  // max_gap 1 s
  // The chain so far closed at its last sample (0.1 s); a new one starts at 5 s.
  CHECK(est.tree().numFrames() == 3);
  CHECK(est.processor<0>().stats().restarts == 1);
  CHECK(est.tree().frame(est.tree().lastFrame())->t == at(5.0));
  CHECK(est.tree().factors<Odom2dProcessor::Factor>().size() == 1);  // 0 → 0.1 s only: nothing spans the gap
  // The sensor is not lost: the next samples integrate from the new origin.
  REQUIRE(est.process<"odom">(at(5.1), Eigen::Vector3d(0.05, 0, 0)) == motion::Status::kOk);
  REQUIRE(est.process<"odom">(at(5.2), Eigen::Vector3d(0.05, 0, 0)) == motion::Status::kOk);
  CHECK(est.processor<0>().preintegrator().size() == 2);
  motion::Pose2<double> x;
  REQUIRE(est.state(at(5.2), x));
  CHECK(x.p.x() == Approx(0.05 + 0.1));  // the new keyframe started at the old chain's end
  CHECK(est.tree().check().ok());
}

TEST_CASE("problem: a sliding window keeps N keyframes and anchors the new oldest (fix, or a prior)") {
  World w;
  for (OldestPolicy policy : {OldestPolicy::kFix, OldestPolicy::kPrior}) {
    using E = hello::EstimatorWith<SlidingWindow>;
    auto p = hello::params<E>(false);
    p.manager.window = 5;
    p.manager.oldest = policy;
    E est(p);
    est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
    run(est, w, 12.0);
    REQUIRE(est.tree().check().ok());
    CHECK(est.tree().numFrames() == 5);
    CHECK(est.keyframesMade() == 13);
    CHECK(est.manager().removed_total == 8);
    const auto& oldest = *est.tree().frame(est.tree().firstFrame());
    CHECK(oldest.t == at(8.0));
    const auto& P = oldest.blocks.state.get<key::P>();
    if (policy == OldestPolicy::kFix) {
      CHECK(P.fixed());
    } else {
      CHECK_FALSE(P.fixed());
      CHECK(P.hasPrior());
    }
    // Landmarks seen only from removed keyframes went with them; the rest are constrained.
    est.tree().landmarks<PointLandmark2d>().forEach([&](auto, const auto& n) { CHECK_FALSE(n.constrained_by.empty()); });
    const SolveReport r = est.solve();
    INFO(r.brief);
    CHECK(r.solved);
    CHECK(r.final_cost < 1e-10);
    CHECK((est.tree().frame(est.tree().lastFrame())->blocks.state.get<key::P>().coeffs() - World::pose(12.0).p).norm() < 1e-6);
  }
}

TEST_CASE("problem: a dual-rate window keeps recent keyframes dense and older ones thinned") {
  World w;
  using E = hello::EstimatorWith<DualRateWindow>;
  auto p = hello::params<E>(false);
  p.manager.window = 8;
  p.manager.recent = 3;
  p.manager.rate = 2;
  E est(p);
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  run(est, w, 20.0);
  REQUIRE(est.tree().check().ok());
  CHECK(est.tree().numFrames() == 8);
  std::vector<double> stamps;
  for (const auto& [ns, h] : est.tree().trajectory()) stamps.push_back(est.tree().frame(h)->t.seconds());
  // The newest three (18, 19, 20 s) are 1 s apart; older than those, 2 s apart.
  INFO([&] { std::ostringstream s; for (double x : stamps) s << x << " "; return s.str(); }());
  REQUIRE(stamps.size() == 8);
  for (std::size_t i = 6; i < 8; ++i) CHECK(stamps[i] - stamps[i - 1] == Approx(1.0));
  for (std::size_t i = 1; i < 6; ++i) CHECK(stamps[i] - stamps[i - 1] == Approx(2.0));
  // Issue 11: the motion factors around a thinned keyframe are joined into one, so every pair of
  // consecutive keyframes, dense or sparse, is linked by motion (before: the sparse part had none).
  using Motion = Odom2dProcessor::Factor;
  CHECK(est.manager().joined_total > 0);
  CHECK(est.manager().unjoined_total == 0);
  CHECK(est.tree().factors<Motion>().size() == 7);
  std::set<std::pair<double, double>> linked;
  est.tree().factors<Motion>().forEach([&](auto, const auto& f) {
    const auto* a = est.tree().frame(f.owner[kFirstFramePlaceAt<Motion, 0>].template as<hello::Estimator::FrameT>());
    const auto* b = est.tree().frame(f.owner[kFirstFramePlaceAt<Motion, 1>].template as<hello::Estimator::FrameT>());
    REQUIRE((a && b));
    linked.emplace(a->t.seconds(), b->t.seconds());
  });
  for (std::size_t i = 1; i < 8; ++i) CHECK(linked.count({stamps[i - 1], stamps[i]}) == 1);
  const SolveReport r = est.solve();
  INFO(r.brief);
  CHECK(r.solved);
  CHECK(r.final_cost < 1e-10);  // noiseless data: the joined deltas are the odometry between them
  for (const auto& [ns, h] : est.tree().trajectory()) {
    const auto& f = *est.tree().frame(h);
    CHECK((f.blocks.state.get<key::P>().coeffs() - World::pose(f.t.seconds()).p).norm() < 1e-6);
  }
  // The oldest marginalized instead of fixed: one prior holds what the keyframes before it knew.
  p.manager.oldest = OldestPolicy::kMarginalize;
  E marg(p);
  marg.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  run(marg, w, 20.0);
  REQUIRE(marg.tree().check().ok());
  CHECK(marg.tree().numFrames() == 8);
  CHECK(marg.manager().marginalized_total > 0);
  CHECK(marg.manager().marginalize_failed == 0);
  CHECK(marg.tree().factors<MarginalPrior>().size() == 1);
  const SolveReport rm = marg.solve();
  INFO(rm.brief);
  CHECK(rm.solved);
  CHECK(rm.final_cost < 1e-10);
}

// Issue 11: remove_orphan_landmarks deleted the landmarks of the initial map that no keyframe had
// observed yet (SlidingWindow at its first slide, DualRateWindow at the first keyframe), and known
// ones once their observers left: a later sighting then made a new, estimated landmark.
TEST_CASE("problem: tree managers keep the initial map until observed, and a known landmark for good") {
  World w;
  auto check_map = [&](auto& est, const char* manager) {
    INFO(manager);
    // A full circle (period 62.8 s) with a window of 5 keyframes: landmark 0 is seen, left behind
    // with the keyframes that saw it, and seen again.
    run(est, w, 70.0);
    REQUIRE(est.tree().check().ok());
    std::map<int, int> count;
    est.tree().template landmarks<PointLandmark2d>().forEach([&](auto, const auto& n) {
      ++count[n.data.id];
      const auto& P = n.blocks.state.template get<key::P>();
      if (n.data.id == 0) {  // known: fixed where the map has it, never re-created
        CHECK(P.fixed());
        CHECK((P.coeffs() - w.landmarks[0]).norm() == 0.0);
      }
      if (n.data.id == 1) CHECK(P.hasPrior());  // known with σ: keeps its prior
      if (n.data.id == 9) {                     // never in range: untouched
        CHECK(n.constrained_by.empty());
        CHECK(P.coeffs() == Eigen::Vector2d(50.0, 50.0));
      }
    });
    CHECK(count[0] == 1);
    CHECK(count[1] == 1);
    CHECK(count[9] == 1);
    CHECK(est.manager().removed_total > 50);
    // 2, 3 and 4, each twice: an estimated landmark leaves with the last keyframe that saw it and is
    // made anew at its next sighting (with oldest: fix; kMarginalize keeps it); the map's 0, 1 and 9 are never made.
    CHECK(est.template processor<1>().landmarksCreated() == 6);
    const SolveReport r = est.solve();
    INFO(r.brief);
    CHECK(r.solved);
  };
  auto with_map = [&](auto p) {
    auto lm = [](int id, Eigen::Vector2d v, bool fixed, double sigma) {
      InitialLandmark l{"PointLandmark2d", id, {BlockInit{}}};
      l.blocks[0].value = v;
      l.blocks[0].fixed = fixed;
      if (sigma > 0) l.blocks[0].sigma = Eigen::Vector2d::Constant(sigma);
      return l;
    };
    p.map = {lm(0, w.landmarks[0], true, 0), lm(1, w.landmarks[1], false, 0.05), lm(9, {50.0, 50.0}, false, 0)};
    return p;
  };
  {
    using E = hello::EstimatorWith<SlidingWindow>;
    auto p = with_map(hello::params<E>(false));
    p.manager.window = 5;
    E est(p);
    est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
    check_map(est, "SlidingWindow");
  }
  {
    using E = hello::EstimatorWith<DualRateWindow>;
    auto p = with_map(hello::params<E>(false));
    p.manager.window = 6;
    p.manager.recent = 3;
    p.manager.rate = 2;
    E est(p);
    est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
    check_map(est, "DualRateWindow");
  }
}

// Issue 11: a factor on a capture's own block (CaptureBlock) was made only by the motion
// processors; the absolute processor passed no capture, Tree::addFactor returned null, and the
// fix was silently lost. Now its capture's blocks start from the sensor's dynamic parameters.
TEST_CASE("problem: an absolute processor's factor on a per-capture parameter is made and solved") {
  const Eigen::Vector2d b_true(0.3, -0.2);  // the receiver's offset, the same at every epoch
  {
    OffsetFix f;
    f.sqrt_info << 2.0, 0.0, 0.5, 3.0;
    const lie::R2d p(Eigen::Vector2d(1.0, 2.0)), b(b_true);
    f.z = p.coeffs() + b.coeffs();
    OffsetFix::Residual r;
    Eigen::Matrix2d J_p, J_b;
    REQUIRE(f(lie::Map<const lie::R2d>(p.coeffs().data()), lie::Map<const lie::R2d>(b.coeffs().data()), r, &J_p, &J_b));
    CHECK(r.norm() == 0.0);  // at its ground truth
    auto res = [&](const lie::R2d& p_, const lie::R2d& b_) {
      OffsetFix::Residual out;
      static_cast<void>(f(lie::Map<const lie::R2d>(p_.coeffs().data()), lie::Map<const lie::R2d>(b_.coeffs().data()), out,
                          nullptr, nullptr));
      return out;
    };
    checkJacobian(J_p, [&](const lie::R2d& p_) { return res(p_, b); }, p);
    checkJacobian(J_b, [&](const lie::R2d& b_) { return res(p, b_); }, b);
    CHECK((res(p, lie::R2d(Eigen::Vector2d(0.4, -0.2))) - f.sqrt_info * Eigen::Vector2d(0.1, 0.0)).norm() < 1e-12);  // off it
  }
  for (const bool fixed : {true, false}) {
    INFO((fixed ? "offset fixed at its true value" : "offset estimated, prior N(0, 1)"));
    OffsetFixEstimator::Params p;
    hello::anchorAtOrigin(p);
    std::get<0>(p.processors).vote.max_time_span = 0.999;
    std::get<0>(p.processors).time_tolerance = 0.05;
    std::get<1>(p.processors).time_tolerance = 0.05;
    auto& offset = std::get<1>(p.sensors).dynamic_params[0];
    offset.value = fixed ? Eigen::VectorXd(b_true) : Eigen::VectorXd(Eigen::Vector2d::Zero());
    offset.fixed = fixed;
    if (!fixed) offset.sigma = Eigen::Vector2d::Constant(1.0);
    OffsetFixEstimator est(p);
    est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
    for (int k = 1; k <= 100; ++k) {
      REQUIRE(est.process<"odom">(at(0.1 * k), World::increment(0.1 * (k - 1), 0.1 * k)) == motion::Status::kOk);
      if (k % 10 == 0) {
        PositionMeasurement<Space2d> z;
        z.p = World::pose(0.1 * k).p + b_true;
        z.covariance = 0.05 * 0.05 * Eigen::Matrix2d::Identity();
        REQUIRE(est.process<"fix">(at(0.1 * k), z) == motion::Status::kOk);
      }
    }
    REQUIRE(est.tree().check().ok());
    CHECK(est.tree().factors<OffsetFix>().size() == 10);  // 0 before: every fix lost
    CHECK(est.template processor<1>().stats().invalid_factors == 0);
    const SolveReport r = est.solve();
    INFO(r.brief);
    REQUIRE(r.solved);
    int captures = 0;
    est.tree().template captures<1>().forEach([&](auto, const auto& c) {
      ++captures;
      const auto& b = c.blocks.state.template get<FixOffset>();
      CHECK(b.fixed() == fixed);
      CHECK(b.hasPrior() == !fixed);
      if (fixed) return;
      // A free offset per epoch (σ 1 m against the fix's 0.05 m) takes up its own fix: p + b = z
      // but for the prior's pull, (0.05 / 1)² of b; and it moved from its prior mean 0.
      const Eigen::Vector2d p_kf = est.tree().frame(c.frame)->blocks.state.template get<key::P>().coeffs();
      const Eigen::Vector2d z = World::pose(c.t.seconds()).p + b_true;
      INFO("t " << c.t.seconds() << " b " << b.coeffs().transpose() << " p + b - z " << (p_kf + b.coeffs() - z).transpose());
      CHECK((p_kf + b.coeffs() - z).norm() < 0.003 * b.coeffs().norm() + 1e-6);
      CHECK(b.coeffs().norm() > 0.05);
    });
    CHECK(captures == 10);
    if (fixed)
      for (const auto& [ns, h] : est.tree().trajectory()) {
        const auto& f = *est.tree().frame(h);
        CHECK((f.blocks.state.get<key::P>().coeffs() - World::pose(f.t.seconds()).p).norm() < 1e-6);
      }
  }
}

// Issue 11: marginalization. On noiseless data every solve lands on the truth, so each keyframe is
// marginalized at the truth and the window's information is the batch's exactly: the newest
// keyframe's covariance in a 5-keyframe marginalizing window equals the one of KeepAll over the
// whole run; a window that fixes its oldest keyframe instead is overconfident.
TEST_CASE("problem: a marginalizing window keeps the batch's information; fixing the oldest does not") {
  World w;
  auto drive = [&](auto& est) {
    est.template process<"odom">(at(0.0), Eigen::Vector3d::Zero());
    std::size_t kfs = est.keyframesMade();
    for (int k = 1; k <= 120; ++k) {
      const double t0 = 0.1 * (k - 1), t1 = 0.1 * k;
      REQUIRE(est.template process<"odom">(at(t1), World::increment(t0, t1)) == motion::Status::kOk);
      if (k % 10 == 0) {
        const auto obs = w.observe(t1);
        REQUIRE(est.template process<"rb">(at(t1), std::span<const RangeBearingObservation>(obs)) == motion::Status::kOk);
      }
      if (est.keyframesMade() != kfs) {
        kfs = est.keyframesMade();
        const SolveReport r = est.solve();
        INFO(r.brief);
        REQUIRE(r.solved);
        REQUIRE(est.tree().check().ok());
      }
    }
  };
  auto newestCovariance = [](auto& est) {
    using TreeT = typename std::remove_reference_t<decltype(est)>::TreeT;
    const tree::NodeRef last = TreeT::ref(est.tree().lastFrame());
    const std::vector<tree::BlockRef> blocks{{last, 0}, {last, 1}};
    Eigen::MatrixXd P;
    REQUIRE(est.backend().covariance(est.tree(), blocks, P));
    return P;
  };
  Estimator batch(hello::params(false));
  drive(batch);
  const Eigen::MatrixXd P_batch = newestCovariance(batch);

  using E = hello::EstimatorWith<SlidingWindow>;
  auto p = hello::params<E>(false);
  p.manager.window = 5;
  p.manager.oldest = OldestPolicy::kMarginalize;
  E window(p);
  drive(window);
  CHECK(window.tree().numFrames() == 5);
  CHECK(window.manager().marginalized_total == 8);
  CHECK(window.manager().marginalize_failed == 0);
  CHECK(window.tree().factors<MarginalPrior>().size() == 1);  // each slide replaces the last one
  const Eigen::MatrixXd P_window = newestCovariance(window);
  INFO("batch\n" << P_batch << "\nmarginalizing window\n" << P_window);
  CHECK((P_window - P_batch).norm() <= 1e-6 * P_batch.norm());
  for (const auto& [ns, h] : window.tree().trajectory()) {
    const auto& f = *window.tree().frame(h);
    CHECK((f.blocks.state.get<key::P>().coeffs() - World::pose(f.t.seconds()).p).norm() < 1e-6);
  }
  CHECK(window.tree().landmarks<PointLandmark2d>().size() == 5);
  // The prior is in the printed tree and in the factor graph.
  std::ostringstream printed, dot;
  tree::print(printed, window.tree(), {.depth = 4});
  tree::writeDot(dot, window.tree());
  CHECK(printed.str().find("Priors") != std::string::npos);
  CHECK(dot.str().find("MarginalPrior") != std::string::npos);

  // The old anchoring: the new oldest fixed at its estimate, the information before it dropped.
  p.manager.oldest = OldestPolicy::kFix;
  E fixed(p);
  drive(fixed);
  const Eigen::MatrixXd P_fixed = newestCovariance(fixed);
  INFO("fixed\n" << P_fixed);
  CHECK(P_fixed.trace() < 0.5 * P_batch.trace());
}

// The prior's residual and its tangent Jacobians (the shared checker), at its linearization point
// (r = r̄ = 0) and off it, on a vector block and a rotation block.
TEST_CASE("factor: MarginalPrior's residual is r̄ + J (x ⊖ x̄), its Jacobians checked") {
  MarginalPrior f;
  const lie::R2d p_bar(Eigen::Vector2d(1.0, -2.0));
  const lie::SO2d o_bar(0.3);
  f.blocks = {{2, 2, p_bar.coeffs(), &MarginalPrior::minusOf<lie::R2d>}, {1, 2, o_bar.coeffs(), &MarginalPrior::minusOf<lie::SO2d>}};
  f.J = (Eigen::Matrix3d() << 2.0, 0.5, -1.0, 0.0, 3.0, 0.7, 0.0, 0.0, 1.5).finished();
  f.r_bar = Eigen::Vector3d::Zero();
  auto res = [&](const lie::R2d& p, const lie::SO2d& o) {
    const double* x[] = {p.coeffs().data(), o.coeffs().data()};
    Eigen::Vector3d r;
    REQUIRE(f.evaluate(x, r.data(), nullptr));
    return r;
  };
  CHECK(res(p_bar, o_bar).norm() == 0.0);
  const lie::R2d p(Eigen::Vector2d(1.2, -2.1));
  const lie::SO2d o(0.8);
  CHECK((res(p, o) - f.J * Eigen::Vector3d(0.2, -0.1, 0.5)).norm() < 1e-12);
  const double* x[] = {p.coeffs().data(), o.coeffs().data()};
  Eigen::Vector3d r;
  Eigen::MatrixXd J[2];
  REQUIRE(f.evaluate(x, r.data(), J));
  checkJacobian(Eigen::Matrix<double, 3, 2>(J[0]), [&](const lie::R2d& p_) { return res(p_, o); }, p);
  checkJacobian(Eigen::Matrix<double, 3, 1>(J[1]), [&](const lie::SO2d& o_) { return res(p, o_); }, o);
}

// Issue 14: startSolve() on a back-end without a solver thread set a request nobody served, and
// covariance() then waited for it for ever. Now it solves at once; poll() writes the estimate back.
TEST_CASE("problem: startSolve() without a solver thread solves at once; covariance() and poll() answer") {
  World w;
  Estimator est(hello::params(false));
  REQUIRE_FALSE(est.backend().params().threaded);
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  run(est, w, 3.0);
  est.startSolve();
  Eigen::MatrixXd P;
  REQUIRE(est.backend().covariance(est.tree(), Estimator::TreeT::ref(est.tree().firstFrame()), 0, P));
  CHECK(P.rows() == 2);
  CHECK(P(0, 0) > 0);
  CHECK(P(0, 0) < 0.01 * 0.01 * 1.0001);  // the first frame's prior bounds it
  REQUIRE(est.poll());
  CHECK(est.backend().lastReport().solved);
  CHECK_FALSE(est.poll());  // one solve, one result
}

}  // namespace wolfpack::test
