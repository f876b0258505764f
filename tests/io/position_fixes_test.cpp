// The position-fix CSV (t_ns,x,y,z,sigma): what is written reads back bit for bit, and every
// malformed line is reported with its file and line, word for word.
#include "support/temp_files.hpp"

#include <wolfpack/io/position_fixes.hpp>
#include <wolfpack/io/noise.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace wolfpack;
using test::errorOf;
using test::readAll;
using test::writeTemp;

TEST_CASE("io: position fixes round-trip bit for bit", "[io][fixes]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1e4, 1e4);
  std::vector<io::PositionFix> fixes;
  for (int k = 0; k < 200; ++k)
    fixes.push_back({TimeStamp::fromNanoseconds(1'403'715'273'262'142'976 + k * 200'000'000LL + (k % 3)),
                     wolfpack::io::drawVector<3>(u, rng), 0.05 + std::abs(u(rng)) * 1e-4});
  const std::string path = writeTemp("wp_fixes.csv", "");
  io::writePositionFixes(path, fixes);
  const auto back = io::readPositionFixes(path);
  REQUIRE(back.size() == fixes.size());
  for (std::size_t k = 0; k < fixes.size(); ++k) {
    CHECK(back[k].t == fixes[k].t);
    CHECK(back[k].p == fixes[k].p);  // exact
    CHECK(back[k].sigma == fixes[k].sigma);
  }
  CHECK(readAll(path).rfind("# t_ns,x,y,z,sigma\n1403715273262142976,", 0) == 0);
}

TEST_CASE("io: malformed position fixes name the file and the line", "[io][fixes]") {
  const std::string head = "# t_ns,x,y,z,sigma\n1000,1,2,3,0.2\n";
  CHECK(errorOf([&] { io::readPositionFixes(writeTemp("wp_f1.csv", head + "2000,1,2,3\n")); }) ==
        "[wolfpack.io.parse] wp_f1.csv:3: expected 5 comma-separated numbers, got 4");
  CHECK(errorOf([&] { io::readPositionFixes(writeTemp("wp_f2.csv", head + "2000,1,nan,3,0.2\n")); }) ==
        "[wolfpack.io.parse] wp_f2.csv:3: field 3 is not a finite number: \"nan\"");
  CHECK(errorOf([&] { io::readPositionFixes(writeTemp("wp_f3.csv", head + "1000,1,2,3,0.2\n")); }) ==
        "[wolfpack.io.parse] wp_f3.csv:3: time stamp 1000 does not increase");
  CHECK(errorOf([&] { io::readPositionFixes(writeTemp("wp_f4.csv", head + "2000,1,2,3,0\n")); }) ==
        "[wolfpack.io.parse] wp_f4.csv:3: sigma must be > 0, got 0.000000");
  CHECK(errorOf([&] { io::readPositionFixes(writeTemp("wp_f5.csv", head + "2.5e3,1,2,3,0.2\n")); }) ==
        "[wolfpack.io.parse] wp_f5.csv:3: field 1 is not a time stamp in ns: \"2.5e3\"");
  const std::vector<io::PositionFix> bad{{TimeStamp::fromNanoseconds(1), Eigen::Vector3d(0, std::nan(""), 0), 0.1}};
  CHECK(errorOf<io::WriteError>([&] { io::writePositionFixes(writeTemp("wp_f6.csv", ""), bad); }) ==
        "[wolfpack.io.value] wp_f6.csv:2: fix 0 is not finite or has sigma <= 0");
}

// Found by trying bad input (issue 14): the format's own column names as a plain header line were
// refused; with CR-only line ends a '#' header made the whole file one comment, read as empty.
TEST_CASE("io: a column-name header is accepted, CR-only line ends are refused", "[io][fixes][bad-input]") {
  const auto fixes = io::readPositionFixes(writeTemp("wp_f7.csv", "t_ns, x, y, z, sigma\n1000,1,2,3,0.2\n2000,1,2,3,0.2\n"));
  REQUIRE(fixes.size() == 2);
  CHECK(fixes[1].t.ns() == 2000);
  // Only as the first data line, and only the format's names: anything else is data, and wrong.
  CHECK(errorOf([&] { io::readPositionFixes(writeTemp("wp_f8.csv", "t,x,y,z,sigma\n1000,1,2,3,0.2\n")); }) ==
        "[wolfpack.io.parse] wp_f8.csv:1: field 1 is not a time stamp in ns: \"t\"");
  CHECK(errorOf([&] { io::readPositionFixes(writeTemp("wp_f9.csv", "1000,1,2,3,0.2\nt_ns,x,y,z,sigma\n")); }) ==
        "[wolfpack.io.parse] wp_f9.csv:2: field 1 is not a time stamp in ns: \"t_ns\"");
  CHECK(errorOf([&] { io::readPositionFixes(writeTemp("wp_f10.csv", "# t_ns,x,y,z,sigma\r1000,1,2,3,0.2\r2000,1,2,3,0.2\r")); }) ==
        "[wolfpack.io.parse] wp_f10.csv:1: carriage return inside a line: CR-only line ends? (use LF or CRLF)");
  CHECK(io::readPositionFixes(writeTemp("wp_f11.csv", "1000,1,2,3,0.2\r\n")).size() == 1);  // CRLF stays fine
  CHECK(io::readPositionFixes(writeTemp("wp_f12.csv", "# nothing but a comment\n")).empty());  // the caller says so
}
