// WGS84 geodetic ↔ ECEF ↔ ENU: reference points (the axes, the poles, EPSG's published example),
// round trips at the resolution of a double, the ENU frame's axes, and small offsets against the
// flat-earth (tangent-plane) approximation.
#include <wolfpack/plugins/gnss/geodetic.hpp>

#include "degrees.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

using namespace wolfpack;
using gnss::test::deg;
using gnss::Geodetic;

namespace {
constexpr double kPi = std::numbers::pi;
/// The spacing of doubles at |x|: the resolution of an ECEF coordinate of that size.
double ulp(double x) { return std::nextafter(std::abs(x), std::numeric_limits<double>::infinity()) - std::abs(x); }
}  // namespace

TEST_CASE("gnss: geodetic to ECEF at the axes and the poles", "[gnss][geodetic]") {
  const double a = gnss::wgs84::kA, b = gnss::wgs84::kB;
  CHECK(b == Approx(6356752.314245).margin(1e-6));  // NIMA TR8350.2 Table 3.1 (b = 6356752.3142 m)
  const auto eq = gnss::geodeticToEcef({0, 0, 0});
  CHECK(eq == Eigen::Vector3d(a, 0, 0));
  CHECK((gnss::geodeticToEcef({0, kPi / 2, 0}) - Eigen::Vector3d(0, a, 0)).norm() < 1e-9);
  CHECK((gnss::geodeticToEcef({0, kPi, 100}) - Eigen::Vector3d(-(a + 100), 0, 0)).norm() < 1e-9);
  CHECK((gnss::geodeticToEcef({kPi / 2, 0, 0}) - Eigen::Vector3d(0, 0, b)).norm() < 1e-9);
  CHECK((gnss::geodeticToEcef({-kPi / 2, 1.0, 250}) - Eigen::Vector3d(0, 0, -(b + 250))).norm() < 1e-9);
  // And back: exact angles and heights at these points.
  const Geodetic g_eq = gnss::ecefToGeodetic(Eigen::Vector3d(a + 5, 0, 0));
  CHECK(g_eq.lat == 0);
  CHECK(g_eq.lon == 0);
  CHECK(std::abs(g_eq.h - 5) < 1e-9);
  const Geodetic g_np = gnss::ecefToGeodetic(Eigen::Vector3d(0, 0, b + 7));
  CHECK(g_np.lat == kPi / 2);
  CHECK(g_np.lon == 0);  // on the polar axis λ = 0 by definition
  CHECK(std::abs(g_np.h - 7) < 1e-9);
  const Geodetic g_sp = gnss::ecefToGeodetic(Eigen::Vector3d(0, 0, -b));
  CHECK(g_sp.lat == -kPi / 2);
  CHECK(std::abs(g_sp.h) < 1e-9);
  const Geodetic g_w = gnss::ecefToGeodetic(Eigen::Vector3d(0, -a, 0));
  CHECK(g_w.lon == -kPi / 2);
}

TEST_CASE("gnss: geodetic to ECEF matches EPSG's published example", "[gnss][geodetic]") {
  // IOGP Publication 373-7-2 (EPSG Guidance Note 7-2), "Geographic/geocentric conversions" example,
  // WGS 84: φ = 53°48'33.820"N, λ = 2°07'46.380"E, h = 73.0 m → X = 3771793.968, Y = 140253.342,
  // Z = 5124304.349 m. The published figures are rounded to the mm: agree to within 0.5 mm.
  const Geodetic g{deg(53, 48, 33.820), deg(2, 7, 46.380), 73.0};
  const Eigen::Vector3d x_pub(3771793.968, 140253.342, 5124304.349);
  const Eigen::Vector3d x = gnss::geodeticToEcef(g);
  CHECK((x - x_pub).cwiseAbs().maxCoeff() <= 0.5e-3);
  // The inverse of the published (mm-rounded) point: within what 0.5 mm per axis moves φ, λ, h.
  const Geodetic back = gnss::ecefToGeodetic(x_pub);
  CHECK(std::abs(back.lat - g.lat) * 6.36e6 <= 0.87e-3);  // √3 · 0.5 mm along the meridian (M ≥ 6.36e6 m)
  CHECK(std::abs(back.lon - g.lon) * 6.39e6 * std::cos(g.lat) <= 0.71e-3);  // √2 · 0.5 mm along the parallel
  CHECK(std::abs(back.h - g.h) <= 0.87e-3);
}

TEST_CASE("gnss: geodetic-ECEF round trips at the resolution of a double", "[gnss][geodetic]") {
  // A double ECEF coordinate near the Earth's surface is only good to its spacing, ulp(6.4e6 m) =
  // 9.3e-10 m; geodeticToEcef rounds 3-4 times on the way. So a round trip cannot be held to 1e-9 m
  // in height: it is held to 6 ulp of |x_ecef| (5.6e-9 m at the surface; measured max 4.2 ulp over
  // 2e4 random points, Python double reference). Latitude comes back to ~1e-16 rad, held to 1e-12.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 20000; ++k) {
    const double h = k % 2 ? -1e4 + 2e4 * u(rng) : -1e4 + 2.5e7 * u(rng);  // surface, then up to GNSS orbits
    const Geodetic g{(u(rng) - 0.5) * kPi, (2 * u(rng) - 1) * kPi, h};
    const Eigen::Vector3d x = gnss::geodeticToEcef(g);
    const Geodetic back = gnss::ecefToGeodetic(x);
    const double res = ulp(x.norm());
    INFO("lat " << g.lat << " lon " << g.lon << " h " << g.h << " ulp " << res);
    CHECK(std::abs(back.lat - g.lat) < 1e-12);
    CHECK(std::abs(back.lon - g.lon) * std::cos(g.lat) < 1e-12);
    CHECK(std::abs(back.h - g.h) <= 6 * res);
    CHECK((gnss::geodeticToEcef(back) - x).cwiseAbs().maxCoeff() <= 6 * res);
  }
}

TEST_CASE("gnss: the ENU frame's axes, its origin and round trips", "[gnss][enu]") {
  const Geodetic origin{0.794435433788, -1.28095583999, 22.33};  // the planetary rover's first fix
  const gnss::LocalEnu enu(origin);
  const Eigen::Matrix3d& R = enu.rotationEcefEnu();
  CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-15);
  CHECK(std::abs(R.determinant() - 1) < 1e-15);
  // ENU of the origin is exactly zero, and the origin comes back.
  CHECK(enu.toEnu(origin) == Eigen::Vector3d::Zero());
  const Geodetic o_back = enu.toGeodetic(Eigen::Vector3d::Zero());
  CHECK(std::abs(o_back.lat - origin.lat) < 1e-15);
  CHECK(std::abs(o_back.lon - origin.lon) < 1e-15);
  CHECK(std::abs(o_back.h - origin.h) <= 6 * ulp(enu.originEcef().norm()));
  // Up is the ellipsoid normal: 1 km straight up is (0, 0, 1000) in ENU.
  const Eigen::Vector3d up = enu.toEnu({origin.lat, origin.lon, origin.h + 1000});
  CHECK((up - Eigen::Vector3d(0, 0, 1000)).cwiseAbs().maxCoeff() <= 6 * ulp(6.4e6));
  // East points to growing longitude, north to growing latitude.
  CHECK(enu.toEnu({origin.lat, origin.lon + 1e-6, origin.h}).x() > 0);
  CHECK(enu.toEnu({origin.lat + 1e-6, origin.lon, origin.h}).y() > 0);
  // ENU → geodetic → ENU over a 20 km square, 3 km of height.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d p = Eigen::Vector3d(1e4, 1e4, 1.5e3).cwiseProduct(wolfpack::io::drawVector<3>(u, rng));
    const Eigen::Vector3d back = enu.toEnu(enu.toGeodetic(p));
    CHECK((back - p).cwiseAbs().maxCoeff() <= 6 * ulp(6.4e6));
  }
}

TEST_CASE("gnss: small ENU offsets match the flat-earth approximation", "[gnss][enu]") {
  // To first order, dφ = n / (M + h) and dλ = e / ((N + h) cos φ), M = a(1 − e²)/(1 − e² sin²φ)^{3/2}
  // the meridian radius. The neglected terms are second order: the tangent plane leaves the surface
  // by d²/(2R) (up), and the meridians converge by d² tan φ / (2N) (east ↔ north); so the
  // difference must stay under (1 + |tan φ|) d² / R_min with R_min = b²/a = 6335439 m, the smallest
  // radius of curvature of the ellipsoid.
  const double e2 = gnss::wgs84::kE2, a = gnss::wgs84::kA;
  const double r_min = gnss::wgs84::kB * gnss::wgs84::kB / a;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 500; ++k) {
    const Geodetic origin{u(rng) * deg(70), u(rng) * kPi, 500 * u(rng)};
    const gnss::LocalEnu enu(origin);
    const double s = std::sin(origin.lat);
    const double n_radius = gnss::primeVerticalRadius(origin.lat);
    const double m_radius = a * (1 - e2) / std::pow(1 - e2 * s * s, 1.5);
    for (const double d : {1.0, 10.0, 100.0}) {
      const double de = d * u(rng), dn = d * u(rng), du = d * u(rng);
      const Geodetic g{origin.lat + dn / (m_radius + origin.h),
                       origin.lon + de / ((n_radius + origin.h) * std::cos(origin.lat)), origin.h + du};
      const Eigen::Vector3d p = enu.toEnu(g);
      const double bound = (1 + std::abs(std::tan(origin.lat))) * 3 * d * d / r_min;  // |offset|² ≤ 3 d²
      INFO("origin lat " << origin.lat << " d " << d << " bound " << bound);
      CHECK((p - Eigen::Vector3d(de, dn, du)).norm() <= bound);
    }
  }
}
