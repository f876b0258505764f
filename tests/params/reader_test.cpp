#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "params/error_text.hpp"
#include "params/imu_noise_params.hpp"
#include "wolfpack/params/params.hpp"

namespace params = wolfpack::params;
using params::Reader;
using wolfpack_test::errorText;
using wolfpack_test::ImuNoiseParams;

TEST_CASE("params: the worked example reads a struct, with defaults, and finish() accepts it", "[params]") {
  Reader root(params::parse(R"({
    "sensors": { "imu": { "acc_noise": 0.02, "gyro_noise": 0.003, "gyro_drift": 2e-6 } }
  })"));
  const auto imu = root.child("sensors").required<ImuNoiseParams>("imu");
  root.finish();
  CHECK(imu.acc_noise == 0.02);
  CHECK(imu.gyro_noise == 0.003);
  CHECK(imu.acc_drift == 1e-4);  // absent: the struct's default
  CHECK(imu.gyro_drift == 2e-6);
}

TEST_CASE("params: an optional struct starts from the fallback and reads what is there", "[params]") {
  ImuNoiseParams fallback;
  fallback.acc_noise = 1.0;
  fallback.gyro_noise = 2.0;
  Reader root(params::parse(R"({"noise": {"acc_noise": 5, "gyro_noise": 6, "acc_drift": 0}})"));
  const auto present = root.optional("noise", fallback);
  const auto absent = root.optional("other", fallback);
  root.finish();
  CHECK(present.acc_noise == 5.0);
  CHECK(present.acc_drift == 0.0);
  CHECK(present.gyro_drift == 1e-5);
  CHECK(absent.acc_noise == 1.0);
  CHECK(absent.gyro_noise == 2.0);
}

TEST_CASE("params: scalars, strings, arrays and Eigen values", "[params]") {
  Reader r(params::parse(R"({
    "flag": true, "count": 7, "big": 4000000000, "neg": -3, "ratio": 0.5, "as_double": 2,
    "name": "imu", "arr": [1, 2, 3], "list": ["a", "b"], "empty": [],
    "gravity": [0, 0, -9.81], "row": [1, 2], "cov": [[1, 0.5], [0.5, 2]]
  })"));
  CHECK(r.required<bool>("flag"));
  CHECK(r.required<int>("count") == 7);
  CHECK(r.required<std::uint32_t>("big") == 4000000000u);
  CHECK(r.required<std::int64_t>("neg") == -3);
  CHECK(r.required<float>("ratio") == 0.5f);
  CHECK(r.required<double>("as_double") == 2.0);  // a JSON integer is a fine double
  CHECK(r.required<std::string>("name") == "imu");
  CHECK(r.required<std::array<int, 3>>("arr") == std::array<int, 3>{1, 2, 3});
  CHECK(r.required<std::vector<std::string>>("list") == std::vector<std::string>{"a", "b"});
  CHECK(r.required<std::vector<double>>("empty").empty());
  CHECK(r.required<Eigen::Vector3d>("gravity") == Eigen::Vector3d(0, 0, -9.81));
  CHECK(r.required<Eigen::RowVector2f>("row") == Eigen::RowVector2f(1, 2));
  Eigen::Matrix2d cov;
  cov << 1, 0.5, 0.5, 2;
  CHECK(r.required<Eigen::Matrix2d>("cov") == cov);
  CHECK(r.optional<int>("absent", 42) == 42);
  CHECK(r.optional<std::string>("absent_name", "default") == "default");
  r.finish();
}

TEST_CASE("params: rules accept what they should", "[params]") {
  Reader r(params::parse(R"({"a": 0, "b": 1, "mode": "rk4", "n": 4, "v": [0, 1, 2], "u": 3})"));
  CHECK(r.required<double>("a", params::nonNegative()) == 0.0);
  CHECK(r.required<double>("b", params::positive(), params::inRange(0.0, 1.0)) == 1.0);  // closed range
  CHECK(r.required<std::string>("mode", params::oneOf({"euler", "rk4"})) == "rk4");
  CHECK(r.required<int>("n", params::oneOf({1, 2, 4}), params::rule("must be even", [](int n) { return n % 2 == 0; })) == 4);
  CHECK(r.required<Eigen::Vector3d>("v", params::nonNegative()) == Eigen::Vector3d(0, 1, 2));
  CHECK(r.required<unsigned>("u", params::inRange(1, 10)) == 3u);  // unsigned vs int bounds: exact
  r.finish();
}

TEST_CASE("params: child readers, optional children, arrays of objects and keys", "[params]") {
  Reader root(params::parse(R"({
    "map": {"landmarks": [{"id": 1, "p": [1, 2]}, {"id": 2, "p": [3, 4]}]},
    "solver": {"max_iterations": 10}
  })"));
  const auto landmarks = root.child("map").children("landmarks");
  REQUIRE(landmarks.size() == 2);
  CHECK(landmarks[1].path() == "/map/landmarks/1");
  CHECK(landmarks[1].required<int>("id") == 2);
  CHECK(landmarks[1].required<Eigen::Vector2d>("p") == Eigen::Vector2d(3, 4));
  CHECK(landmarks[0].required<int>("id") == 1);
  CHECK(landmarks[0].required<Eigen::Vector2d>("p") == Eigen::Vector2d(1, 2));
  CHECK_FALSE(root.optionalChild("window").has_value());
  const auto solver = root.optionalChild("solver");
  REQUIRE(solver.has_value());
  CHECK(solver->keys() == std::vector<std::string>{"max_iterations"});
  CHECK(solver->has("max_iterations"));
  CHECK(solver->required<int>("max_iterations") == 10);
  root.finish();
}

TEST_CASE("params: JSON pointers escape '/' and '~' in keys", "[params]") {
  Reader root(params::parse(R"({"a/b": {"c~d": -1}})"));
  CHECK(errorText([&] { (void)root.child("a/b").required<double>("c~d", params::positive()); }) ==
        "[wolfpack.param.range] /a~1b/c~0d: must be > 0, got -1");
}

TEST_CASE("params: finish() on a child checks only that subtree", "[params]") {
  Reader root(params::parse(R"({"imu": {"acc_noise": 1, "gyro_noise": 1, "extra": 0}, "other": {"x": 1}})"));
  const Reader imu = root.child("imu");
  (void)imu.required<double>("acc_noise");
  (void)imu.required<double>("gyro_noise");
  const Reader other = root.child("other");
  (void)other.required<int>("x");
  CHECK_NOTHROW(other.finish());
  CHECK(errorText([&] { imu.finish(); }) ==
        "[wolfpack.param.unknown_key] /imu/extra: unknown key, expected one of \"acc_noise\", \"gyro_noise\"");
}

TEST_CASE("params: the root document may be a value", "[params]") {
  Reader root(params::parse("[1, 2, 3]"));
  CHECK(root.as<Eigen::Vector3i>() == Eigen::Vector3i(1, 2, 3));
  CHECK_NOTHROW(root.finish());
}
