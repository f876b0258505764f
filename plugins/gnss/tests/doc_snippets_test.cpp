// The plugin's headers' "Minimal use" blocks, compiled and run: the text between the markers is the
// header's (cmake/check_doc_snippets.cmake compares them), the checks after it say what it promises.
#include <wolfpack/plugins/gnss/geodetic.hpp>

#include <catch2/catch.hpp>

using namespace wolfpack;

TEST_CASE("doc snippet: geodetic.hpp", "[gnss][docs]") {
  const double lat = 0.7944400, lon = -1.2809500, h = 30.0;  // ~30 m north-east of the origin, 5.5 m up
  // doc-snippet: plugins/gnss/include/wolfpack/plugins/gnss/geodetic.hpp
  const gnss::LocalEnu enu(gnss::Geodetic{0.7944355, -1.2809558, 24.5});   // origin
  Eigen::Vector3d p_enu = enu.toEnu(gnss::Geodetic{lat, lon, h});          // [m] east, north, up
  gnss::Geodetic g = enu.toGeodetic(p_enu);                                // and back
  // doc-snippet-end
  CHECK(p_enu.x() > 0);
  CHECK(p_enu.y() > 0);
  CHECK(p_enu.z() == Approx(5.5).margin(0.01));
  CHECK(g.lat == Approx(lat).epsilon(1e-12));
  CHECK(g.lon == Approx(lon).epsilon(1e-12));
  CHECK(g.h == Approx(h).margin(1e-6));
}
