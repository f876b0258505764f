// wolfpack/plugins/gnss/utm.hpp — Transverse Mercator / UTM grid ↔ geodetic (latitude, longitude).
//
// What: gnss::TransverseMercator (ellipsoid, natural origin, scale, false easting/northing) with
// toGrid() (φ, λ → easting, northing) and toGeodetic() (easting, northing → φ, λ); gnss::utm(zone,
// north) builds the WGS84 UTM projection of a zone. Used to bring UTM reference trajectories (the
// planetary rover's global-pose-utm.txt, zone 18N) into a gnss::LocalEnu frame:
//   const gnss::TransverseMercator tm = gnss::utm(18, true);
//   gnss::Geodetic g = tm.toGeodetic(easting, northing, h);      // then LocalEnu::toEnu(g)
//
// Invariants
//  * The USGS series (Snyder, *Map Projections — A Working Manual*, USGS PP 1395, 1987, pp. 60–64;
//    the same formulas as IOGP Publication 373-7-2 §3.5.3.1 "Transverse Mercator (USGS formulas)"),
//    to e⁶ in the meridian arc and the sixth power of the longitude difference: millimetre-level
//    within a UTM zone (±3° from the central meridian); degrades beyond ~4°, do not use far outside.
//  * UTM: λ0 = 6·zone − 183 [deg], k0 = 0.9996, false easting 500 km, false northing 0 (north) or
//    10 000 km (south), φ0 = 0.
//  * Radians in and out; heights are passed through untouched (a map projection is 2D).
//  * No allocation, no exceptions, no iostream (embedded-safe).
//
// WARNING
//  * A grid north is not true north: the meridian convergence (≈ 1.15° at the rover's site, zone 18N)
//    rotates UTM axes against ENU; convert points through geodetic, never by subtracting an origin.
//  * The zone is not in the coordinates: read it from the dataset (easting ≈ 625 km at 45.5°N, 73.4°W
//    is zone 18).
#pragma once

#include <wolfpack/plugins/gnss/geodetic.hpp>

#include <cmath>

namespace wolfpack::gnss {

struct TransverseMercator {
  double a = wgs84::kA;         // semi-major axis [m]
  double f = wgs84::kF;         // flattening
  double lat0 = 0;              // latitude of natural origin [rad]
  double lon0 = 0;              // longitude of natural origin (central meridian) [rad]
  double k0 = 0.9996;           // scale factor at the natural origin
  double false_easting = 500000.0;
  double false_northing = 0.0;

  double e2() const { return f * (2.0 - f); }

  /// The meridian arc length from the equator to φ [m].
  double meridianArc(double lat) const {
    const double e = e2(), e4 = e * e, e6 = e4 * e;
    return a * ((1 - e / 4 - 3 * e4 / 64 - 5 * e6 / 256) * lat - (3 * e / 8 + 3 * e4 / 32 + 45 * e6 / 1024) * std::sin(2 * lat) +
                (15 * e4 / 256 + 45 * e6 / 1024) * std::sin(4 * lat) - (35 * e6 / 3072) * std::sin(6 * lat));
  }

  /// (φ, λ) [rad] → (easting, northing) [m].
  Eigen::Vector2d toGrid(double lat, double lon) const {
    const double e = e2(), ep2 = e / (1 - e);
    const double s = std::sin(lat), c = std::cos(lat), t = std::tan(lat);
    const double n = a / std::sqrt(1 - e * s * s), T = t * t, C = ep2 * c * c, A = (lon - lon0) * c;
    const double A2 = A * A, A3 = A2 * A, A4 = A3 * A, A5 = A4 * A, A6 = A5 * A;
    const double east = false_easting + k0 * n * (A + (1 - T + C) * A3 / 6 + (5 - 18 * T + T * T + 72 * C - 58 * ep2) * A5 / 120);
    const double north = false_northing + k0 * (meridianArc(lat) - meridianArc(lat0) +
                                                n * t * (A2 / 2 + (5 - T + 9 * C + 4 * C * C) * A4 / 24 +
                                                         (61 - 58 * T + T * T + 600 * C - 330 * ep2) * A6 / 720));
    return {east, north};
  }

  /// (easting, northing) [m] → (φ, λ) [rad] (the footpoint-latitude series).
  Eigen::Vector2d toLatLon(double east, double north) const {
    const double e = e2(), e4 = e * e, e6 = e4 * e, ep2 = e / (1 - e);
    const double m1 = meridianArc(lat0) + (north - false_northing) / k0;
    const double mu = m1 / (a * (1 - e / 4 - 3 * e4 / 64 - 5 * e6 / 256));
    const double r = std::sqrt(1 - e), e1 = (1 - r) / (1 + r), e1_2 = e1 * e1, e1_3 = e1_2 * e1, e1_4 = e1_3 * e1;
    const double lat1 = mu + (3 * e1 / 2 - 27 * e1_3 / 32) * std::sin(2 * mu) + (21 * e1_2 / 16 - 55 * e1_4 / 32) * std::sin(4 * mu) +
                        (151 * e1_3 / 96) * std::sin(6 * mu) + (1097 * e1_4 / 512) * std::sin(8 * mu);
    const double s = std::sin(lat1), c = std::cos(lat1), t = std::tan(lat1);
    const double w = 1 - e * s * s;
    const double n1 = a / std::sqrt(w), r1 = a * (1 - e) / (w * std::sqrt(w)), T1 = t * t, C1 = ep2 * c * c;
    const double D = (east - false_easting) / (n1 * k0), D2 = D * D, D3 = D2 * D, D4 = D3 * D, D5 = D4 * D, D6 = D5 * D;
    const double lat = lat1 - (n1 * t / r1) * (D2 / 2 - (5 + 3 * T1 + 10 * C1 - 4 * C1 * C1 - 9 * ep2) * D4 / 24 +
                                               (61 + 90 * T1 + 298 * C1 + 45 * T1 * T1 - 252 * ep2 - 3 * C1 * C1) * D6 / 720);
    const double lon = lon0 + (D - (1 + 2 * T1 + C1) * D3 / 6 + (5 - 2 * C1 + 28 * T1 - 3 * C1 * C1 + 8 * ep2 + 24 * T1 * T1) * D5 / 120) / c;
    return {lat, lon};
  }

  /// Grid + height → Geodetic (the height passes through).
  Geodetic toGeodetic(double east, double north, double h) const {
    const Eigen::Vector2d g = toLatLon(east, north);
    return Geodetic{g.x(), g.y(), h};
  }
};

/// The WGS84 UTM projection of `zone` (1…60), northern or southern hemisphere.
inline TransverseMercator utm(int zone, bool north) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  TransverseMercator tm;
  tm.lon0 = (6.0 * zone - 183.0) * kDeg;
  tm.false_northing = north ? 0.0 : 10000000.0;
  return tm;
}

}  // namespace wolfpack::gnss
