// The feature tracker in a whole 2D Problem: odometry + simulated point features along a straight
// corridor. Keyframes voted when the tracks drop below min_tracks (at the expected stamps, derived
// below by hand), one PointFeature2d per origin↔keyframe match, the track matrix bounded, and a solve
// that recovers the noise-free trajectory from perturbed estimates — with the odometry factors
// removed too, so the point features alone do it. Then the tracker joining the odometry's keyframes
// (incoming at a keyframe, and last at a keyframe broadcast after it).
#include "support/time.hpp"

#include <wolfpack/plugins/odometry/odometry.hpp>
#include <wolfpack/plugins/point_features/point_feature_tracker.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/params/load.hpp>
#include <wolfpack/problem/problem_json.hpp>
#include <wolfpack/solver/ceres/backend.hpp>
#include <wolfpack/solver/ceres/backend_params_json.hpp>

#include <Eigen/Core>

#include <cmath>
#include <span>
#include <string>
#include <vector>

using namespace wolfpack;
using wolfpack::test::at;

namespace {
using Estimator = Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>,
                          Sensor<"points", PointFeatureSensor, PointFeatureTracker>, CeresBackend>;

// The robot drives along +x at 1 m/s, heading 0. Points at x = 0.25 + 0.5 k, y = ±1 (id 2k, 2k+1),
// seen when 0 < x_point − x_robot ≤ 4 m (ahead, within range): no point is ever exactly on an edge
// at the 10 Hz capture stamps.
motion::Pose2<double> truth(double t) { return motion::Pose2<double>(Eigen::Vector2d(t, 0.0), lie::SO2d(0.0)); }
std::vector<PointObservation2d> observe(double t) {
  std::vector<PointObservation2d> out;
  const auto x = truth(t);
  for (int k = 0; k < 60; ++k)
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector2d p(0.25 + 0.5 * k, side ? -1.0 : 1.0);
      const Eigen::Vector2d z = x.R.inverse().act(p - x.p);
      if (z.x() > 0 && z.x() <= 4.0) out.push_back({2 * k + side, z, Eigen::Matrix2d::Identity() * 1e-4});
    }
  return out;
}

Estimator::Params handParams() {
  Estimator::Params p;
  p.first_frame.mode = PriorMode::kFactor;
  p.first_frame.blocks[0].value = Eigen::Vector2d::Zero();
  p.first_frame.blocks[0].sigma = Eigen::Vector2d::Constant(0.001);
  p.first_frame.blocks[1].value = Eigen::Matrix<double, 1, 1>::Zero();
  p.first_frame.blocks[1].sigma = Eigen::Matrix<double, 1, 1>::Constant(0.001);
  auto& odom = std::get<0>(p.processors);
  odom.vote.enabled = false;  // the tracker makes the keyframes
  odom.time_tolerance = 0.05;
  auto& tracker = std::get<1>(p.processors);
  tracker.time_tolerance = 0.05;
  tracker.min_tracks = 10;
  p.backend.max_iterations = 100;
  return p;
}

// Odometry then points at 10 Hz up to t_end (points first when points_first).
void drive(Estimator& est, double t_end, bool points_first = false) {
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  auto obs = observe(0.0);
  REQUIRE(est.process<"points">(at(0.0), std::span<const PointObservation2d>(obs)) == motion::Status::kOk);
  for (int k = 1; k <= static_cast<int>(t_end * 10 + 0.5); ++k) {
    const double t0 = 0.1 * (k - 1), t1 = 0.1 * k;
    const auto a = truth(t0), b = truth(t1);
    const Eigen::Vector2d dp = a.R.inverse().act(b.p - a.p);
    const Eigen::Vector3d u(dp.x(), dp.y(), b.R.angle() - a.R.angle());
    obs = observe(t1);
    if (points_first) REQUIRE(est.process<"points">(at(t1), std::span<const PointObservation2d>(obs)) == motion::Status::kOk);
    REQUIRE(est.process<"odom">(at(t1), u) == motion::Status::kOk);
    if (!points_first) REQUIRE(est.process<"points">(at(t1), std::span<const PointObservation2d>(obs)) == motion::Status::kOk);
  }
}

std::vector<double> keyframeStamps(const Estimator& est) {
  std::vector<double> out;
  for (const auto& [ns, h] : est.tree().trajectory()) out.push_back(est.tree().frame(h)->t.seconds());
  return out;
}

// Every PointFeature2d links consecutive keyframes; the count per later keyframe.
std::vector<std::size_t> factorsPerKeyframe(const Estimator& est) {
  const std::vector<double> kf = keyframeStamps(est);
  std::vector<std::size_t> count(kf.size(), 0);
  est.tree().factors<PointFeature2d>().forEach([&](auto, const auto& n) {
    const double ti = est.tree().frame(n.owner[0].template as<Estimator::FrameT>())->t.seconds();
    const double tj = est.tree().frame(n.owner[2].template as<Estimator::FrameT>())->t.seconds();
    std::size_t j = 0;
    while (j < kf.size() && std::abs(kf[j] - tj) > 1e-9) ++j;
    REQUIRE(j < kf.size());
    REQUIRE(j > 0);
    CHECK(std::abs(kf[j - 1] - ti) < 1e-9);  // consecutive keyframes
    ++count[j];
  });
  return count;
}

}  // namespace

TEST_CASE("feature_tracker: keyframes when tracks drop below min_tracks, one factor per match, trajectory recovered") {
  // By hand: at a keyframe at x_K the visible points are x_K < x ≤ x_K + 4, all tracked from there
  // (the old tracks continued, the others new): 8 x-values × 2 sides. The robot at x keeps those
  // with x_point > x; min_tracks = 10 needs 5 x-values, i.e. the robot short of the 4th value
  // x_K + 1.75 (x_K = 0; 1.5 on the later keyframes, whose values are x_K + 0.05 …). At t = 0 the
  // values are 0.25 … 3.75: the capture at 1.8 s keeps 1.75 … 3.75 minus 1.75, 8 tracks < 10, so the
  // tracker votes at last = 1.7 s, where 10 tracks (1.75 … 3.75) match the origin: 10 factors.
  // From 1.7 the values are 1.75 … 5.25: the capture at 3.3 keeps 3.75 … 5.25 (8 tracks): keyframe
  // at 3.2 with the 10 tracks 3.25 … 5.25. From then on every 1.5 s: keyframes 0, 1.7, 3.2, 4.7,
  // 6.2, 7.7, 9.2 for a 10 s run, 10 factors each.
  for (bool keep_odometry : {true, false}) {
    INFO((keep_odometry ? "with" : "without") << " the odometry factors");
    Estimator est(handParams());
    drive(est, 10.0);
    REQUIRE(est.tree().check().ok());
    const std::vector<double> kf = keyframeStamps(est);
    INFO([&] { std::string s; for (double x : kf) s += std::to_string(x) + " "; return s; }());
    REQUIRE(kf.size() == 7);
    const double expected[] = {0.0, 1.7, 3.2, 4.7, 6.2, 7.7, 9.2};
    for (std::size_t i = 0; i < kf.size(); ++i) CHECK(kf[i] == Approx(expected[i]).margin(1e-9));
    const auto& tr = est.processorOf<"points">();
    CHECK(tr.stats().keyframes_voted == 6);
    CHECK(tr.trackerStats().factors == 60);
    CHECK(est.tree().factors<PointFeature2d>().size() == 60);
    CHECK(factorsPerKeyframe(est) == std::vector<std::size_t>{0, 10, 10, 10, 10, 10, 10});
    // The odometry split its buffer at each voted keyframe (0.1 s in its past): one factor per gap.
    CHECK(est.tree().factors<Odom2dProcessor::Factor>().size() == 6);
    // The track matrix holds origin and last only (incoming became last): the 16 tracks of the
    // origin keyframe at 9.2 s (9.25 … 12.75), 12 of which last (10.0 s) continues (10.25 … 12.75);
    // its 13.25 and 13.75 start no track before a keyframe.
    CHECK(tr.trackMatrix().numCaptures() == 2);
    CHECK(tr.trackMatrix().numTracks() == 16);
    CHECK(tr.trackerStats().tracks_alive == 12);

    // Start every keyframe but the first away from the truth, optionally drop the odometry, solve.
    if (!keep_odometry) {
      std::vector<tree::NodeRef> odom;
      est.tree().factors<Odom2dProcessor::Factor>().forEach([&](auto h, auto&) { odom.push_back(Estimator::TreeT::ref(h)); });
      for (const auto& r : odom) REQUIRE(est.tree().remove(r));
      REQUIRE(est.tree().factors<Odom2dProcessor::Factor>().size() == 0);
    }
    int i = 0;
    for (const auto& [ns, h] : est.tree().trajectory()) {
      if (i++ == 0) continue;
      auto& f = *est.tree().frame(h);
      f.blocks.state.get<key::P>().setValue(lie::R2d(Eigen::Vector2d(f.blocks.state.get<key::P>().coeffs() + Eigen::Vector2d(0.3, -0.2 * i))));
      f.blocks.state.get<key::O>().setValue(lie::SO2d(0.05 * i));
    }
    const SolveReport r = est.solve();
    INFO(r.brief);
    REQUIRE(r.solved);
    CHECK(r.final_cost < 1e-12);
    REQUIRE(est.tree().check().ok());
    for (const auto& [ns, h] : est.tree().trajectory()) {
      const auto& f = *est.tree().frame(h);
      const auto x = truth(f.t.seconds());
      INFO("keyframe at " << f.t.seconds());
      CHECK((f.blocks.state.get<key::P>().coeffs() - x.p).norm() < 1e-6);
      CHECK(std::abs(f.blocks.state.get<key::O>().value().minus(x.R)[0]) < 1e-6);
    }
  }
}

TEST_CASE("feature_tracker: joins the keyframes another processor makes, before or after its capture") {
  // Odometry keyframes every second, the tracker's vote off. From the keyframe at n s the tracked
  // values are n+0.25 … n+3.75 (8), of which the robot at n+1 keeps n+1.25 … n+3.75: 6 values, 12
  // factors per keyframe. Points before odometry: the keyframe at n s is broadcast after the capture
  // at n s is last (keyframeCreated closes last); odometry first: the capture finds the keyframe (joins incoming).
  for (bool points_first : {false, true}) {
    INFO("points first: " << points_first);
    auto p = handParams();
    std::get<0>(p.processors).vote.enabled = true;
    std::get<0>(p.processors).vote.max_time_span = 0.999;
    std::get<1>(p.processors).min_tracks = 0;
    Estimator est(p);
    drive(est, 5.0, points_first);
    REQUIRE(est.tree().check().ok());
    CHECK(keyframeStamps(est).size() == 6);
    const auto& tr = est.processorOf<"points">();
    CHECK(tr.stats().keyframes_voted == 0);
    CHECK(tr.stats().keyframes_joined == 5);
    CHECK(factorsPerKeyframe(est) == std::vector<std::size_t>{0, 12, 12, 12, 12, 12});
    const SolveReport r = est.solve();
    CHECK(r.final_cost < 1e-12);
  }
}

TEST_CASE("feature_tracker: bad features are refused with their status and change nothing") {
  Estimator est(handParams());
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  std::vector<PointObservation2d> bad{{1, Eigen::Vector2d(std::nan(""), 0.0), Eigen::Matrix2d::Identity()}};
  CHECK(est.process<"points">(at(0.0), std::span<const PointObservation2d>(bad)) == motion::Status::kNonFinite);
  bad[0].point = Eigen::Vector2d(1.0, 0.0);
  bad[0].covariance = -Eigen::Matrix2d::Identity();
  CHECK(est.process<"points">(at(0.0), std::span<const PointObservation2d>(bad)) == motion::Status::kBadCovariance);
  CHECK(est.processorOf<"points">().stats().refused == 2);
  CHECK(est.processorOf<"points">().trackMatrix().numTracks() == 0);
  CHECK(est.tree().check().ok());
}

TEST_CASE("feature_tracker: the time-span vote and max_new_features") {
  // min_tracks off, max_time_span 0.95 s: the capture at origin + 1.0 s votes, the keyframe lands at
  // last = origin + 0.9 s: keyframes 0, 0.9, 1.8, 2.7, 3.6, 4.5 in 5 s. max_new_features = 12: at
  // t = 0 only the first 12 of the 16 visible features start tracks (x = 0.25 … 2.75, in the order the
  // sensor lists them), so the keyframe at 0.9 matches 1.25 … 2.75: 8 factors. Later keyframes need
  // fewer than 12 new features, so every visible point is tracked: from x_K the values in
  // (x_K, x_K + 4] that exceed x_K + 0.9 — 1.8: 2.25 … 4.75 (12 factors), 2.7: 2.75 … 5.75 (14),
  // 3.6: 3.75 … 6.25 (12), 4.5: 4.75 … 7.25 (12).
  auto p = handParams();
  std::get<1>(p.processors).min_tracks = 0;
  std::get<1>(p.processors).max_time_span = 0.95;
  std::get<1>(p.processors).max_new_features = 12;
  Estimator est(p);
  drive(est, 5.0);
  REQUIRE(est.tree().check().ok());
  const std::vector<double> kf = keyframeStamps(est);
  REQUIRE(kf.size() == 6);
  for (std::size_t i = 0; i < kf.size(); ++i) CHECK(kf[i] == Approx(0.9 * static_cast<double>(i)).margin(1e-9));
  CHECK(factorsPerKeyframe(est) == std::vector<std::size_t>{0, 8, 12, 14, 12, 12});
  CHECK(est.processorOf<"points">().stats().keyframes_voted == 5);
  const SolveReport r = est.solve();
  CHECK(r.final_cost < 1e-12);
}

// A Problem with a FeatureTracker reads its parameters from JSON (it did not compile: no reader).
TEST_CASE("feature_tracker: its parameters are read from JSON, and a misspelled key is named") {
  const char* text = R"({
    "first_frame": {"mode": "factor", "state": {"P": {"value": [0, 0], "sigma": [0.001, 0.001]},
                                                "O": {"value": [0], "sigma": [0.001]}}},
    "sensors": {
      "odom": {"processors": {"odom2d": {"vote": {"enabled": false}, "time_tolerance": 0.05}}},
      "points": {"processors": {"point_feature_tracker": {"time_tolerance": 0.05, "min_tracks": 10,
                                                          "max_time_span": 2.5, "max_new_features": 40,
                                                          "loss": {"type": "huber", "scale": 1.5}}}}
    },
    "solver": {"max_iterations": 100}
  })";
  params::Reader root = params::Reader::fromText(text);
  const Estimator::Params p = readProblemParams<Estimator>(root);
  root.finish();
  const auto& tracker = std::get<1>(p.processors);
  CHECK(tracker.time_tolerance == 0.05);
  CHECK(tracker.min_tracks == 10);
  CHECK(tracker.max_time_span == 2.5);
  CHECK(tracker.max_new_features == 40);
  CHECK(tracker.loss.kind == tree::Loss::Kind::kHuber);
  CHECK(tracker.loss.scale == 1.5);
  // The JSON run and the hand-filled parameters with the same values make the same keyframes.
  Estimator::Params h = handParams();
  auto& tracker_h = std::get<1>(h.processors);
  tracker_h.max_time_span = 2.5;
  tracker_h.max_new_features = 40;
  tracker_h.loss = {tree::Loss::Kind::kHuber, 1.5};
  Estimator a(p), b(h);
  drive(a, 3.0);
  drive(b, 3.0);
  CHECK(keyframeStamps(a) == keyframeStamps(b));

  nlohmann::json doc = params::parse(text);
  doc["sensors"]["points"]["processors"]["point_feature_tracker"]["min_track"] = 3;
  params::Reader bad(doc);
  static_cast<void>(readProblemParams<Estimator>(bad));
  try {
    bad.finish();
    FAIL("a misspelled key was accepted");
  } catch (const params::Error& e) {
    CHECK(std::string(e.what()) == "[wolfpack.param.unknown_key] /sensors/points/processors/point_feature_tracker/min_track: "
                                   "unknown key, did you mean \"min_tracks\"?");
  }
}

// The headers' "Minimal use" blocks (cmake/check_doc_snippets.cmake compares them), on this file's Problem.
TEST_CASE("doc snippets: point_feature_tracker.hpp and feature_tracker.hpp", "[docs]") {
  Estimator est(handParams());
  TimeStamp t = at(0.0);
  REQUIRE(est.process<"odom">(t, Eigen::Vector3d::Zero()) == motion::Status::kOk);  // the first keyframe
  {
    // doc-snippet: plugins/point_features/include/wolfpack/plugins/point_features/point_feature_tracker.hpp
    using Points = Sensor<"points", PointFeatureSensor, PointFeatureTracker>;
    std::vector<PointObservation2d> obs{{.id = 4, .point = Eigen::Vector2d(2.0, 0.5)}};
    est.process<"points">(t, std::span<const PointObservation2d>(obs));
    // doc-snippet-end
    static_assert(std::is_same_v<Estimator, Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>, Points, CeresBackend>>);
  }
  t = at(0.1);
  const std::vector<PointObservation2d> features = observe(0.1);
  // doc-snippet: include/wolfpack/problem/processors/feature_tracker.hpp
  using Cam = Sensor<"points", PointFeatureSensor, PointFeatureTracker>;
  est.process<"points">(t, std::span<const PointObservation2d>(features));
  // doc-snippet-end
  // The documented sensor is the one this estimator runs (the alias alone would compare with itself).
  static_assert(std::is_same_v<Estimator, Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>, Cam, CeresBackend>>);
  CHECK(est.processorOf<"points">().stats().processed == 2);
  CHECK(est.processorOf<"points">().stats().refused == 0);
}
