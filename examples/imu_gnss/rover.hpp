// examples/imu_gnss/rover.hpp — the imu_gnss example's inputs from the canada_planetary_rover
// dataset (../shared/data/canada_planetary_rover: UTIAS/STARS energy-aware planetary navigation
// dataset, Lamarre, Limoyo, Marić, Kelly, IJRR 2020, as redistributed with NaveGo): the real 200 Hz
// IMU, the real (noise-added) 20 Hz GNSS fixes in geodetic coordinates, and the UTM reference poses
// for a distance report. Formats, axes and clocks: docs/datasets/canada_planetary_rover.md.
//
// What:
//   * planetaryRover(dir, opt) — Inputs: imu_planetary_part{1,2}.csv concatenated, its axes mapped
//     into the rover's body frame (base_link, x forward, y left, z up); gnss_planetary.csv converted
//     to ENU at its first fix (gnss::LocalEnu) and moved onto the IMU clock (t_imu = t_gnss +
//     opt.gnss_clock_offset); and `initial`, the first frame's state made from the data (no truth):
//     p = mean of the first second of fixes, v = 0 (at rest), roll/pitch from the mean specific force
//     of the first second (at rest), yaw from the GNSS course over ground of the first minute minus
//     the gyro's heading change (see initialYaw()).
//   * roverReference(dir, opt) — global-pose-utm.txt (UTM zone 18N, base_link) in the same ENU frame,
//     on the IMU clock (t_imu = t_unix − first raw GPS stamp − opt.reference_clock_offset).
//
// The files are read line by line with io/detail/text_lines.hpp (each CSV's one header line must be
// the expected one); any malformed line raises io::ReadError naming the file and the line.
//
// WARNING
//  * The GNSS clock is not the IMU's (offset 4.1 s, known to ±0.7 s; see the dataset note); the
//    reference poses are the dataset's own IMU+GPS fusion: a consistency check, not ground truth.
//  * The GNSS fixes carry ~5 m of synthetic white noise per axis (the dataset's): σ = 5 m.
#pragma once

#include "imu_gnss.hpp"

#include <wolfpack/io/detail/text_lines.hpp>
#include <wolfpack/io/error.hpp>
#include <wolfpack/io/tum.hpp>
#include <wolfpack/plugins/gnss/geodetic.hpp>
#include <wolfpack/plugins/gnss/utm.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace wolfpack::examples::imu_gnss {

struct RoverOptions {
  double gnss_clock_offset = 4.1;       // [s] t_imu = t_gnss + this (measured: 3.1 … 4.8, dataset note)
  double reference_clock_offset = 0.40; // [s] IMU t = 0 at the first raw GPS stamp + this (measured)
  double fix_sigma = 5.0;               // [m] per axis (the dataset's added noise, residuals agree)
  double rest_seconds = 1.0;            // the rover stands still for the first 1.3 s (IMU onset)
  double yaw_seconds = 60.0;            // GNSS course used for the initial yaw
};

namespace rover {
/// R_base_imu: IMU x = right, y = backward, z = down in base_link (FLU). Symmetric and its own inverse.
inline Eigen::Matrix3d rotationBaseImu() {
  Eigen::Matrix3d R;
  R << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  return R;
}

struct GnssRow {
  TimeStamp t;
  gnss::Geodetic g;  // lat, lon [rad], h [m]
  Eigen::Vector3d v_ned;
};

/// A CSV with one header line (which must equal `header`) and N numbers per data line.
template <int N, class Row, class Make>
std::vector<Row> readCsvWithHeader(const std::string& path, const std::string& header, Make make) {
  std::ifstream in = io::detail::openOrThrow(path);
  const std::string name = io::detail::baseName(path);
  std::vector<Row> rows;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = name + ":" + std::to_string(number);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number == 1) {
      if (line != header) throw io::ReadError("wolfpack.io.parse", where, "expected the header \"" + header + "\", got \"" + line + "\"");
      continue;
    }
    if (io::detail::isComment(line)) continue;
    std::int64_t stamp = 0;
    double values[N - 1];
    const std::string text = io::detail::parseLine<N>(line, where, io::detail::Separator::kComma, io::detail::kSeconds, stamp, values);
    const TimeStamp t = TimeStamp::fromNanoseconds(stamp);
    if (!rows.empty() && t <= rows.back().t) throw io::ReadError("wolfpack.io.parse", where, "time stamp " + text + " does not increase");
    rows.push_back(make(t, values));
  }
  if (in.bad()) throw io::ReadError("wolfpack.io.file", path, "read error");
  return rows;
}

/// The IMU in base_link: (acc, gyro) = R_base_imu (acc, gyro)_imu.
/// The rotation taking unit vector a to unit vector b: Eigen's Quaternion::FromTwoVectors without its
/// JacobiSVD (2.3 s of this example's compile for the antiparallel case, here an axis ⟂ a).
inline Eigen::Quaterniond rotationBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = a.dot(b);
  if (c < -1.0 + 1e-12) {  // a ≈ −b: a half turn about any axis perpendicular to a
    Eigen::Index k = 0;
    a.cwiseAbs().minCoeff(&k);
    const Eigen::Vector3d axis = a.cross(Eigen::Vector3d::Unit(k)).normalized();
    return Eigen::Quaterniond(0.0, axis.x(), axis.y(), axis.z());
  }
  const double s = std::sqrt(2.0 * (1.0 + c));  // |q| = 1: w = cos(θ/2) = s/2, v = (a × b)/s
  const Eigen::Vector3d v = a.cross(b) / s;
  return Eigen::Quaterniond(0.5 * s, v.x(), v.y(), v.z());
}

inline std::vector<ImuSample> readImu(const std::string& path) {
  const Eigen::Matrix3d R = rotationBaseImu();
  return readCsvWithHeader<7, ImuSample>(path, "t_s,wx_rad_s,wy_rad_s,wz_rad_s,ax_m_s2,ay_m_s2,az_m_s2",
                                         [&](TimeStamp t, const double (&v)[6]) {
    ImuSample s{t, {}};
    s.u << R * Eigen::Vector3d(v[3], v[4], v[5]), R * Eigen::Vector3d(v[0], v[1], v[2]);
    return s;
  });
}

inline std::vector<GnssRow> readGnss(const std::string& path) {
  return readCsvWithHeader<7, GnssRow>(path, "t_s,lat_rad,lon_rad,h_m,vN_m_s,vE_m_s,vD_m_s", [](TimeStamp t, const double (&v)[6]) {
    return GnssRow{t, gnss::Geodetic{v[0], v[1], v[2]}, Eigen::Vector3d(v[3], v[4], v[5])};
  });
}

inline double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

/// The body's yaw at the first IMU sample (ENU, from east, counter-clockwise): for each fix of the
/// first `seconds` with a horizontal speed over 0.3 m/s, course(v_ENU) − ∫ω_z (the gyro's heading
/// change since the start, rest bias removed), averaged on the circle weighted by speed². Assumes
/// the rover drives forward (base_link x along its velocity) — a skid-steer rover does, mostly.
inline double initialYaw(const std::vector<ImuSample>& imu, const std::vector<GnssRow>& gnss, Duration gnss_to_imu,
                         double gyro_z_bias, double seconds) {
  double s = 0, c = 0, heading = 0;
  std::size_t k = 1;
  const TimeStamp end = imu.front().t + Duration::fromSeconds(seconds);
  for (const GnssRow& f : gnss) {
    const TimeStamp t = f.t + gnss_to_imu;
    if (t > end) break;
    for (; k < imu.size() && imu[k].t <= t; ++k) heading += (imu[k].u[5] - gyro_z_bias) * (imu[k].t - imu[k - 1].t).seconds();
    const double ve = f.v_ned.y(), vn = f.v_ned.x(), w = ve * ve + vn * vn;
    if (w < 0.09) continue;
    const double yaw0 = wrap(std::atan2(vn, ve) - heading);
    s += w * std::sin(yaw0);
    c += w * std::cos(yaw0);
  }
  return std::atan2(s, c);
}
}  // namespace rover

inline Inputs planetaryRover(const std::string& dir, const RoverOptions& opt = {}) {
  Inputs in;
  in.name = "canada_planetary_rover (real IMU, real GNSS)";
  in.imu = rover::readImu(dir + "/imu_planetary_part1.csv");
  for (const ImuSample& s : rover::readImu(dir + "/imu_planetary_part2.csv")) {
    if (!in.imu.empty() && s.t <= in.imu.back().t) throw io::ReadError("wolfpack.io.parse", "imu_planetary_part2.csv", "does not continue part 1");
    in.imu.push_back(s);
  }
  const std::vector<rover::GnssRow> gnss = rover::readGnss(dir + "/gnss_planetary.csv");
  if (in.imu.empty() || gnss.empty()) throw io::ReadError("wolfpack.io.parse", dir, "no IMU samples or no fixes");
  const gnss::LocalEnu enu(gnss.front().g);
  const Duration offset = Duration::fromSeconds(opt.gnss_clock_offset);
  for (const auto& f : gnss) in.fixes.push_back({f.t + offset, enu.toEnu(f.g), opt.fix_sigma});
  in.lever = Eigen::Vector3d::Zero();  // unknown; the example keeps it fixed at zero (JSON)

  // Noise: no data sheet. White noise from the driving vibration (0.2–0.5 m/s² rms at 200 Hz),
  // random walks loose enough for a MEMS unit.
  motion::ImuParams<double> noise;
  noise.acc_noise = 0.03;
  noise.gyro_noise = 2e-3;
  noise.acc_drift = 1e-3;
  noise.gyro_drift = 1e-4;
  in.imu_noise = noise;

  // The first frame, from the data.
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
  std::size_t n = 0;
  for (const ImuSample& s : in.imu) {
    if ((s.t - in.imu.front().t).seconds() >= opt.rest_seconds) break;
    f += s.u.head<3>();
    w += s.u.tail<3>();
    ++n;
  }
  f /= static_cast<double>(n);
  w /= static_cast<double>(n);
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  std::size_t m = 0;
  for (const auto& x : in.fixes)
    if (x.t < in.fixes.front().t + Duration::fromSeconds(1.0)) p0 += x.p, ++m;
  p0 /= static_cast<double>(m);
  const Eigen::Quaterniond tilt = rover::rotationBetween(f.normalized(), Eigen::Vector3d::UnitZ());
  const double yaw = rover::initialYaw(in.imu, gnss, offset, w.z(), opt.yaw_seconds);
  io::EurocState x0;
  x0.t = in.imu.front().t;
  x0.p = p0;
  x0.v = Eigen::Vector3d::Zero();
  x0.q = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * tilt).normalized();
  x0.b_g = w;                          // the rest mean (report only: the JSON holds the prior)
  x0.b_a = Eigen::Vector3d::Zero();    // not separable from the tilt at rest
  in.initial = x0;
  return in;
}

/// global-pose-utm.txt in the ENU frame of planetaryRover() (origin: gnss_planetary's first fix),
/// on the IMU clock: base_link poses.
inline std::vector<io::TumPose> roverReference(const std::string& dir, const RoverOptions& opt = {}) {
  const std::vector<rover::GnssRow> gnss = rover::readGnss(dir + "/gnss_planetary.csv");
  const gnss::LocalEnu enu(gnss.front().g);
  // The first raw GPS stamp (gps-latlong.txt's first data line): the IMU's t = 0 is that + offset.
  struct Raw {
    TimeStamp t;
  };
  const auto raw = io::detail::readRows<4, Raw>(dir + "/gps-latlong.txt", io::detail::Separator::kComma, io::detail::kSeconds,
                                                [](TimeStamp t, const double (&)[3], const std::string&) { return Raw{t}; });
  if (raw.empty()) throw io::ReadError("wolfpack.io.parse", "gps-latlong.txt", "no fixes");
  const TimeStamp imu0 = raw.front().t + Duration::fromSeconds(opt.reference_clock_offset);
  const gnss::TransverseMercator utm = gnss::utm(18, true);
  // UTM grid north differs from true north by the meridian convergence (~1.15° here): orientations
  // are rotated by it about the vertical.
  std::vector<io::TumPose> out;
  for (const io::TumPose& r : io::readTum(dir + "/global-pose-utm.txt")) {
    const Eigen::Vector3d pg = r.T_w_b.translation();
    const Eigen::Vector3d p = enu.toEnu(utm.toGeodetic(pg.x(), pg.y(), pg.z()));
    // The grid's y axis in ENU, from a 1 m grid-north step: grid axes = ENU axes turned by `rot`.
    const Eigen::Vector3d d = enu.toEnu(utm.toGeodetic(pg.x(), pg.y() + 1.0, pg.z())) - p;
    const double rot = std::atan2(-d.x(), d.y());
    const Eigen::Quaterniond q = Eigen::AngleAxisd(rot, Eigen::Vector3d::UnitZ()) * Eigen::Quaterniond(r.T_w_b.rotation());
    Eigen::Matrix<double, 7, 1> c;
    c << p, q.x(), q.y(), q.z(), q.w();
    out.push_back({TimeStamp::fromNanoseconds((r.t - imu0).ns()), lie::SE3d(c)});
  }
  return out;
}


/// The rover run's figures: |z − (p + R l)| of every fix against the keyframe it was joined to (the
/// nearest, within `tolerance`), as the keyframes left the window; the per-axis rms of z − (p + R l);
/// and the distance of every keyframe to the reference (interpolated linearly in time; keyframes
/// outside the reference's span are skipped).
struct RoverFigures {
  std::size_t fixes = 0, keyframes = 0;
  double fix_median = 0, fix_p95 = 0, fix_max = 0;
  Eigen::Vector3d fix_rms_enu = Eigen::Vector3d::Zero();
  double ref_median = 0, ref_max = 0, ref_horizontal_median = 0, ref_final = 0;
  double ref_yaw_median_deg = 0, ref_yaw_abs_median_deg = 0;  // heading minus the reference's (signed; absolute)
};

inline RoverFigures roverFigures(const Inputs& in, const Report& r, const std::vector<io::TumPose>& ref, double tolerance = 0.55) {
  RoverFigures out;
  std::vector<double> res, dist, hdist, dyaw, adyaw;
  Eigen::Vector3d sq = Eigen::Vector3d::Zero();
  const auto tol = Duration::fromSeconds(tolerance).ns();
  for (const io::PositionFix& f : in.fixes) {
    auto hi = r.trajectory.lower_bound(f.t.ns());
    auto best = r.trajectory.end();
    if (hi != r.trajectory.end()) best = hi;
    if (hi != r.trajectory.begin()) {
      auto lo = std::prev(hi);
      if (best == r.trajectory.end() || f.t.ns() - lo->first < best->first - f.t.ns()) best = lo;
    }
    if (best == r.trajectory.end() || std::abs(best->first - f.t.ns()) > tol) continue;
    const Eigen::Vector3d e = f.p - (best->second.p + best->second.q * r.lever);
    res.push_back(e.norm());
    sq += e.cwiseAbs2();
  }
  out.fixes = res.size();
  if (!res.empty()) {
    out.fix_median = percentile(res, 0.5);
    out.fix_p95 = percentile(res, 0.95);
    out.fix_max = *std::max_element(res.begin(), res.end());
    out.fix_rms_enu = (sq / static_cast<double>(res.size())).cwiseSqrt();
  }
  for (const auto& [ns, e] : r.trajectory) {
    const TimeStamp t = TimeStamp::fromNanoseconds(ns);
    if (ref.empty() || t < ref.front().t || t > ref.back().t) continue;
    auto hi = std::lower_bound(ref.begin(), ref.end(), t, [](const io::TumPose& a, TimeStamp x) { return a.t < x; });
    Eigen::Vector3d p = hi->T_w_b.translation();
    Eigen::Quaterniond q(hi->T_w_b.rotation());
    if (hi->t != t) {
      const auto& a = *(hi - 1);
      const double f = (t - a.t).seconds() / (hi->t - a.t).seconds();
      p = a.T_w_b.translation() + f * (hi->T_w_b.translation() - a.T_w_b.translation());
      q = Eigen::Quaterniond(a.T_w_b.rotation()).slerp(f, q);
    }
    const Eigen::Vector3d x = (e.q * q.conjugate()) * Eigen::Vector3d::UnitX();
    dyaw.push_back(std::atan2(x.y(), x.x()) * 180.0 / 3.14159265358979323846);
    adyaw.push_back(std::abs(dyaw.back()));
    dist.push_back((e.p - p).norm());
    hdist.push_back((e.p - p).head<2>().norm());
    out.ref_final = dist.back();
  }
  out.keyframes = dist.size();
  if (!dist.empty()) {
    out.ref_median = percentile(dist, 0.5);
    out.ref_max = *std::max_element(dist.begin(), dist.end());
    out.ref_horizontal_median = percentile(hdist, 0.5);
    out.ref_yaw_median_deg = percentile(dyaw, 0.5);
    out.ref_yaw_abs_median_deg = percentile(adyaw, 0.5);
  }
  return out;
}

}  // namespace wolfpack::examples::imu_gnss
