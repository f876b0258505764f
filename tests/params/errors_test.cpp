// Every error kind of params/, asserted word for word.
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

namespace {
// Reads /sensors/imu of `text` as ImuNoiseParams, then finish(): returns the error text.
std::string readImu(const char* text) {
  return errorText([&] {
    Reader root(params::parse(text));
    (void)root.child("sensors").required<ImuNoiseParams>("imu");
    root.finish();
  });
}
}  // namespace

TEST_CASE("params error: range, from the worked example", "[params][errors]") {
  CHECK(readImu(R"({"sensors": {"imu": {"acc_noise": -1, "gyro_noise": 1}}})") ==
        "[wolfpack.param.range] /sensors/imu/acc_noise: must be > 0, got -1");
  CHECK(readImu(R"({"sensors": {"imu": {"acc_noise": 1, "gyro_noise": 1, "acc_drift": -0.5}}})") ==
        "[wolfpack.param.range] /sensors/imu/acc_drift: must be >= 0, got -0.5");
}

TEST_CASE("params error: missing", "[params][errors]") {
  CHECK(readImu(R"({"sensors": {"imu": {"acc_noise": 1}}})") ==
        "[wolfpack.param.missing] /sensors/imu/gyro_noise: required key is missing");
  CHECK(readImu(R"({"sensors": {}})") == "[wolfpack.param.missing] /sensors/imu: required key is missing");
  CHECK(readImu(R"({})") == "[wolfpack.param.missing] /sensors: required key is missing");
}

TEST_CASE("params error: unknown key, with and without a suggestion", "[params][errors]") {
  CHECK(readImu(R"({"sensors": {"imu": {"acc_noise": 1, "gyro_noise": 1, "acc_nosie": 2}}})") ==
        "[wolfpack.param.unknown_key] /sensors/imu/acc_nosie: unknown key, did you mean \"acc_noise\"?");
  CHECK(readImu(R"({"sensors": {"imu": {"acc_noise": 1, "gyro_noise": 1, "gyro_drfit": 2}}})") ==
        "[wolfpack.param.unknown_key] /sensors/imu/gyro_drfit: unknown key, did you mean \"gyro_drift\"?");
  CHECK(readImu(R"({"sensors": {"imu": {"acc_noise": 1, "gyro_noise": 1}, "lidar": {}}})") ==
        "[wolfpack.param.unknown_key] /sensors/lidar: unknown key, expected one of \"imu\"");
  CHECK(readImu(R"({"sensors": {"imu": {"acc_noise": 1, "gyro_noise": 1}}, "solver": 3})") ==
        "[wolfpack.param.unknown_key] /solver: unknown key, expected one of \"sensors\"");
  CHECK(readImu(R"({"sensor": {"imu": {"acc_noise": 1, "gyro_noise": 1}}})") ==
        "[wolfpack.param.missing] /sensors: required key is missing");  // a missing key is reported first
  CHECK(errorText([] {
          Reader root(params::parse(R"({"a": {"b": 1}})"));
          (void)root.child("a");
          root.finish();
        }) == "[wolfpack.param.unknown_key] /a/b: unknown key, nothing is read here");
}

TEST_CASE("params error: type of scalars", "[params][errors]") {
  Reader r(params::parse(R"({"s": "abc", "f": 1.5, "f2": 2.0, "i": 1, "b": true, "o": {"k": 1}, "n": null})"));
  CHECK(errorText([&] { (void)r.required<double>("s"); }) == "[wolfpack.param.type] /s: must be a number, got \"abc\"");
  CHECK(errorText([&] { (void)r.required<double>("b"); }) == "[wolfpack.param.type] /b: must be a number, got true");
  CHECK(errorText([&] { (void)r.required<double>("n"); }) == "[wolfpack.param.type] /n: must be a number, got null");
  CHECK(errorText([&] { (void)r.required<int>("f"); }) == "[wolfpack.param.type] /f: must be an integer, got 1.5");
  CHECK(errorText([&] { (void)r.required<int>("f2"); }) == "[wolfpack.param.type] /f2: must be an integer, got 2.0");
  CHECK(errorText([&] { (void)r.required<bool>("i"); }) == "[wolfpack.param.type] /i: must be a boolean, got 1");
  CHECK(errorText([&] { (void)r.required<std::string>("i"); }) == "[wolfpack.param.type] /i: must be a string, got 1");
  CHECK(errorText([&] { (void)r.optional<std::string>("o", "x"); }) ==
        "[wolfpack.param.type] /o: must be a string, got {\"k\":1}");
  CHECK(errorText([&] { (void)r.child("i"); }) == "[wolfpack.param.type] /i: must be an object, got 1");
  CHECK(errorText([&] { (void)r.children("o"); }) == "[wolfpack.param.type] /o: must be an array, got {\"k\":1}");
}

TEST_CASE("params error: type of arrays, Eigen vectors and matrices", "[params][errors]") {
  Reader r(params::parse(R"({"g": [0, -9.81], "h": [0, "x", 1], "m": [[1, 0], [0, 1]], "m2": [[1, 0, 0], [0, 1]],
                             "a": 3, "objs": [{"k": 1}, 2]})"));
  CHECK(errorText([&] { (void)r.required<Eigen::Vector3d>("g"); }) ==
        "[wolfpack.param.type] /g: must have 3 elements, got 2");
  CHECK(errorText([&] { (void)r.required<Eigen::Vector3d>("h"); }) ==
        "[wolfpack.param.type] /h/1: must be a number, got \"x\"");
  CHECK(errorText([&] { (void)r.required<std::array<double, 3>>("g"); }) ==
        "[wolfpack.param.type] /g: must have 3 elements, got 2");
  CHECK(errorText([&] { (void)r.required<Eigen::Vector3d>("a"); }) == "[wolfpack.param.type] /a: must be an array, got 3");
  CHECK(errorText([&] { (void)r.required<Eigen::Matrix3d>("m"); }) == "[wolfpack.param.type] /m: must have 3 rows, got 2");
  CHECK(errorText([&] { (void)r.required<Eigen::Matrix<double, 2, 3>>("m2"); }) ==
        "[wolfpack.param.type] /m2/1: must have 3 elements, got 2");
  CHECK(errorText([&] { (void)r.required<std::vector<int>>("h"); }) ==
        "[wolfpack.param.type] /h/1: must be an integer, got \"x\"");
  CHECK(errorText([&] { (void)r.children("objs"); }) == "[wolfpack.param.type] /objs/1: must be an object, got 2");
}

TEST_CASE("params error: range of rules and of integer types", "[params][errors]") {
  Reader r(params::parse(R"({"ratio": 1.5, "mode": "midpoint", "n": 3, "odd": 3, "byte": 300, "u": -1,
                             "bias": [0.1, 0.2, -0.5], "m": [[1, -2], [3, 4]], "huge": 1e300})"));
  CHECK(errorText([&] { (void)r.required<double>("ratio", params::inRange(0.0, 1.0)); }) ==
        "[wolfpack.param.range] /ratio: must be in [0.0, 1.0], got 1.5");
  CHECK(errorText([&] { (void)r.required<int>("n", params::inRange(4, 8)); }) ==
        "[wolfpack.param.range] /n: must be in [4, 8], got 3");
  CHECK(errorText([&] { (void)r.optional<std::string>("mode", "euler", params::oneOf({"euler", "rk4"})); }) ==
        "[wolfpack.param.range] /mode: must be one of \"euler\", \"rk4\", got \"midpoint\"");
  CHECK(errorText([&] { (void)r.required<int>("n", params::oneOf({1, 2, 4})); }) ==
        "[wolfpack.param.range] /n: must be one of 1, 2, 4, got 3");
  CHECK(errorText([&] { (void)r.required<int>("odd", params::rule("must be even", [](int n) { return n % 2 == 0; })); }) ==
        "[wolfpack.param.range] /odd: must be even, got 3");
  CHECK(errorText([&] { (void)r.required<std::uint8_t>("byte"); }) == "[wolfpack.param.range] /byte: must be in [0, 255], got 300");
  CHECK(errorText([&] { (void)r.required<unsigned>("u"); }) ==
        "[wolfpack.param.range] /u: must be in [0, 4294967295], got -1");
  CHECK(errorText([&] { (void)r.required<Eigen::Vector3d>("bias", params::nonNegative()); }) ==
        "[wolfpack.param.range] /bias/2: must be >= 0, got -0.5");
  CHECK(errorText([&] { (void)r.required<Eigen::Matrix2d>("m", params::positive()); }) ==
        "[wolfpack.param.range] /m/0/1: must be > 0, got -2");
  CHECK(errorText([&] {
          (void)r.required<Eigen::Matrix2d>("m", params::rule("must be symmetric", [](const Eigen::Matrix2d& m) {
                                              return m.isApprox(m.transpose());
                                            }));
        }) == "[wolfpack.param.range] /m: must be symmetric, got [[1,-2],[3,4]]");
  CHECK(errorText([&] { (void)r.required<float>("huge"); }) == "[wolfpack.param.range] /huge: must be finite in float, got 1e+300");
}

TEST_CASE("params error: the root, long values, and the fields of Error", "[params][errors]") {
  CHECK(errorText([] { (void)Reader(params::parse("[1, 2]")).required<int>("x"); }) ==
        "[wolfpack.param.type] /: must be an object, got [1,2]");
  CHECK(errorText([] {
          (void)Reader(params::parse(R"({"s": "0123456789012345678901234567890123456789012345678901234567890123456789"})"))
              .required<int>("s");
        }) == "[wolfpack.param.type] /s: must be an integer, got \"01234567890123456789012345678901234567890123456789012345...");  // 60 characters
  try {
    (void)Reader(params::parse(R"({"sensors": {"imu": {"acc_noise": -1}}})"))
        .child("sensors")
        .child("imu")
        .required<double>("acc_noise", params::positive());
    FAIL("no error thrown");
  } catch (const params::Error& e) {
    CHECK(e.kind() == params::ErrorKind::Range);
    CHECK(e.id() == "wolfpack.param.range");
    CHECK(e.path() == "/sensors/imu/acc_noise");
    CHECK(e.rule() == "must be > 0");
    CHECK(e.value() == "-1");
  }
}

// Inputs found by trying bad parameters (issue 14): each was a crash, a hang-like cost, or an
// exception that is not params::Error.
TEST_CASE("params error: hostile documents give the named error, cheaply", "[params][errors]") {
  // A number beyond double's range was nlohmann's out_of_range (the fuzzer's 5-byte find).
  CHECK(errorText([] { (void)params::parse("[1e400]"); }) ==
        "[wolfpack.param.parse] <string>: invalid JSON: number overflow parsing '1e400'");
  CHECK(errorText([] { (void)params::parse(R"({"acc_noise": -1e400})", "x.json"); }) ==
        "[wolfpack.param.parse] x.json: invalid JSON: number overflow parsing '-1e400'");

  // A value nested 100000 deep where a number belongs: printing it in the message recursed through
  // all of it (stack overflow); now the message shows its first 60 characters.
  const std::string deep = "{\"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  CHECK(errorText([&] { (void)Reader(params::parse(deep)).required<double>("x"); }) ==
        "[wolfpack.param.type] /x: must be a number, got " + std::string(57, '[') + "...");

  // A 2 MB misspelled key: the did-you-mean search cost 690 MB and 35 s, and the key was echoed whole.
  const std::string key(2'000'000, 'a');
  const std::string doc = R"({"sensors": {"imu": {"acc_noise": 1, "gyro_noise": 1, ")" + key + R"(": 2}}})";
  const std::string text = readImu(doc.c_str());
  CHECK(text == "[wolfpack.param.unknown_key] /sensors/imu/" + std::string(40, 'a') +
                    "... (2000000 bytes): unknown key, expected one of \"acc_drift\", \"acc_noise\", \"gyro_drift\", "
                    "\"gyro_noise\"");
}
