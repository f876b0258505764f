// wolfpack/plugins/gnss/fix_processor.hpp — the GNSS receiver as a sensor, and its processor: the
// core's AbsoluteProcessor with this plugin's FixFactor.
//
// What: GnssSensor has one static parameter, the antenna lever arm ExtrinsicP ("Ps": the antenna's
// position in the body), fixed or estimated (self-calibration) from the parameters or JSON.
// GnssFixProcessor takes a GnssFix (the antenna position in the problem's local ENU frame and its
// covariance, m²) and puts one FixFactor on the keyframe within its time tolerance; it votes for a
// keyframe per fix when `vote.enabled`. Its loss (JSON `loss`) is the fix factor's robust loss.
//
// Minimal use:
//   using Gnss = Sensor<"gnss", GnssSensor, GnssFixProcessor>;
//   const gnss::LocalEnu enu(first_fix);                       // geodetic.hpp: the world frame
//   est.process<"gnss">(t, GnssFix{enu.toEnu(fix), cov_enu});
//
// WARNING: the world frame of the Problem is the ENU frame of the fixes (fix_factor.hpp's WARNING):
// the first frame's orientation prior is in ENU too.
#pragma once

#include <wolfpack/plugins/gnss/fix_factor.hpp>
#include <wolfpack/problem/processors/absolute_processor.hpp>

#include <Eigen/Core>

#include <optional>

namespace wolfpack {

struct GnssSensor {
  using StaticKeys = meta::TypeList<key::ExtrinsicP>;
  using DynamicKeys = meta::TypeList<>;
};

struct GnssFix {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();                    // antenna position, local ENU [m]
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();       // ENU [m²]
};

namespace gnss {
struct FixPolicy {
  using Measurement = GnssFix;
  using Factor = FixFactor;
  static std::optional<Factor> factor(const Measurement& m) { return FixFactor::fromCovariance(m.p, m.covariance); }
  static const Eigen::Vector3d& vector(const Measurement& m) { return m.p; }
  static const Eigen::Matrix3d& covariance(const Measurement& m) { return m.covariance; }
};
}  // namespace gnss

using GnssFixProcessor = AbsoluteProcessor<"gnss_fix", gnss::FixPolicy>;

}  // namespace wolfpack
