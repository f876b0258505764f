// A Problem type's parameters from JSON (problem_json.hpp): a whole file equals the hand-filled
// hello world, every rejection is asserted word for word, and the initial map reaches the tree.
#include "support/temp_files.hpp"
#include "support/time.hpp"

#include "problem/hello_world.hpp"

#include <wolfpack/params/load.hpp>
#include <wolfpack/problem/problem_json.hpp>
#include <wolfpack/solver/ceres/backend_params_json.hpp>
#include <wolfpack/tree/tree_dot.hpp>
#include <wolfpack/tree/tree_io.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "params/error_text.hpp"

namespace wolfpack::test {
namespace {
using hello::Estimator;
using hello::World;
using wolfpack_test::errorText;

// The hello world of hello_world.hpp, every key of the schema written out (values: hello::params(true),
// else the defaults of the structs).
constexpr const char* kHello = R"({
  // the first keyframe: a prior at the origin
  "first_frame": {"mode": "factor",
                  "state": {"P": {"value": [0, 0], "sigma": [0.01, 0.01]}, "O": {"value": [0], "sigma": [0.01]}}},
  "sensors": {
    "odom": {
      "processors": {
        "odom2d": {
          "model": {"k_disp_to_disp": 0.02, "k_disp_to_rot": 0.02, "k_rot_to_rot": 0.01,
                    "min_disp_var": 1e-6, "min_rot_var": 1e-6},
          "preintegrator": {"max_gap": 1.0},
          "vote": {"enabled": true, "max_time_span": 0.999, "max_buffer_length": 0, "max_distance": 0, "max_angle": 0},
          "time_tolerance": 0.05,
          "reintegration_threshold": 1e-6,
          "loss": {"type": "none", "scale": 1.0}
        }
      }
    },
    "rb": {
      "parameters": {"Ps": {"value": [0.2, 0.0], "fixed": false}, "Os": {"value": [0], "fixed": true}},
      "processors": {"range_bearing": {"time_tolerance": 0.05, "min_tracked": 0, "max_time_span": 0,
                                       "loss": {"type": "none"}}}
    },
    "fix": {
      "parameters": {},
      "processors": {"absolute_pose": {"time_tolerance": 0.05, "vote": {"enabled": false, "max_time_span": 0},
                                       "loss": {"type": "none"}}}
    }
  },
  "solver": {"max_iterations": 50, "function_tolerance": 1e-8, "gradient_tolerance": 1e-10,
             "parameter_tolerance": 1e-8, "max_solver_time": 1e6, "linear_solver": "sparse_normal_cholesky",
             "num_threads": 1, "threaded": false, "check_gradients": false, "trust_region": "dogleg",
             "initial_trust_region_radius": 1e8},
  "map": [],
  "prune_empty_parents": false
})";

Estimator::Params readHello(const nlohmann::json& doc) {
  params::Reader root(doc);
  Estimator::Params p = readProblemParams<Estimator>(root);
  root.finish();
  return p;
}
// The error text of reading `doc` whole (finish() included).
std::string helloError(const nlohmann::json& doc) {
  return errorText([&] { static_cast<void>(readHello(doc)); });
}
nlohmann::json helloDoc() { return params::parse(kHello); }

void checkSame(const BlockInit& a, const BlockInit& b) {
  CHECK(a.fixed == b.fixed);
  REQUIRE(a.value.has_value() == b.value.has_value());
  if (a.value) CHECK(*a.value == *b.value);
  REQUIRE(a.sigma.has_value() == b.sigma.has_value());
  if (a.sigma) CHECK(*a.sigma == *b.sigma);
}
void checkSame(const KeyframeVote& a, const KeyframeVote& b) {
  CHECK(a.enabled == b.enabled);
  CHECK(a.max_time_span == b.max_time_span);
  CHECK(a.max_buffer_length == b.max_buffer_length);
  CHECK(a.max_distance == b.max_distance);
  CHECK(a.max_angle == b.max_angle);
}
void checkSame(const tree::Loss& a, const tree::Loss& b) {
  CHECK(a.kind == b.kind);
  CHECK(a.scale == b.scale);
}

}  // namespace

TEST_CASE("problem json: the hello world file equals the hand-filled parameters, and runs") {
  const Estimator::Params p = readHello(helloDoc());
  const Estimator::Params h = hello::params(/*estimate_extrinsics=*/true);
  using FrameKeys = Estimator::Composition::FrameKeys;
  CHECK(p.first_frame.mode == h.first_frame.mode);
  for (std::size_t k = 0; k < meta::Size<FrameKeys>; ++k) checkSame(p.first_frame.blocks[k], h.first_frame.blocks[k]);
  CHECK(p.first_frame.blocks[meta::IndexOf<key::P, FrameKeys>].value == Eigen::VectorXd(Eigen::Vector2d::Zero()));
  const auto& rb = std::get<1>(p.sensors);
  for (std::size_t k = 0; k < 2; ++k) checkSame(rb.static_params[k], std::get<1>(h.sensors).static_params[k]);
  CHECK(rb.static_params[0].value == Eigen::VectorXd(Eigen::Vector2d(0.2, 0.0)));

  const auto& odom = std::get<0>(p.processors);
  const auto& odom_h = std::get<0>(h.processors);
  CHECK(odom.model.noise().k_disp_to_disp == odom_h.model.noise().k_disp_to_disp);
  CHECK(odom.model.noise().k_disp_to_rot == odom_h.model.noise().k_disp_to_rot);
  CHECK(odom.model.noise().k_rot_to_rot == odom_h.model.noise().k_rot_to_rot);
  CHECK(odom.model.noise().min_disp_var == odom_h.model.noise().min_disp_var);
  CHECK(odom.model.noise().min_rot_var == odom_h.model.noise().min_rot_var);
  CHECK(odom.preintegrator.max_gap == odom_h.preintegrator.max_gap);
  checkSame(odom.vote, odom_h.vote);
  CHECK(odom.vote.max_time_span == 0.999);
  CHECK(odom.time_tolerance == odom_h.time_tolerance);
  CHECK(odom.reintegration_threshold == odom_h.reintegration_threshold);
  checkSame(odom.loss, odom_h.loss);

  const auto& tracker = std::get<1>(p.processors);
  const auto& tracker_h = std::get<1>(h.processors);
  CHECK(tracker.time_tolerance == tracker_h.time_tolerance);
  CHECK(tracker.min_tracked == tracker_h.min_tracked);
  CHECK(tracker.max_time_span == tracker_h.max_time_span);
  checkSame(tracker.loss, tracker_h.loss);

  const auto& fix = std::get<2>(p.processors);
  const auto& fix_h = std::get<2>(h.processors);
  CHECK(fix.time_tolerance == fix_h.time_tolerance);
  checkSame(fix.vote, fix_h.vote);
  checkSame(fix.loss, fix_h.loss);

  CHECK(p.backend.max_iterations == h.backend.max_iterations);
  CHECK(p.backend.function_tolerance == h.backend.function_tolerance);
  CHECK(p.backend.gradient_tolerance == h.backend.gradient_tolerance);
  CHECK(p.backend.parameter_tolerance == h.backend.parameter_tolerance);
  CHECK(p.backend.max_solver_time == h.backend.max_solver_time);
  CHECK(p.backend.linear_solver == h.backend.linear_solver);
  CHECK(p.backend.num_threads == h.backend.num_threads);
  CHECK(p.backend.threaded == h.backend.threaded);
  CHECK(p.backend.check_gradients == h.backend.check_gradients);
  CHECK(p.backend.trust_region == ceres_backend::TrustRegion::kDogleg);  // not hello's defaults: these two are read, not kept
  CHECK(p.backend.initial_trust_region_radius == 1e8);
  CHECK(p.map.empty());
  CHECK(p.prune_empty_parents == h.prune_empty_parents);

  // A Problem built from it: odometry keyframes every second, the state follows the path.
  Estimator est(p);
  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  for (int k = 1; k <= 25; ++k)
    REQUIRE(est.process<"odom">(at(0.1 * k), World::increment(0.1 * (k - 1), 0.1 * k)) == motion::Status::kOk);
  CHECK(est.tree().numFrames() == 3);  // 0, 1, 2 s
  CHECK(est.tree().sensor<1>().blocks.state.get<key::ExtrinsicP>().coeffs() == Eigen::Vector2d(0.2, 0.0));
  CHECK(est.tree().sensor<1>().blocks.state.get<key::ExtrinsicO>().fixed());
  motion::Pose2<double> x;
  REQUIRE(est.state(at(2.5), x));
  CHECK((x.p - World::pose(2.5).p).norm() < 1e-9);
}

TEST_CASE("problem json: values other than the defaults reach every struct") {
  nlohmann::json doc = helloDoc();
  doc["first_frame"]["mode"] = "initial_guess";
  doc["first_frame"]["state"]["O"] = {{"value", {0.0, 1.0}}};  // ambient (cos, sin): a quarter turn
  auto& odom = doc["sensors"]["odom"]["processors"]["odom2d"];
  odom["model"]["k_rot_to_rot"] = 0.5;
  odom["preintegrator"]["max_gap"] = 0.25;
  odom["vote"]["max_distance"] = 2.0;
  odom["loss"] = {{"type", "huber"}, {"scale", 0.5}};
  doc["sensors"]["rb"]["processors"]["range_bearing"]["min_tracked"] = 3;
  doc["sensors"]["rb"]["processors"]["range_bearing"]["keyframes"] = "own";
  doc["sensors"]["rb"]["processors"]["range_bearing"]["loss"]["type"] = "soft_l1";
  doc["sensors"]["fix"]["processors"]["absolute_pose"]["vote"] = {{"enabled", true}, {"max_time_span", 2.0}};
  doc["sensors"]["fix"]["processors"]["absolute_pose"]["max_norm"] = 5e3;
  doc["solver"]["linear_solver"] = "dense_qr";
  doc["solver"]["threaded"] = true;
  doc["prune_empty_parents"] = true;
  const Estimator::Params p = readHello(doc);
  CHECK(p.first_frame.mode == PriorMode::kInitialGuess);
  CHECK(*p.first_frame.blocks[meta::IndexOf<key::O, Estimator::Composition::FrameKeys>].value ==
        Eigen::VectorXd(Eigen::Vector2d(0.0, 1.0)));
  const auto& o = std::get<0>(p.processors);
  CHECK(o.model.noise().k_rot_to_rot == 0.5);
  CHECK(o.preintegrator.max_gap == Duration::fromSeconds(0.25));
  CHECK(o.vote.max_distance == 2.0);
  CHECK(o.vote.max_time_span == 0.999);  // the rest of the vote as written
  CHECK(o.loss.kind == tree::Loss::Kind::kHuber);
  CHECK(o.loss.scale == 0.5);
  CHECK(std::get<1>(p.processors).min_tracked == 3);
  CHECK(std::get<1>(p.processors).keyframes == TrackerKeyframes::kOwn);
  CHECK(std::get<1>(p.processors).loss.kind == tree::Loss::Kind::kSoftLOne);
  CHECK(std::get<2>(p.processors).vote.enabled);
  CHECK(std::get<2>(p.processors).vote.max_time_span == 2.0);
  CHECK(std::get<2>(p.processors).max_norm == 5e3);
  CHECK(p.backend.linear_solver == ceres_backend::LinearSolver::kDenseQr);
  CHECK(p.backend.threaded);
  CHECK(p.prune_empty_parents);
}

TEST_CASE("problem json: sensors and processors the type does not have, or lacks, are rejected") {
  nlohmann::json doc = helloDoc();
  doc["sensors"]["odmo"] = doc["sensors"]["odom"];
  CHECK(helloError(doc) == "[wolfpack.param.unknown_key] /sensors/odmo: unknown key, did you mean \"odom\"?");

  doc = helloDoc();
  doc["sensors"].erase("fix");
  CHECK(helloError(doc) == "[wolfpack.param.missing] /sensors/fix: required key is missing");

  doc = helloDoc();
  doc["sensors"]["rb"]["processors"]["lidar_icp"] = nlohmann::json::object();
  CHECK(helloError(doc) ==
        "[wolfpack.param.unknown_key] /sensors/rb/processors/lidar_icp: unknown key, expected one of \"range_bearing\"");

  doc = helloDoc();
  doc["sensors"]["fix"]["processors"].erase("absolute_pose");
  CHECK(helloError(doc) == "[wolfpack.param.missing] /sensors/fix/processors/absolute_pose: required key is missing");

  doc = helloDoc();
  doc["sensors"]["odom"].erase("processors");
  CHECK(helloError(doc) == "[wolfpack.param.missing] /sensors/odom/processors: required key is missing");

  doc = helloDoc();
  doc["sensors"]["rb"]["parameters"]["Is"] = {{"value", {1.0}}};
  CHECK(helloError(doc) == "[wolfpack.param.unknown_key] /sensors/rb/parameters/Is: unknown key, did you mean \"Os\"?");

  doc = helloDoc();
  doc["tree_manager"] = {{"window", 5}};  // KeepAll has no parameters
  CHECK(helloError(doc) == "[wolfpack.param.unknown_key] /tree_manager: unknown key, expected one of \"first_frame\", "
                           "\"map\", \"prune_empty_parents\", \"sensors\", \"solver\"");
}

TEST_CASE("problem json: misspelled keys and bad values name their path") {
  nlohmann::json doc = helloDoc();
  auto& odom = doc["sensors"]["odom"]["processors"]["odom2d"];
  odom["time_tolerence"] = odom["time_tolerance"];
  odom.erase("time_tolerance");
  CHECK(helloError(doc) == "[wolfpack.param.unknown_key] /sensors/odom/processors/odom2d/time_tolerence: unknown key, "
                           "did you mean \"time_tolerance\"?");

  doc = helloDoc();
  doc["sensors"]["odom"]["processors"]["odom2d"]["model"]["k_disp_to_dips"] = 0.1;
  CHECK(helloError(doc) == "[wolfpack.param.unknown_key] /sensors/odom/processors/odom2d/model/k_disp_to_dips: unknown "
                           "key, did you mean \"k_disp_to_disp\"?");

  doc = helloDoc();
  doc["first_frame"]["state"]["P"]["sigam"] = {0.1, 0.1};
  CHECK(helloError(doc) == "[wolfpack.param.unknown_key] /first_frame/state/P/sigam: unknown key, did you mean \"sigma\"?");

  doc = helloDoc();
  doc["sensors"]["rb"]["parameters"]["Ps"]["value"] = {0.2, 0.0, 0.0};
  CHECK(helloError(doc) == "[wolfpack.param.type] /sensors/rb/parameters/Ps/value: must have 2 elements, got 3");

  doc = helloDoc();
  doc["first_frame"]["state"]["O"]["value"] = {0.0, 1.0, 0.0};
  CHECK(helloError(doc) ==
        "[wolfpack.param.type] /first_frame/state/O/value: must have 1 (tangent) or 2 (ambient) elements, got 3");

  doc = helloDoc();
  doc["first_frame"]["state"]["O"]["value"] = {0.0, 0.0};
  CHECK(helloError(doc) == "[wolfpack.param.range] /first_frame/state/O/value: must have a nonzero rotation part of "
                           "finite norm (ambient coefficients are normalized), got [0.0,0.0]");
  doc["first_frame"]["state"]["O"]["value"] = {1e300, 1e300};  // its squared norm overflows: normalized to (0, 0)
  CHECK(helloError(doc) == "[wolfpack.param.range] /first_frame/state/O/value: must have a nonzero rotation part of "
                           "finite norm (ambient coefficients are normalized), got [1e+300,1e+300]");
  doc["first_frame"]["state"]["O"]["value"] = {3.0, 4.0};  // any other scale is fine
  CHECK_NOTHROW(readHello(doc));

  doc = helloDoc();
  doc["first_frame"]["state"]["O"]["sigma"] = {0.01, 0.01};
  CHECK(helloError(doc) == "[wolfpack.param.type] /first_frame/state/O/sigma: must have 1 elements, got 2");

  doc = helloDoc();
  doc["first_frame"]["state"]["P"]["sigma"] = {0.01, 0.0};
  CHECK(helloError(doc) ==
        "[wolfpack.param.range] /first_frame/state/P/sigma/1: must be a standard deviation in [1e-150, 1e150], got 0.0");
  doc["first_frame"]["state"]["P"]["sigma"] = {0.01, 1e-200};  // > 0, but its square underflows to 0
  CHECK(helloError(doc) ==
        "[wolfpack.param.range] /first_frame/state/P/sigma/1: must be a standard deviation in [1e-150, 1e150], got 1e-200");

  doc = helloDoc();
  doc["first_frame"]["mode"] = "prior";
  CHECK(helloError(doc) == "[wolfpack.param.range] /first_frame/mode: must be one of \"factor\", \"fix\", "
                           "\"initial_guess\", got \"prior\"");

  doc = helloDoc();
  doc["first_frame"].erase("mode");
  CHECK(helloError(doc) == "[wolfpack.param.missing] /first_frame/mode: required key is missing");

  doc = helloDoc();
  doc["sensors"]["rb"]["processors"]["range_bearing"]["loss"] = {{"type", "l2"}};
  CHECK(helloError(doc) == "[wolfpack.param.range] /sensors/rb/processors/range_bearing/loss/type: must be one of "
                           "\"none\", \"huber\", \"cauchy\", \"soft_l1\", \"arctan\", \"tukey\", got \"l2\"");

  doc = helloDoc();
  doc["sensors"]["odom"]["processors"]["odom2d"]["model"]["min_rot_var"] = 0;
  CHECK(helloError(doc) ==
        "[wolfpack.param.range] /sensors/odom/processors/odom2d/model/min_rot_var: must be > 0, got 0");

  doc = helloDoc();
  doc["solver"]["linear_solver"] = "cgnr";
  CHECK(helloError(doc) == "[wolfpack.param.range] /solver/linear_solver: must be one of \"sparse_normal_cholesky\", "
                           "\"dense_qr\", \"dense_normal_cholesky\", \"dense_schur\", \"sparse_schur\", got \"cgnr\"");
  doc = helloDoc();
  doc["solver"]["trust_region"] = "dog_leg";
  CHECK(helloError(doc) ==
        "[wolfpack.param.range] /solver/trust_region: must be one of \"levenberg_marquardt\", \"dogleg\", got \"dog_leg\"");
}

TEST_CASE("problem json: every solver enumerator has one name, read back as itself") {
  for (const auto& [name, value] : ceres_backend::kLinearSolverNames) {
    CHECK(ceres_backend::nameOf(value) == name);
    nlohmann::json doc = helloDoc();
    doc["solver"]["linear_solver"] = std::string(name);
    CHECK(readHello(doc).backend.linear_solver == value);
  }
  for (const auto& [name, value] : ceres_backend::kTrustRegionNames) {
    CHECK(ceres_backend::nameOf(value) == name);
    nlohmann::json doc = helloDoc();
    doc["solver"]["trust_region"] = std::string(name);
    CHECK(readHello(doc).backend.trust_region == value);
  }
}

TEST_CASE("problem json: the initial map is checked by landmark type and key") {
  nlohmann::json doc = helloDoc();
  doc["map"] = nlohmann::json::parse(R"([{"type": "PointLandmark3d", "id": 0, "state": {"P": {"value": [1, 2, 3]}}}])");
  CHECK(helloError(doc) == "[wolfpack.param.range] /map/0/type: must be one of \"PointLandmark2d\", got \"PointLandmark3d\"");

  doc["map"] = nlohmann::json::parse(R"([{"type": "PointLandmark2d", "id": 0, "state": {"P": {"value": [1, 2, 3]}}}])");
  CHECK(helloError(doc) == "[wolfpack.param.type] /map/0/state/P/value: must have 2 elements, got 3");

  doc["map"] = nlohmann::json::parse(R"([{"type": "PointLandmark2d", "state": {"P": {"value": [1, 2]}}}])");
  CHECK(helloError(doc) == "[wolfpack.param.missing] /map/0/id: required key is missing");

  doc["map"] = nlohmann::json::parse(R"([{"type": "PointLandmark2d", "id": 0, "state": {"P": {"fixed": true}}}])");
  CHECK(helloError(doc) == "[wolfpack.param.missing] /map/0/state/P/value: required key is missing");

  doc["map"] = nlohmann::json::parse(R"([{"type": "PointLandmark2d", "id": 0, "state": {}}])");
  CHECK(helloError(doc) == "[wolfpack.param.missing] /map/0/state/P: required key is missing");

  doc["map"] = nlohmann::json::parse(R"([{"type": "PointLandmark2d", "id": 0, "state": {"P": {"value": [1, 2]}, "orientation": {"value": [0]}}}])");
  CHECK(helloError(doc) == "[wolfpack.param.unknown_key] /map/0/state/orientation: unknown key, expected one of \"P\"");

  // Two map landmarks of one kind with one id were accepted (issue 14); the tracker finds them by id.
  doc["map"] = nlohmann::json::parse(R"([{"type": "PointLandmark2d", "id": 4, "state": {"P": {"value": [1, 2]}}},
                                          {"type": "PointLandmark2d", "id": 5, "state": {"P": {"value": [2, 2]}}},
                                          {"type": "PointLandmark2d", "id": 4, "state": {"P": {"value": [3, 2]}}}])");
  CHECK(helloError(doc) == "[wolfpack.param.range] /map/2/id: must be unique among the PointLandmark2d of the map "
                           "(also /map/0/id), got 4");

  doc.erase("map");
  doc["mpa"] = nlohmann::json::array();
  CHECK(helloError(doc) == "[wolfpack.param.unknown_key] /mpa: unknown key, did you mean \"map\"?");
}

TEST_CASE("problem json: a landmark of the initial map is in the tree and the tracker joins it") {
  nlohmann::json doc = helloDoc();
  doc["sensors"]["rb"]["parameters"]["Ps"]["fixed"] = true;  // one keyframe of observations: the landmarks only
  // Landmark 0 of the world is at (2, 1); the map starts it off by (0.05, -0.05).
  doc["map"] = nlohmann::json::parse(
      R"([{"type": "PointLandmark2d", "id": 0, "state": {"P": {"value": [2.05, 0.95], "fixed": false}}}])");
  const Estimator::Params p = readHello(doc);
  REQUIRE(p.map.size() == 1);
  CHECK(p.map[0].kind == "PointLandmark2d");
  CHECK(p.map[0].id == 0);

  // Params built in code get the same rule from the constructor: one id, one landmark.
  Estimator::Params twice = p;
  twice.map.push_back(p.map[0]);
  CHECK_THROWS_WITH(Estimator(twice), "wolfpack::Problem: params.map has two landmarks of kind \"PointLandmark2d\" with id 0");

  World w;
  Estimator est(p);
  const auto& landmarks = est.tree().landmarks<PointLandmark2d>();
  REQUIRE(landmarks.size() == 1);
  tree::Handle<Estimator::TreeT::LandmarkT<PointLandmark2d>> from_map;
  landmarks.forEach([&](auto h, const auto& n) {
    CHECK(n.data.id == 0);
    CHECK(n.blocks.state.template get<key::P>().coeffs() == Eigen::Vector2d(2.05, 0.95));
    CHECK_FALSE(n.blocks.state.template get<key::P>().fixed());
    from_map = h;
  });

  est.process<"odom">(at(0.0), Eigen::Vector3d::Zero());
  for (int k = 1; k <= 10; ++k) est.process<"odom">(at(0.1 * k), World::increment(0.1 * (k - 1), 0.1 * k));
  const auto obs = w.observe(1.0);
  REQUIRE(obs.size() == w.landmarks.size());
  REQUIRE(est.process<"rb">(at(1.0), std::span<const RangeBearingObservation>(obs)) == motion::Status::kOk);
  // Landmark 0's observation joined the map's landmark; the others are new.
  CHECK(est.processor<1>().landmarksCreated() == obs.size() - 1);
  CHECK(landmarks.size() == obs.size());
  const auto* lm = est.tree().landmark(from_map);
  REQUIRE(lm != nullptr);
  CHECK(lm->constrained_by.size() == 1);
  CHECK(lm->blocks.state.get<key::P>().coeffs() == Eigen::Vector2d(2.05, 0.95));  // not re-initialized
  REQUIRE(est.tree().check().ok());
  const SolveReport r = est.solve();
  INFO(r.brief);
  REQUIRE(r.solved);
  CHECK((lm->blocks.state.get<key::P>().coeffs() - w.landmarks[0]).norm() < 1e-6);

  // Filled by hand with a kind the Problem has no processor for: refused, not dropped.
  Estimator::Params bad = p;
  bad.map[0].kind = "PointLandmark3d";
  CHECK_THROWS_WITH(Estimator(bad), "wolfpack::Problem: params.map has a landmark of kind \"PointLandmark3d\", which "
                                    "no processor of this Problem creates");
}

TEST_CASE("problem json: a tree manager's parameters, and no solver for a Problem without a back-end") {
  using Windowed = Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>, SlidingWindow>;
  constexpr const char* kWindowed = R"({
    "first_frame": {"mode": "fix"},
    "sensors": {"odom": {"processors": {"odom2d": {}}}},
    "tree_manager": {"window": 3, "oldest": "prior", "prior_sigma": 0.1, "remove_orphan_landmarks": false}
  })";
  params::Reader root(params::parse(kWindowed));
  const Windowed::Params p = readProblemParams<Windowed>(root);
  root.finish();
  CHECK(p.first_frame.mode == PriorMode::kFix);
  CHECK(p.manager.window == 3);
  CHECK(p.manager.oldest == OldestPolicy::kPrior);
  CHECK(p.manager.prior_sigma == 0.1);
  CHECK_FALSE(p.manager.remove_orphan_landmarks);
  // The odometry processor was given as {}: all its defaults.
  CHECK(std::get<0>(p.processors).time_tolerance == Odom2dProcessor::Params{}.time_tolerance);
  Windowed est(p);  // the manager gets its parameters
  CHECK(est.manager().params.window == 3);
  CHECK(est.manager().params.oldest == OldestPolicy::kPrior);

  auto windowedError = [](const char* text) {
    return errorText([&] {
      params::Reader r(params::parse(text));
      static_cast<void>(readProblemParams<Windowed>(r));
      r.finish();
    });
  };
  CHECK(windowedError(R"({"first_frame": {"mode": "fix"}, "sensors": {"odom": {"processors": {"odom2d": {}}}},
                          "solver": {"max_iterations": 5}})") ==
        "[wolfpack.param.unknown_key] /solver: unknown key, expected one of \"first_frame\", \"map\", "
        "\"prune_empty_parents\", \"sensors\", \"tree_manager\"");
  CHECK(windowedError(R"({"first_frame": {"mode": "fix"}, "sensors": {"odom": {"processors": {"odom2d": {}}}},
                          "tree_manager": {"window": 1}})") ==
        "[wolfpack.param.range] /tree_manager/window: must be >= 2, got 1");
  CHECK(windowedError(R"({"first_frame": {"mode": "fix"}, "sensors": {"odom": {"processors": {"odom2d": {}}}},
                          "tree_manager": {"oldest": "marginalise"}})") ==
        "[wolfpack.param.range] /tree_manager/oldest: must be one of \"fix\", \"prior\", \"marginalize\", got \"marginalise\"");
  // Issue 14: `window: 2` with the oldest keyframe fixed diverged silently; now a named error, in
  // the JSON and through the API; with "marginalize" a window of 2 is a filter and is accepted.
  CHECK(windowedError(R"({"first_frame": {"mode": "fix"}, "sensors": {"odom": {"processors": {"odom2d": {}}}},
                          "tree_manager": {"window": 2}})") ==
        "[wolfpack.param.range] /tree_manager/window: a window of 2 that fixes or re-priors its oldest keyframe "
        "forgets everything at each slide (it diverges): use \"oldest\": \"marginalize\" or a window of at least 3, got 2");
  CHECK(windowedError(R"({"first_frame": {"mode": "fix"}, "sensors": {"odom": {"processors": {"odom2d": {}}}},
                          "tree_manager": {"window": 2, "oldest": "marginalize"}})") == "<no error>");
  SlidingWindow::Params two;
  two.window = 2;
  CHECK_THROWS_WITH(SlidingWindow(two), Catch::Contains("window 2: a window of 2 that fixes"));
  two.oldest = OldestPolicy::kMarginalize;
  CHECK(SlidingWindow(two).params.window == 2);
  DualRateWindow::Params one;
  one.window = 1;
  CHECK_THROWS_WITH(DualRateWindow(one), "wolfpack tree manager: window 1: must be >= 2");

  params::Reader dual(params::parse(R"({"window": 12, "recent": 4, "rate": 2, "oldest": "fix"})"));
  const DualRateWindow::Params d = dual.as<DualRateWindow::Params>();
  dual.finish();
  CHECK(d.window == 12);
  CHECK(d.recent == 4);
  CHECK(d.rate == 2);
  CHECK(d.oldest == OldestPolicy::kFix);
}

TEST_CASE("problem json: every motion model's parameters") {
  using ImuProc = MotionProcessor<"imu", motion::Imu>;
  params::Reader imu(params::parse(R"({"model": {"acc_noise": 0.01, "gyro_noise": 0.001, "acc_drift": 1e-4,
                                                 "gyro_drift": 1e-5, "gravity": [0, 0, -9.8],
                                                 "R_b_s": [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
                                                 "acc_range": 160, "gyro_range": 35},
                                       "time_tolerance": 0.001})"));
  const ImuProc::Params ip = imu.as<ImuProc::Params>();
  imu.finish();
  CHECK(ip.model.params().acc_noise == 0.01);
  CHECK(ip.model.params().gyro_noise == 0.001);
  CHECK(ip.model.params().acc_drift == 1e-4);
  CHECK(ip.model.params().gyro_drift == 1e-5);
  CHECK(ip.model.params().gravity == Eigen::Vector3d(0, 0, -9.8));
  CHECK(ip.model.params().R_b_s(0, 1) == -1.0);
  CHECK(ip.model.params().acc_range == 160.0);  // a ±16 g accelerometer
  CHECK(ip.model.params().gyro_range == 35.0);  // a ±2000 °/s gyro
  CHECK(ip.model.inRange((Eigen::Matrix<double, 6, 1>() << 0, 0, 159, 0, 0, 34).finished()));
  CHECK_FALSE(ip.model.inRange((Eigen::Matrix<double, 6, 1>() << 0, 0, 0, 0, 36, 0).finished()));
  CHECK(ip.time_tolerance == 0.001);
  CHECK(errorText([] {
          static_cast<void>(params::Reader(params::parse(R"({"model": {"gyro_range": 0}})")).as<ImuProc::Params>());
        }) == "[wolfpack.param.range] /model/gyro_range: must be > 0, got 0");
  // A tolerance as long as the longest sample step reached across the buffer (issue 14).
  CHECK(errorText([] {
          static_cast<void>(params::Reader(params::parse(R"({"time_tolerance": 10})")).as<ImuProc::Params>());
        }) == "[wolfpack.param.range] /time_tolerance: must be < preintegrator.max_gap (1.000000 s, the longest sample "
              "step), got 10");
  CHECK(errorText([] {
          static_cast<void>(params::Reader(params::parse(R"({"model": {"R_b_s": [[2, 0, 0], [0, 1, 0], [0, 0, 1]]}})"))
                                .as<ImuProc::Params>());
        }) == "[wolfpack.param.range] /model/R_b_s: must be a rotation matrix (R^T R = I to 1e-6, det R > 0), got "
              "[[2,0,0],[0,1,0],[0,0,1]]");

  params::Reader twist(params::parse(R"({"model": {"lin_noise": 0.1, "ang_noise": 0.2, "min_var_rate": 3e-6}})"));
  const Odom2dTwistProcessor::Params tp = twist.as<Odom2dTwistProcessor::Params>();
  twist.finish();
  CHECK(tp.model.noise().lin_noise == 0.1);
  CHECK(tp.model.noise().ang_noise == 0.2);
  CHECK(tp.model.noise().min_var_rate == 3e-6);
  CHECK(tp.hold == MotionHold::kBackward);  // the default: a sample's rate covers the interval before it
  CHECK(params::Reader(params::parse(R"({"hold": "forward"})")).as<Odom2dTwistProcessor::Params>().hold == MotionHold::kForward);
  CHECK_THROWS_WITH(params::Reader(params::parse(R"({"hold": "ahead"})")).as<Odom2dTwistProcessor::Params>(),
                    Catch::Contains("/hold") && Catch::Contains("backward") && Catch::Contains("forward"));
  // A zero floor would make a standstill's motion factor singular again.
  CHECK_THROWS_WITH(params::Reader(params::parse(R"({"model": {"min_var_rate": 0}})")).as<Odom2dTwistProcessor::Params>(),
                    Catch::Contains("/model/min_var_rate"));

  params::Reader odom3d(params::parse(R"({"model": {"k_disp_to_disp": 0.3}})"));
  const Odom3dProcessor::Params op = odom3d.as<Odom3dProcessor::Params>();
  odom3d.finish();
  CHECK(op.model.noise().k_disp_to_disp == 0.3);
  CHECK(op.model.noise().k_rot_to_rot == motion::OdometryNoise<double>{}.k_rot_to_rot);

  // Samples that carry their covariance: nothing to tune, so a noise key is an error, not ignored.
  params::Reader cov(params::parse(R"({"model": {}, "vote": {"max_time_span": 0.5}})"));
  CHECK(cov.as<Odom3dCovProcessor::Params>().vote.max_time_span == 0.5);
  cov.finish();
  CHECK_THROWS_WITH(
      [] {
        params::Reader r(params::parse(R"({"model": {"k_disp_to_disp": 0.3}})"));
        static_cast<void>(r.as<Odom2dCovProcessor::Params>());
        r.finish();
      }(),
      Catch::Contains("/model/k_disp_to_disp") && Catch::Contains("nothing is read here"));

  params::Reader wheels(params::parse(R"({"model": {"k_wheel_var": 2e-4, "min_wheel_var": 1e-9, "min_var_rate": 4e-6}})"));
  const DiffDriveProcessor::Params wp = wheels.as<DiffDriveProcessor::Params>();
  wheels.finish();
  CHECK(wp.model.noise().k_wheel_var == 2e-4);
  CHECK(wp.model.noise().min_wheel_var == 1e-9);
  CHECK(wp.model.noise().min_var_rate == 4e-6);
}

TEST_CASE("problem json: loadProblemParams reads a file and finishes") {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "wolfpack_problem_json_test.json";
  {
    std::ofstream out(path);
    out << kHello;
  }
  const Estimator::Params p = loadProblemParams<Estimator>(path.string());
  CHECK(std::get<0>(p.processors).vote.max_time_span == 0.999);
  {
    nlohmann::json doc = helloDoc();
    doc["sensors"]["fix"]["procesors"] = nlohmann::json::object();
    std::ofstream out(path);
    out << doc.dump();
  }
  CHECK(errorText([&] { static_cast<void>(loadProblemParams<Estimator>(path.string())); }) ==
        "[wolfpack.param.unknown_key] /sensors/fix/procesors: unknown key, did you mean \"processors\"?");
  std::filesystem::remove(path);
}

TEST_CASE("problem json: solver settings that would make every solve fail or do nothing are refused") {
  const auto solverError = [](const char* json) {
    return errorText([&] { static_cast<void>(params::Reader(params::parse(json)).as<ceres_backend::BackendParams>()); });
  };
  CHECK(solverError(R"({"function_tolerance": 1.5})") ==
        "[wolfpack.param.range] /function_tolerance: must be in [0.0, 0.1], got 1.5");
  CHECK(solverError(R"({"gradient_tolerance": -1})") ==
        "[wolfpack.param.range] /gradient_tolerance: must be in [0.0, 0.1], got -1");
  CHECK(solverError(R"({"max_solver_time": 1e-300})") ==
        "[wolfpack.param.range] /max_solver_time: must be in [0.0001, 1000000000.0], got 1e-300");
  CHECK(solverError(R"({"initial_trust_region_radius": 1e-40})") ==
        "[wolfpack.param.range] /initial_trust_region_radius: must be in [0.0001, 1e+16], got 1e-40");
  CHECK(solverError(R"({"num_threads": 1000000000})") ==
        "[wolfpack.param.range] /num_threads: must be in [1, 256], got 1000000000");
  CHECK(solverError(R"({"max_iterations": 0})") == "[wolfpack.param.range] /max_iterations: must be in [1, 1000000], got 0");

  // Through the API, Ceres' own option check: an error where the back-end is made, naming the option.
  ceres_backend::BackendParams p;
  p.initial_trust_region_radius = 1e-40;  // below Ceres' min_trust_region_radius (1e-32)
  CHECK_THROWS_WITH(ceres_backend::EngineCore(p), Catch::Contains("BackendParams that Ceres refuses") &&
                                                      Catch::Contains("initial_trust_region_radius"));
  p = {};
  p.max_iterations = -1;
  CHECK_THROWS_WITH(ceres_backend::EngineCore(p), Catch::Contains("max_num_iterations"));

  // setParams, for a different last solve: the same check, nothing changed when refused.
  ceres_backend::EngineCore core(ceres_backend::BackendParams{});
  p = {};
  p.max_iterations = 7;
  core.setParams(p);
  CHECK(core.params().max_iterations == 7);
  p.initial_trust_region_radius = 1e-40;
  CHECK_THROWS_WITH(core.setParams(p), Catch::Contains("initial_trust_region_radius"));
  CHECK(core.params().initial_trust_region_radius == ceres_backend::BackendParams{}.initial_trust_region_radius);
  p = {};
  p.threaded = true;
  CHECK_THROWS_WITH(core.setParams(p), Catch::Contains("cannot change `threaded`"));
}

// The README's Problem and the problem headers' "Minimal use" blocks, compiled and run: the text
// between the markers is the documentation's (cmake/check_doc_snippets.cmake compares them).
TEST_CASE("doc snippets: README's Problem, problem.hpp, problem_json.hpp, health.hpp, tree_io.hpp, tree_dot.hpp",
          "[docs]") {
  const std::string json_file = writeTemp("wolfpack_doc_snippet_hello.json", kHello);
  const std::string dot_file = std::filesystem::temp_directory_path().string() + "/wolfpack_doc_snippet.dot";
  const TimeStamp t = TimeStamp::fromSeconds(0.0);
  const double dx = 0.0, dy = 0.0, dtheta = 0.0;  // the first datum: the origin
  const std::vector<RangeBearingObservation> obs = World().observe(0.0);
  REQUIRE(obs.size() >= 2);
  {
    // doc-snippet: README.md
    using Estimator = Problem<Space2d,
                              Sensor<"odom", Odom2dSensor, Odom2dProcessor>,
                              Sensor<"rb", RangeBearingSensor, RangeBearingProcessor>,
                              Sensor<"fix", AbsoluteSensor, AbsolutePoseProcessor<Space2d>>,
                              SlidingWindow, CeresBackend>;
    Estimator est(loadProblemParams<Estimator>(json_file));               // parameters only (examples/hello_wolfpack.json)
    est.process<"odom">(t, Eigen::Vector3d(dx, dy, dtheta));               // dispatch by name, at compile time
    est.process<"rb">(t, std::span<const RangeBearingObservation>(obs));
    SolveReport r = est.solve();
    tree::print(std::cout, est.tree(), {.depth = 4, .states = true});
    std::cout << describe(est.health());  // every datum per processor: ok, refused (by status), late, not made
    // doc-snippet-end
    CHECK(r.solved);
    CHECK(est.tree().numFrames() == 1);
    CHECK(est.tree().landmarks<PointLandmark2d>().size() == obs.size());
    CHECK(est.health().clean());

    // doc-snippet: include/wolfpack/problem/health.hpp
    std::cout << describe(est.health());
    if (!est.health().clean()) std::cerr << "something was refused, dropped or not made\n";
    // doc-snippet-end
    // doc-snippet: include/wolfpack/tree/tree_io.hpp
    tree::print(std::cout, est.tree(), {.depth = 4, .states = true});
    // doc-snippet-end
    {
      // doc-snippet: include/wolfpack/tree/tree_dot.hpp
      std::ofstream f(dot_file);
      tree::writeDot(f, est.tree(), {.states = true});       // then: dot -Tsvg graph.dot > graph.svg
      // doc-snippet-end
    }
    CHECK(readAll(dot_file).starts_with("graph wolf {"));
    std::filesystem::remove(dot_file);
  }
  {
    using Estimator = hello::EstimatorWith<SlidingWindow>;  // the README's type, spelled as problem.hpp does
    Estimator::Params params = loadProblemParams<Estimator>(json_file);
    // doc-snippet: include/wolfpack/problem/problem.hpp
    using Estimator = Problem<Space2d, Sensor<"odom", Odom2dSensor, Odom2dProcessor>,
                              Sensor<"rb", RangeBearingSensor, RangeBearingProcessor>,
                              Sensor<"fix", AbsoluteSensor, AbsolutePoseProcessor<Space2d>>, SlidingWindow,
                              CeresBackend>;
    Estimator est(params);                                     // Estimator::Params (from JSON: problem_json.hpp)
    est.process<"odom">(t, Eigen::Vector3d(dx, dy, dtheta));   // compile-time dispatch by name
    SolveReport r = est.solve();
    tree::print(std::cout, est.tree(), {.depth = 4});      // tree_io.hpp
    // doc-snippet-end
    static_assert(std::is_same_v<Estimator, hello::EstimatorWith<SlidingWindow>>);
    CHECK_FALSE(r.solved);  // one datum: no factor yet, nothing to solve, and the report says so
    CHECK(est.tree().numFrames() == 1);
    est.process<"odom">(t + Duration::fromSeconds(1.0), Eigen::Vector3d(1.0, 0.0, 0.0));
    CHECK(est.solve().solved);
    CHECK(est.tree().numFrames() == 2);
  }
  {
    using Estimator = hello::Estimator;
    // doc-snippet: include/wolfpack/problem/problem_json.hpp
    #include <wolfpack/problem/problem_json.hpp>
    Estimator est(loadProblemParams<Estimator>(json_file));   // throws params::Error
    // or, from text:  params::Reader root = params::Reader::fromText(text);
    //                  auto p = readProblemParams<Estimator>(root);  root.finish();
    // doc-snippet-end
    CHECK(est.tree().numFrames() == 0);
  }
  std::filesystem::remove(json_file);
}

// The 2D plugins' processor blocks, on the hello world (its three sensors are these).
TEST_CASE("doc snippets: odometry.hpp, range_bearing_processor.hpp, pose_processor.hpp", "[docs]") {
  Estimator est(hello::params<Estimator>(true));
  const TimeStamp t = TimeStamp::fromSeconds(0.0);
  const double dx = 0.0, dy = 0.0, dtheta = 0.0;
  const Eigen::Vector2d p(0.0, 0.0);
  const lie::SO2d R = lie::SO2d::identity();
  const Eigen::Matrix3d cov = Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal();
  // doc-snippet: plugins/odometry/include/wolfpack/plugins/odometry/odometry.hpp
  using Odom = Sensor<"odom", Odom2dSensor, Odom2dProcessor>;
  est.process<"odom">(t, Eigen::Vector3d(dx, dy, dtheta));
  // doc-snippet-end
  // doc-snippet: plugins/range_bearing/include/wolfpack/plugins/range_bearing/range_bearing_processor.hpp
  using Rb = Sensor<"rb", RangeBearingSensor, RangeBearingProcessor>;
  std::vector<RangeBearingObservation> obs{{.id = 1, .range = 2.0, .bearing = 0.3}};
  est.process<"rb">(t, std::span<const RangeBearingObservation>(obs));
  // doc-snippet-end
  // doc-snippet: plugins/absolute/include/wolfpack/plugins/absolute/pose_processor.hpp
  using Fix = Sensor<"fix", AbsoluteSensor, AbsolutePoseProcessor<Space2d>>;
  est.process<"fix">(t, PoseMeasurement<Space2d>{p, R, cov});
  // doc-snippet-end
  static_assert(std::is_same_v<Estimator, Problem<Space2d, Odom, Rb, Fix, KeepAll, CeresBackend>>);
  CHECK(est.health().clean());
  CHECK(est.tree().landmarks<PointLandmark2d>().size() == 1);
  CHECK(est.solve().solved);
}

}  // namespace wolfpack::test
