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
