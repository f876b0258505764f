// Transverse Mercator / UTM: IOGP's published USGS-formula example (forward and inverse), the WGS84
// meridian arc at 45° on a UTM central meridian, and grid round trips across a zone.
#include <wolfpack/plugins/gnss/utm.hpp>

#include "degrees.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace wolfpack;
using gnss::test::deg;

namespace {
// IOGP Publication 373-7-2 (EPSG Guidance Note 7-2), Transverse Mercator (USGS formulas) example:
// OSGB 1936 / British National Grid on the Airy 1830 ellipsoid.
gnss::TransverseMercator britishNationalGrid() {
  gnss::TransverseMercator tm;
  tm.a = 6377563.396;
  tm.f = 1.0 / 299.32496;
  tm.lat0 = deg(49);
  tm.lon0 = -deg(2);
  tm.k0 = 0.9996012717;
  tm.false_easting = 400000.0;
  tm.false_northing = -100000.0;
  return tm;
}
}  // namespace

TEST_CASE("gnss: Transverse Mercator matches IOGP's published example", "[gnss][utm]") {
  const gnss::TransverseMercator tm = britishNationalGrid();
  // φ = 50°30'00"N, λ = 00°30'00"E → E = 577274.99 m, N = 69740.50 m (published to the cm).
  const Eigen::Vector2d en = tm.toGrid(deg(50, 30), deg(0, 30));
  CHECK(std::abs(en.x() - 577274.99) < 0.01);
  CHECK(std::abs(en.y() - 69740.50) < 0.01);
  const Eigen::Vector2d ll = tm.toLatLon(577274.99, 69740.50);
  CHECK(std::abs(ll.x() - deg(50, 30)) < 1e-8);  // 1e-8 rad ≈ 6 cm; published grid is rounded to 1 cm
  CHECK(std::abs(ll.y() - deg(0, 30)) < 1e-8);
}

TEST_CASE("gnss: UTM on the central meridian is k0 times the WGS84 meridian arc", "[gnss][utm]") {
  const gnss::TransverseMercator tm = gnss::utm(18, true);
  CHECK(std::abs(tm.lon0 - (-deg(75))) < 1e-15);
  // The WGS84 meridian arc from the equator to 45° is 4 984 944.378 m (e.g. GeographicLib).
  const Eigen::Vector2d en = tm.toGrid(deg(45), -deg(75));
  CHECK(std::abs(en.x() - 500000.0) < 1e-6);
  CHECK(std::abs(en.y() - 0.9996 * 4984944.378) < 1e-3);
  CHECK(std::abs(gnss::utm(18, false).toGrid(-deg(45), -deg(75)).y() - (10000000.0 - 0.9996 * 4984944.378)) < 1e-3);
  const Eigen::Vector2d eq = tm.toGrid(0, -deg(72));  // 3° east on the equator: k > k0
  CHECK(eq.x() > 500000.0 + 0.9996 * 6378137.0 * deg(3));
  CHECK(std::abs(eq.y()) < 1e-6);
}

TEST_CASE("gnss: UTM grid round trips inside a zone", "[gnss][utm]") {
  const gnss::TransverseMercator tm = gnss::utm(18, true);
  double worst_m = 0;
  for (double lat = 0; lat <= 80; lat += 5)
    for (double dlon = -3; dlon <= 3; dlon += 0.5) {
      const double phi = deg(lat), lam = deg(-75 + dlon);
      const Eigen::Vector2d en = tm.toGrid(phi, lam);
      const Eigen::Vector2d back = tm.toLatLon(en.x(), en.y());
      const double d = std::hypot((back.x() - phi) * 6.4e6, (back.y() - lam) * 6.4e6 * std::cos(phi));
      worst_m = std::max(worst_m, d);
    }
  INFO("worst round trip " << worst_m << " m");
  CHECK(worst_m < 0.01);  // the series' truncation, millimetres at the zone edge
  // The rover's site (45.5178°N, 73.3933°W) is in zone 18: easting ≈ 625 km.
  const Eigen::Vector2d site = tm.toGrid(deg(45.5177796), deg(-73.3933377));
  CHECK(std::abs(site.x() - 625487) < 200);
  CHECK(std::abs(site.y() - 5041727) < 200);
}
