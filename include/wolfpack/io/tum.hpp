// wolfpack/io/tum.hpp — TUM RGB-D trajectory files: `timestamp tx ty tz qx qy qz qw` per line.
//
// What: readTum() reads a trajectory (the format of the TUM RGB-D benchmark, Sturm et al. IROS 2012,
// and of the `evo` / `rpg_trajectory_evaluation` tools) into TumPose{t, T_w_b}; writeTum() writes one
// that readTum() gives back bit for bit (for unit-to-rounding quaternions, i.e. any lie::SO3). Stamps are decimal seconds, positions in the file's unit
// (metres by convention), the quaternion in x y z w order — the storage order of lie::SO3/SE3, so the
// seven numbers after the stamp are exactly lie::SE3d's coefficients.
//
// Minimal use:
//   std::vector<io::TumPose> gt = io::readTum(dir + "/groundtruth.txt");
//   Eigen::Vector3d p_w_b = gt[0].T_w_b.translation();
//   poses.push_back(io::tumPose(t, lie::SE2d(x, y, heading)));   // a planar robot's: z = 0, yaw about z
//   io::writeTum(dir + "/estimate.txt", poses);   // "# timestamp tx ty tz qx qy qz qw" + one line each
//
// Invariants
//  * Reading: lines that are empty or start with '#' are comments; every other line holds exactly 8
//    numbers separated by blanks (the TUM format) or by commas (CSV exports of the same columns), or
//    io::ReadError names the file and line, with the texts of io/detail/text_lines.hpp:
//    `[wolfpack.io.parse] traj.txt:3: expected 8 space-separated numbers, got 7`. Stamps strictly
//    increase. The quaternion must have unit norm within kTumQuaternionTolerance (printed files
//    round to ~1e-6; far from 1 means swapped columns or a broken writer) and is then normalized —
//    unless it is unit up to rounding (|‖q‖² − 1| ≤ 1e-15), which is kept as written. Nothing is
//    skipped silently.
//  * Stamps: plain decimal text converts to integer ns exactly ("1403715273.262142976"); exponent
//    notation ("1.536097411110763073e+09") goes through a double (~0.2 µs at Unix times).
//  * Writing: the stamp with exactly 9 decimals from the integer ns (secondsText), every other number
//    in the shortest text that reads back to the same double (std::to_chars). Non-finite values or
//    stamps that do not increase raise io::WriteError before anything unreadable is written.
//
// WARNING
//  * The frames are the file's: TUM says nothing about which body or world frame a trajectory is
//    in (EuRoC's TUM file is the Vicon marker's pose, not the IMU's — see shared/data/README.md).
//  * Eigen::Quaterniond's 4-scalar constructor is (w, x, y, z); the file is x y z w.
//  * Quaternions that are not unit to rounding are normalized on reading: writing such a pose back
//    does not reproduce the file's text.
#pragma once

#include <wolfpack/io/detail/io_inline.hpp>
#include <wolfpack/io/detail/text_lines.hpp>
#include <wolfpack/io/error.hpp>
#include <wolfpack/lie/se2.hpp>
#include <wolfpack/lie/se3.hpp>
#include <wolfpack/state/time_stamp.hpp>

#include <Eigen/Core>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace wolfpack::io {

/// One trajectory sample: the pose of the body in the trajectory's world frame at t.
struct TumPose {
  TimeStamp t;
  lie::SE3d T_w_b;
};

/// How far from 1 a quaternion's norm may be on reading (before it is normalized).
inline constexpr double kTumQuaternionTolerance = 1e-3;

namespace detail {
/// |‖q‖² − 1| below this (≈ 4.5 ε) is a unit quaternion up to rounding: read without renormalizing.
inline constexpr double kUnitToRounding = 1e-15;
}  // namespace detail

/// A planar pose as a TUM pose: z = 0, the heading a rotation about z (how evo and the TUM tools
/// take a 2D trajectory); planarPose() gives (x, y, heading) back.
inline TumPose tumPose(TimeStamp t, const lie::SE2d& T_w_b) {
  return {t, lie::SE3d(Eigen::Vector3d(T_w_b.translation().x(), T_w_b.translation().y(), 0.0),
                       lie::SO3d::exp(Eigen::Vector3d(0.0, 0.0, T_w_b.angle())))};
}
/// The planar part of a TUM pose: (x, y) and the heading of its x axis in the x-y plane.
inline lie::SE2d planarPose(const TumPose& p) {
  const Eigen::Vector3d x_axis = p.T_w_b.so3().act(Eigen::Vector3d::UnitX());
  return lie::SE2d(p.T_w_b.translation().x(), p.T_w_b.translation().y(), std::atan2(x_axis.y(), x_axis.x()));
}

/// The trajectory in `path` (the format above).
WOLFPACK_IO_INLINE std::vector<TumPose> readTum(const std::string& path);
/// Writes `# timestamp tx ty tz qx qy qz qw` and one line per pose. `name` is the file name used in
/// error messages.
WOLFPACK_IO_INLINE void writeTum(std::ostream& out, const std::vector<TumPose>& poses, const std::string& name = "stream");
/// Writes the trajectory to `path` (created or truncated).
WOLFPACK_IO_INLINE void writeTum(const std::string& path, const std::vector<TumPose>& poses);

#if WOLFPACK_IO_DEFINITIONS  // io/detail/io_inline.hpp

WOLFPACK_IO_INLINE std::vector<TumPose> readTum(const std::string& path) {
  return detail::readRows<8, TumPose>(
      path, detail::Separator::kCommaOrWhitespace, detail::kSeconds,
      [](TimeStamp t, const double (&v)[7], const std::string& where) {
        const lie::SE3d::Coeffs c = Eigen::Map<const lie::SE3d::Coeffs>(v);
        const double norm = c.tail<4>().norm();
        if (!(std::abs(norm - 1.0) <= kTumQuaternionTolerance)) {
          char text[32];
          const auto end = std::to_chars(text, text + sizeof text, norm).ptr;
          throw ReadError("wolfpack.io.parse", where,
                          "quaternion qx qy qz qw (fields 5-8) has norm " + std::string(text, end) + ", expected 1");
        }
        // Unit to rounding (what any writer of a lie::SO3 prints): kept bit for bit, so that
        // readTum(writeTum(x)) == x; normalizing again would move it by an ulp. Else normalized.
        if (std::abs(c.tail<4>().squaredNorm() - 1.0) <= detail::kUnitToRounding) return TumPose{t, lie::SE3d(c, lie::detail::kUnchecked)};
        return TumPose{t, lie::SE3d(c)};
      });
}

namespace detail {
/// The shortest decimal text that reads back as exactly v.
inline void appendShortest(std::string& out, double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  out.append(text, end);
}
}  // namespace detail

WOLFPACK_IO_INLINE void writeTum(std::ostream& out, const std::vector<TumPose>& poses, const std::string& name) {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const std::string where = name + ":" + std::to_string(k + 2);  // the line it would be written on
    const auto& c = poses[k].T_w_b.coeffs();
    if (!c.allFinite()) throw WriteError("wolfpack.io.value", where, "pose " + std::to_string(k) + " is not finite");
    if (k > 0 && poses[k].t <= poses[k - 1].t)
      throw WriteError("wolfpack.io.value", where,
                       "time stamp " + std::string(secondsText(poses[k].t).view()) + " does not increase");
    text += secondsText(poses[k].t).view();
    for (int i = 0; i < 7; ++i) {
      text += ' ';
      detail::appendShortest(text, c[i]);
    }
    text += '\n';
  }
  detail::writeAllOrThrow(out, text, name);
}

WOLFPACK_IO_INLINE void writeTum(const std::string& path, const std::vector<TumPose>& poses) {
  detail::writeFileOrThrow(path, [&](std::ostream& out, const std::string& name) { writeTum(out, poses, name); });
}

#endif  // WOLFPACK_IO_DEFINITIONS

}  // namespace wolfpack::io
