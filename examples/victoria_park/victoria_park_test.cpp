// Victoria Park end to end online (issue 12, item 3): every sighting used, every landmark of the
// file made once, no solve failed, the final window's χ² what its residual count predicts, and the
// final window's factor graph written.
#include "victoria_park.hpp"

#include "support/data.hpp"
#include "support/temp_files.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace wolfpack;
namespace vp = wolfpack::examples::victoria_park;

TEST_CASE("victoria_park: runs end to end online and keeps every landmark", "[victoria_park][real-data]") {
  const io::VictoriaPark data = io::readVictoriaPark(test::dataPath("victoria_park/victoria_park.txt"));
  REQUIRE(data.odometry.size() == 6968);
  REQUIRE(data.sightings.size() == 3640);
  std::set<int> ids;
  for (const auto& s : data.sightings) ids.insert(s.landmark);
  vp::RunOptions o;
  o.dot = test::writeTemp("wp_vp_window.dot", "");
  const vp::RunResult r = vp::run(data, o);
  CHECK(r.poses == 6969);
  CHECK(r.sightings == 3640);
  CHECK(r.landmarks == ids.size());
  CHECK(r.solves_failed == 0);
  CHECK(r.solves == r.keyframes + 1);  // one per keyframe (the first had nothing to solve) and the last
  // Whitened residuals of a consistent fit: the χ² of the window's factors near their dimension.
  CHECK(r.final_chi2 > 0);
  CHECK(r.final_chi2 < 4.0 * r.final_residuals);
  const std::string dot = test::readAll(o.dot);
  CHECK(dot.rfind("graph", 0) == 0);
  CHECK(dot.find("RangeBearing") != std::string::npos);
}
