// wolfpack/plugins/gnss/geodetic.hpp — WGS84 geodetic ↔ ECEF ↔ local ENU coordinates.
//
// What: gnss::Geodetic (latitude φ, longitude λ [rad], height h [m] above the WGS84 ellipsoid), the
// conversions geodeticToEcef() / ecefToGeodetic(), the rotation R_ecef_enu of the local East-North-Up
// frame at a point, and gnss::LocalEnu: an ENU frame anchored at a geodetic origin that converts
// points ECEF ↔ ENU and geodetic ↔ ENU. A GNSS fix (lat, lon, h) becomes the position measurement of
// gnss::FixFactor (fix_factor.hpp) through LocalEnu::toEnu().
//
// Minimal use:
//   const gnss::LocalEnu enu(gnss::Geodetic{0.7944355, -1.2809558, 24.5});   // origin
//   Eigen::Vector3d p_enu = enu.toEnu(gnss::Geodetic{lat, lon, h});          // [m] east, north, up
//   gnss::Geodetic g = enu.toGeodetic(p_enu);                                // and back
//
// Invariants
//  * WGS84 (NIMA TR8350.2): a = 6378137 m, 1/f = 298.257223563; e² = f(2 − f).
//  * geodeticToEcef is the closed form; ecefToGeodetic iterates Bowring's (1976) latitude update
//    a fixed 4 times from his parametric-latitude start — for |h| < 1e7 m that reaches the double's
//    resolution (round trips are tested to 1e-9 m and 1e-12 rad from −10 km to GNSS orbit heights,
//    poles and the equator included); h = p cos φ + z sin φ − a √(1 − e² sin² φ), which has no 0/0
//    at the poles.
//  * λ ∈ (−π, π] (atan2); φ ∈ [−π/2, π/2]. On the polar axis (x = y = 0) λ = 0.
//  * ENU axes at (φ, λ): e = (−sin λ, cos λ, 0), n = (−sin φ cos λ, −sin φ sin λ, cos φ),
//    u = (cos φ cos λ, cos φ sin λ, sin φ); R_ecef_enu = [e n u] (columns), p_enu = R_ecef_enuᵀ (p_ecef − o_ecef).
//  * Double precision throughout; no allocation, no exceptions, no iostream (embedded-safe).
//
// WARNING
//  * Angles are radians. Datasets print degrees (gps-latlong.txt of the planetary rover) or
//    radians (its gnss_planetary.csv): convert before constructing a Geodetic.
//  * ENU's "up" is the ellipsoid normal at the origin, not at the point: far from the origin ENU is
//    a tangent-plane frame, and its z grows by ≈ d²/(2R) (8 cm at 1 km) along a level surface.
//  * h is ellipsoidal height, not height above the geoid / sea level (they differ by up to ~100 m;
//    ~−32 m in Montréal). Receivers report either; check which before fusing with a barometer.
//  * Near the Earth's centre (|p| ≲ 50 km) geodetic coordinates are ill-defined; ecefToGeodetic
//    returns finite but meaningless values there.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace wolfpack::gnss {

/// The WGS84 ellipsoid.
namespace wgs84 {
inline constexpr double kA = 6378137.0;                 // semi-major axis [m]
inline constexpr double kInvF = 298.257223563;          // inverse flattening
inline constexpr double kF = 1.0 / kInvF;               // flattening
inline constexpr double kB = kA * (1.0 - kF);           // semi-minor axis [m]
inline constexpr double kE2 = kF * (2.0 - kF);          // first eccentricity squared
inline constexpr double kEp2 = kE2 / (1.0 - kE2);       // second eccentricity squared
}  // namespace wgs84

/// A point in geodetic coordinates: latitude and longitude [rad], ellipsoidal height [m].
struct Geodetic {
  double lat = 0;
  double lon = 0;
  double h = 0;
};

/// The radius of curvature in the prime vertical, N(φ) = a / √(1 − e² sin² φ).
inline double primeVerticalRadius(double lat) {
  const double s = std::sin(lat);
  return wgs84::kA / std::sqrt(1.0 - wgs84::kE2 * s * s);
}

/// Geodetic → Earth-centred, Earth-fixed [m].
inline Eigen::Vector3d geodeticToEcef(const Geodetic& g) {
  const double sl = std::sin(g.lat), cl = std::cos(g.lat);
  const double n = wgs84::kA / std::sqrt(1.0 - wgs84::kE2 * sl * sl);
  return Eigen::Vector3d((n + g.h) * cl * std::cos(g.lon), (n + g.h) * cl * std::sin(g.lon),
                         (n * (1.0 - wgs84::kE2) + g.h) * sl);
}

/// ECEF [m] → geodetic (Bowring's iteration, a fixed 4 steps; see the header).
inline Geodetic ecefToGeodetic(const Eigen::Vector3d& p_ecef) {
  const double x = p_ecef.x(), y = p_ecef.y(), z = p_ecef.z();
  const double p = std::hypot(x, y);
  // Parametric latitude β from tan β = (1 − f) tan φ; start from the point's own direction.
  double sb_num = z, cb_num = (1.0 - wgs84::kF) * p;
  double lat = 0;
  for (int k = 0; k < 4; ++k) {
    const double r = std::hypot(sb_num, cb_num);
    const double sb = r > 0 ? sb_num / r : 0.0, cb = r > 0 ? cb_num / r : 1.0;
    lat = std::atan2(z + wgs84::kEp2 * wgs84::kB * sb * sb * sb, p - wgs84::kE2 * wgs84::kA * cb * cb * cb);
    sb_num = (1.0 - wgs84::kF) * std::sin(lat);
    cb_num = std::cos(lat);
  }
  const double sl = std::sin(lat), cl = std::cos(lat);
  const double h = p * cl + z * sl - wgs84::kA * std::sqrt(1.0 - wgs84::kE2 * sl * sl);
  return Geodetic{lat, std::atan2(y, x), h};
}

/// R_ecef_enu: the columns are the East, North and Up unit vectors at (lat, lon), in ECEF.
inline Eigen::Matrix3d rotationEcefEnu(double lat, double lon) {
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  Eigen::Matrix3d R;
  R << -so, -sl * co, cl * co,  //
      co, -sl * so, cl * so,    //
      0.0, cl, sl;
  return R;
}

/// A local East-North-Up frame anchored at a geodetic origin.
class LocalEnu {
 public:
  LocalEnu() : LocalEnu(Geodetic{}) {}
  explicit LocalEnu(const Geodetic& origin)
      : origin_(origin), o_ecef_(geodeticToEcef(origin)), R_ecef_enu_(gnss::rotationEcefEnu(origin.lat, origin.lon)) {}

  const Geodetic& origin() const { return origin_; }
  /// The origin in ECEF [m].
  const Eigen::Vector3d& originEcef() const { return o_ecef_; }
  /// The ENU axes in ECEF (columns e, n, u).
  const Eigen::Matrix3d& rotationEcefEnu() const { return R_ecef_enu_; }

  Eigen::Vector3d ecefToEnu(const Eigen::Vector3d& p_ecef) const { return R_ecef_enu_.transpose() * (p_ecef - o_ecef_); }
  Eigen::Vector3d enuToEcef(const Eigen::Vector3d& p_enu) const { return o_ecef_ + R_ecef_enu_ * p_enu; }
  Eigen::Vector3d toEnu(const Geodetic& g) const { return ecefToEnu(geodeticToEcef(g)); }
  Geodetic toGeodetic(const Eigen::Vector3d& p_enu) const { return ecefToGeodetic(enuToEcef(p_enu)); }

 private:
  Geodetic origin_;
  Eigen::Vector3d o_ecef_;
  Eigen::Matrix3d R_ecef_enu_;
};

}  // namespace wolfpack::gnss
