#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "params/error_text.hpp"
#include "params/imu_noise_params.hpp"
#include "wolfpack/params/params.hpp"

namespace params = wolfpack::params;
using wolfpack_test::errorText;

namespace {
// A file under the system temp dir, removed at the end of the test.
struct TempFile {
  std::filesystem::path path;
  TempFile(const std::string& name, const std::string& content)
      : path(std::filesystem::temp_directory_path() / ("wolfpack_params_" + name)) {
    std::ofstream(path) << content;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
};
}  // namespace

TEST_CASE("params::load reads a file, comments allowed", "[params][load]") {
  const TempFile f("ok.json", "// IMU noise\n{ \"acc_noise\": 0.01, /* m/s^2 */ \"gyro_noise\": 0.002 }\n");
  params::Reader r(params::load(f.path));
  const auto p = r.as<wolfpack_test::ImuNoiseParams>();
  r.finish();
  CHECK(p.acc_noise == 0.01);
  CHECK(p.gyro_noise == 0.002);
}

TEST_CASE("params error: file", "[params][load][errors]") {
  const auto missing = std::filesystem::temp_directory_path() / "wolfpack_params_does_not_exist.json";
  CHECK(errorText([&] { (void)params::load(missing); }) ==
        "[wolfpack.param.file] " + missing.string() + ": cannot open file");
  CHECK(errorText([] { (void)params::load("/nonexistent/dir/x.json"); }) ==
        "[wolfpack.param.file] /nonexistent/dir/x.json: cannot open file");
  const auto dir = std::filesystem::temp_directory_path();
  CHECK(errorText([&] { (void)params::load(dir); }) == "[wolfpack.param.file] " + dir.string() + ": cannot open file");
}

TEST_CASE("params error: parse, from a file and from a string", "[params][load][errors]") {
  const TempFile f("bad.json", "{\"a\": 1,\n \"b\": }");
  CHECK(errorText([&] { (void)params::load(f.path); }) ==
        "[wolfpack.param.parse] " + f.path.string() +
            ": invalid JSON at byte 16: parse error at line 2, column 7: syntax error while parsing value - "
            "unexpected '}'; expected '[', '{', or a literal");
  CHECK(errorText([] { (void)params::parse("{\"a\": x}"); }) ==
        "[wolfpack.param.parse] <string>: invalid JSON at byte 7: parse error at line 1, column 7: syntax error while "
        "parsing value - invalid literal; last read: '\"a\": x'");
  CHECK(errorText([] { (void)params::parse("", "inline.json"); }) ==
        "[wolfpack.param.parse] inline.json: invalid JSON at byte 1: parse error at line 1, column 1: syntax error "
        "while parsing value - unexpected end of input; expected '[', '{', or a literal");
}

// reader.hpp's "Minimal use" block, at namespace scope as it is written.
namespace doc_reader {
// doc-snippet: include/wolfpack/params/reader.hpp
struct ImuNoiseParams { double acc_noise = 0, gyro_noise = 0, acc_drift = 1e-4, gyro_drift = 1e-5; };

// Found by ADL: lets `required<ImuNoiseParams>(key)` / `optional(key, fallback)` read the struct.
void readParams(params::Reader& r, ImuNoiseParams& p) {
  p.acc_noise  = r.required<double>("acc_noise", params::positive());
  p.gyro_noise = r.required<double>("gyro_noise", params::positive());
  p.acc_drift  = r.optional("acc_drift", p.acc_drift, params::nonNegative());   // default: as declared
  p.gyro_drift = r.optional("gyro_drift", p.gyro_drift, params::nonNegative());
}

ImuNoiseParams readImu(const std::string& json_file) {
  params::Reader root = params::Reader::fromFile(json_file);   // or Reader::fromText(text)
  auto imu = root.child("sensors").required<ImuNoiseParams>("imu");
  root.finish();  // throws [wolfpack.param.unknown_key] /sensors/imu/acc_nosie: unknown key, did you mean "acc_noise"?
  return imu;
}
// doc-snippet-end
}  // namespace doc_reader

TEST_CASE("doc snippet: params/reader.hpp", "[params][load][docs]") {
  const TempFile good("doc_reader.json", R"({"sensors": {"imu": {"acc_noise": 0.02, "gyro_noise": 0.001}}})");
  const doc_reader::ImuNoiseParams imu = doc_reader::readImu(good.path.string());
  CHECK(imu.acc_noise == 0.02);
  CHECK(imu.gyro_noise == 0.001);
  CHECK(imu.acc_drift == 1e-4);  // as declared
  const TempFile typo("doc_reader_typo.json",
                      R"({"sensors": {"imu": {"acc_noise": 0.02, "gyro_noise": 0.001, "acc_nosie": 1}}})");
  CHECK(errorText([&] { (void)doc_reader::readImu(typo.path.string()); }) ==
        "[wolfpack.param.unknown_key] /sensors/imu/acc_nosie: unknown key, did you mean \"acc_noise\"?");
  CHECK(errorText([] { (void)doc_reader::readImu("/nonexistent/doc_reader.json"); }) ==
        "[wolfpack.param.file] /nonexistent/doc_reader.json: cannot open file");
  CHECK(errorText([] { (void)params::Reader::fromText("{\"a\": x}", "inline.json"); }).rfind(
            "[wolfpack.param.parse] inline.json: invalid JSON at byte 7", 0) == 0);
}

// load.hpp's "Minimal use" block (cmake/check_doc_snippets.cmake compares them).
TEST_CASE("doc snippet: params/load.hpp", "[params][load][docs]") {
  const TempFile f("doc.json", "{\"acc_noise\": 0.02}");
  const std::string json_file = f.path.string();
  // doc-snippet: include/wolfpack/params/load.hpp
  params::Reader root(params::load(json_file));
  params::Reader inline_(params::parse(R"({"acc_noise": 0.01})"));
  // doc-snippet-end
  CHECK(root.required<double>("acc_noise") == 0.02);
  CHECK(inline_.required<double>("acc_noise") == 0.01);
  root.finish();
  inline_.finish();
}
