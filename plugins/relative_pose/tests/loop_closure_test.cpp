// The loop closer in a whole 2D Problem: biased odometry around a circle, a place sensor that
// recognizes the start, one RelativePose factor per revisit keyframe, and the end-of-loop error
// with and without the closures; the geometric and spatial gates.
#include "support/time.hpp"

#include <wolfpack/plugins/odometry/odometry.hpp>
#include <wolfpack/plugins/relative_pose/place_loop_closer.hpp>
#include <wolfpack/problem/problem.hpp>
#include <wolfpack/params/load.hpp>
#include <wolfpack/problem/problem_json.hpp>
#include <wolfpack/solver/ceres/backend.hpp>
#include <wolfpack/solver/ceres/backend_params_json.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

using namespace wolfpack;
using wolfpack::test::at;

namespace {
using Estimator = Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>,
                          Sensor<"place", PlaceSensor, PlaceLoopCloser>, CeresBackend>;

// A circle of one lap per 50 s at 0.5 m/s (radius 3.98 m), from the origin heading +x.
constexpr double kPeriod = 50.0, kSpeed = 0.5;
constexpr double kOmega = 2 * std::numbers::pi / kPeriod;
motion::Pose2<double> truth(double t) {
  const double th = kOmega * t, R = kSpeed / kOmega;
  return motion::Pose2<double>(Eigen::Vector2d(R * std::sin(th), R * (1 - std::cos(th))), lie::SO2d(th));
}
Eigen::Vector3d increment(double t0, double t1) {
  const auto a = truth(t0), b = truth(t1);
  const Eigen::Vector2d dp = a.R.inverse().act(b.p - a.p);
  return Eigen::Vector3d(dp.x(), dp.y(), b.R.angle() - a.R.angle());
}

// The place sensor: place 0 is the start; within kRadius of it the sensor reports the robot's pose in
// the frame of the first visit (the pose at t = 0), with σ = 1 cm, 0.005 rad (noise-free values).
constexpr double kRadius = 0.8;
std::optional<PlaceObservation> observePlace(double t) {
  const auto x = truth(t), first = truth(0.0);
  if ((x.p - first.p).norm() > kRadius) return std::nullopt;
  PlaceObservation o;
  o.place = 0;
  o.p = first.R.inverse().act(x.p - first.p);
  o.theta = x.R.minus(first.R)[0];
  if (t > 0) o.covariance = Eigen::Vector3d(1e-4, 1e-4, 2.5e-5).asDiagonal();
  return o;
}

Estimator::Params handParams() {
  Estimator::Params p;
  p.first_frame.mode = PriorMode::kFactor;
  p.first_frame.blocks[0].value = Eigen::Vector2d::Zero();
  p.first_frame.blocks[0].sigma = Eigen::Vector2d::Constant(0.001);
  p.first_frame.blocks[1].value = Eigen::Matrix<double, 1, 1>::Zero();
  p.first_frame.blocks[1].sigma = Eigen::Matrix<double, 1, 1>::Constant(0.001);
  auto& odom = std::get<0>(p.processors);
  odom.vote.max_time_span = 0.999;  // a keyframe every second
  odom.time_tolerance = 0.05;
  auto& closer = std::get<1>(p.processors);
  closer.time_tolerance = 0.05;
  closer.min_keyframes_apart = 5;
  p.backend.max_iterations = 100;
  return p;
}

// Odometry at 10 Hz with a scale bias (+4 % distance, −3 % angle), places at 1 Hz, up to t_end.
struct Run {
  std::vector<double> place_times;  // when the sensor reported a place
};
Run drive(Estimator& est, double t_end, bool places) {
  Run run;
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  if (places) {
    if (auto o = observePlace(0.0)) {
      REQUIRE(est.process<"place">(at(0.0), *o) == motion::Status::kOk);
      run.place_times.push_back(0.0);
    }
  }
  for (int k = 1; k <= static_cast<int>(t_end * 10 + 0.5); ++k) {
    const double t0 = 0.1 * (k - 1), t1 = 0.1 * k;
    Eigen::Vector3d u = increment(t0, t1);
    u.head<2>() *= 1.04;
    u[2] *= 0.97;
    REQUIRE(est.process<"odom">(at(t1), u) == motion::Status::kOk);
    if (places && k % 10 == 0)
      if (auto o = observePlace(t1)) {
        REQUIRE(est.process<"place">(at(t1), *o) == motion::Status::kOk);
        run.place_times.push_back(t1);
      }
  }
  return run;
}

double endError(Estimator& est, double t_end) {
  const auto* f = est.tree().frame(est.tree().lastFrame());
  REQUIRE(f);
  CHECK(f->t.seconds() == Approx(t_end));
  return (f->blocks.state.get<key::P>().coeffs() - truth(t_end).p).norm();
}

}  // namespace

TEST_CASE("loop_closure: a loop with biased odometry is closed at the revisit and the end error drops") {
  constexpr double kEnd = 51.0;
  // Without the place sensor: odometry only.
  Estimator open(handParams());
  drive(open, kEnd, false);
  REQUIRE(open.solve().solved);
  const double open_error = endError(open, kEnd);

  Estimator est(handParams());
  const Run run = drive(est, kEnd, true);
  // The sensor sees the start at t = 0, 1 (the first lap) and 49, 50, 51 (the revisit: chords 0.50,
  // 0.00, 0.50 m; 2 s away the chord is 1.0 m > kRadius).
  REQUIRE(run.place_times == std::vector<double>{0.0, 1.0, 49.0, 50.0, 51.0});
  REQUIRE(est.tree().check().ok());
  const auto& lc = est.processorOf<"place">();
  CHECK(lc.databaseSize() == 5);
  CHECK(lc.closureStats().searches == 5);
  // At t = 1 the only entry (t = 0) is 1 keyframe back (< 5): no candidate. At 49, 50, 51 the
  // entries at 0 and 1 s pass (the ones at 49, 50 are too recent): 2 candidates each.
  CHECK(lc.closureStats().candidates == 6);
  CHECK(lc.closureStats().closures == 3);
  CHECK(lc.closureStats().rejected_by_geometry == 0);
  // Exactly three closures, each from the first visit (t = 0, the oldest of equal candidates) to a
  // revisit keyframe, its feature on that keyframe's capture of the place sensor.
  const auto& factors = est.tree().factors<RelativePose<Space2d>>();
  REQUIRE(factors.size() == 3);
  std::vector<double> to;
  factors.forEach([&](auto, const auto& n) {
    const auto& fi = *est.tree().frame(n.owner[0].template as<Estimator::FrameT>());
    const auto& fj = *est.tree().frame(n.owner[2].template as<Estimator::FrameT>());
    CHECK(fi.t == at(0.0));
    to.push_back(fj.t.seconds());
    const auto* feat = est.tree().feature(n.feature);
    REQUIRE(feat);
    CHECK(feat->capture.kind == tree::NodeKind::kCapture);
    CHECK(feat->capture.type == 1);  // the place sensor
    // The measurement is the true relative pose (the first visit's report is the origin).
    const auto rel = truth(0.0).R.inverse().act(truth(fj.t.seconds()).p - truth(0.0).p);
    CHECK((n.factor.z_p - rel).norm() < 1e-12);
  });
  std::sort(to.begin(), to.end());
  CHECK(to == std::vector<double>{49.0, 50.0, 51.0});

  const SolveReport r = est.solve();
  INFO(r.brief);
  REQUIRE(r.solved);
  REQUIRE(est.tree().check().ok());
  const double closed_error = endError(est, kEnd);
  INFO("end-of-loop position error: odometry only " << open_error << " m, with the closures " << closed_error << " m");
  // Measured: odometry only 0.823 m, with the closures 1.9e-4 m (ratio ≈ 4300). Bounds with margin:
  // the open loop is off by more than 0.5 m (1.6× under the measured; its drift is the bias, not
  // noise), the closed one by less than 1 mm (5× over), and the closures cut the error by more
  // than 1000× (4× under the measured ratio).
  CHECK(open_error > 0.5);
  CHECK(closed_error < 1e-3);
  CHECK(closed_error * 1000 < open_error);
}

TEST_CASE("loop_closure: a report longer than the sensor's reach is rejected by geometry; the spatial gate") {
  // Rejected: at t = 10 the sensor claims place 0 with a relative pose 6 m long (> kMaxRange = 5 m).
  {
    Estimator est(handParams());
    est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
    REQUIRE(est.process<"place">(at(0.0), *observePlace(0.0)) == motion::Status::kOk);
    for (int k = 1; k <= 100; ++k) est.process<"odom">(at(0.1 * k), increment(0.1 * (k - 1), 0.1 * k));
    PlaceObservation aliased;
    aliased.place = 0;
    aliased.p = Eigen::Vector2d(6.0, 0.0);
    aliased.covariance = Eigen::Vector3d(1e-4, 1e-4, 2.5e-5).asDiagonal();
    REQUIRE(est.process<"place">(at(10.0), aliased) == motion::Status::kOk);
    const auto& lc = est.processorOf<"place">();
    CHECK(lc.closureStats().candidates == 1);
    CHECK(lc.closureStats().rejected_by_geometry == 1);
    CHECK(lc.closureStats().closures == 0);
    CHECK(est.tree().factors<RelativePose<Space2d>>().size() == 0);
    // A NaN datum is refused.
    aliased.theta = std::nan("");
    CHECK(est.process<"place">(at(10.0), aliased) == motion::Status::kNonFinite);
    CHECK(lc.stats().refused == 1);
    REQUIRE(est.tree().check().ok());
  }
  // The spatial gate compares the current estimates (here the biased odometry's guesses) of the
  // revisit keyframe (49, 50 s) and of the candidates (0, 1 s): measured on a run without the place
  // sensor, a gate at half the smallest of those distances lets no candidate through, one at twice
  // the largest lets both revisits close.
  double d_min = 1e9, d_max = 0;
  {
    Estimator dr(handParams());
    drive(dr, 50.0, false);
    for (double tj : {49.0, 50.0})
      for (double ti : {0.0, 1.0}) {
        const auto pos = [&](double t) {
          return dr.tree().frame(dr.tree().frameNear(at(t), Duration::fromSeconds(0.01)))->blocks.state.get<key::P>().coeffs();
        };
        const double d = (pos(tj) - pos(ti)).norm();
        d_min = std::min(d_min, d);
        d_max = std::max(d_max, d);
      }
  }
  INFO("revisit-to-candidate distances of the estimates: " << d_min << " … " << d_max << " m");
  REQUIRE(d_min > 0.05);  // the drift makes them differ from the true chords
  for (double gate : {0.5 * d_min, 2.0 * d_max}) {
    auto p = handParams();
    std::get<1>(p.processors).max_distance = gate;
    Estimator est(p);
    drive(est, 50.0, true);
    const auto& lc = est.processorOf<"place">();
    INFO("max_distance " << gate);
    CHECK(lc.closureStats().closures == (gate < d_min ? 0u : 2u));  // revisits at 49 and 50 s
    REQUIRE(est.tree().check().ok());
  }
}

TEST_CASE("loop_closure: a place datum waits for a keyframe made later within tolerance") {
  Estimator est(handParams());
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  for (int k = 1; k <= 5; ++k) est.process<"odom">(at(0.1 * k), increment(0.1 * (k - 1), 0.1 * k));
  // At 0.98 s no keyframe exists yet (the odometry makes one at 1.0 s, within 0.05 s): it waits.
  auto o = observePlace(0.98);
  REQUIRE(o);
  REQUIRE(est.process<"place">(at(0.98), *o) == motion::Status::kOk);
  CHECK(est.processorOf<"place">().databaseSize() == 0);
  for (int k = 6; k <= 10; ++k) est.process<"odom">(at(0.1 * k), increment(0.1 * (k - 1), 0.1 * k));
  CHECK(est.processorOf<"place">().stats().keyframes_joined == 1);
  CHECK(est.processorOf<"place">().databaseSize() == 1);
  REQUIRE(est.tree().check().ok());
}

// A Problem with a LoopCloser reads its parameters from JSON (it did not compile: no reader).
TEST_CASE("loop_closure: its parameters are read from JSON, and a value out of range is named") {
  const char* text = R"({
    "first_frame": {"mode": "factor", "state": {"P": {"value": [0, 0], "sigma": [0.001, 0.001]},
                                                "O": {"value": [0], "sigma": [0.001]}}},
    "sensors": {
      "odom": {"processors": {"odom2d": {"vote": {"max_time_span": 0.999}, "time_tolerance": 0.05}}},
      "place": {"processors": {"place_loop_closer": {"time_tolerance": 0.05, "min_keyframes_apart": 5,
                                                     "min_similarity": 0.75, "max_distance": 3.0,
                                                     "loss": {"type": "cauchy", "scale": 0.5}}}}
    },
    "solver": {"max_iterations": 100}
  })";
  params::Reader root = params::Reader::fromText(text);
  const Estimator::Params p = readProblemParams<Estimator>(root);
  root.finish();
  const auto& closer = std::get<1>(p.processors);
  CHECK(closer.time_tolerance == 0.05);
  CHECK(closer.min_keyframes_apart == 5);
  CHECK(closer.min_similarity == 0.75);
  CHECK(closer.max_distance == 3.0);
  CHECK(closer.loss.kind == tree::Loss::Kind::kCauchy);
  CHECK(closer.loss.scale == 0.5);

  nlohmann::json doc = params::parse(text);
  doc["sensors"]["place"]["processors"]["place_loop_closer"]["max_distance"] = -0.5;
  params::Reader bad(doc);
  try {
    static_cast<void>(readProblemParams<Estimator>(bad));
    FAIL("a negative max_distance was accepted");
  } catch (const params::Error& e) {
    CHECK(std::string(e.what()) == "[wolfpack.param.range] /sensors/place/processors/place_loop_closer/max_distance: "
                                   "must be >= 0, got -0.5");
  }
}

// The headers' "Minimal use" blocks (cmake/check_doc_snippets.cmake compares them), on this file's Problem.
TEST_CASE("doc snippets: place_loop_closer.hpp and loop_closer.hpp", "[docs]") {
  Estimator est(handParams());
  const TimeStamp t = at(0.0);
  REQUIRE(est.process<"odom">(t, Eigen::Vector3d::Zero()) == motion::Status::kOk);  // the first keyframe
  {
    // doc-snippet: plugins/relative_pose/include/wolfpack/plugins/relative_pose/place_loop_closer.hpp
    using Places = Sensor<"place", PlaceSensor, PlaceLoopCloser>;
    est.process<"place">(t, PlaceObservation{.place = 0, .p = Eigen::Vector2d(0.1, 0.0), .theta = 0.02});
    // doc-snippet-end
    static_assert(std::is_same_v<Estimator, Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>, Places, CeresBackend>>);
  }
  // doc-snippet: include/wolfpack/problem/processors/loop_closer.hpp
  using Places = Sensor<"place", PlaceSensor, PlaceLoopCloser>;
  est.process<"place">(t, PlaceObservation{.place = 3, .p = Eigen::Vector2d(0.2, 0.0), .theta = 0.01});
  std::size_t closures = est.processorOf<"place">().closureStats().closures;
  // doc-snippet-end
  // The documented sensor is the one this estimator runs (the alias alone would compare with itself).
  static_assert(std::is_same_v<Estimator, Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>, Places, CeresBackend>>);
  CHECK(closures == 0);  // both data join the first keyframe: nothing older to close with
  CHECK(est.processorOf<"place">().databaseSize() == 2);
  CHECK(est.processorOf<"place">().stats().processed == 2);
}
