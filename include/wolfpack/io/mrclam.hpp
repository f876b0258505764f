// wolfpack/io/mrclam.hpp — the UTIAS Multi-Robot Cooperative Localization and Mapping dataset
// (MRCLAM, Leung et al. 2011): five planar robots, their commanded velocities, their camera's
// range-bearing sightings of barcoded landmarks and of each other, and Vicon ground truth.
//
// What: readMrclam(dir) reads a dataset folder: Barcodes.dat (subject → barcode),
// Landmark_Groundtruth.dat (subject, x, y, σx, σy), and per robot k = 1…5 RobotK_Odometry.dat
// (t [s], v [m/s], ω [rad/s]), RobotK_Measurement.dat (t, barcode, range [m], bearing [rad]) and
// RobotK_Groundtruth.dat (t, x, y, θ). Sightings keep the barcode as recorded; subjectOf() maps it
// (landmarks are subjects 6–20, robots 1–5). groundTruthAt() interpolates the Vicon poses.
//
// Minimal use:
//   const io::MrclamDataset d = io::readMrclam(dir);          // e.g. ../shared/data/mrclam_dataset6
//   for (const io::MrclamSighting& s : d.robots[0].sightings)
//     if (auto subject = d.subjectOf(s.barcode); subject && d.isLandmark(*subject)) use(*subject, s);
//
// Invariants: as every reader here (io/detail/text_lines.hpp), '#' and empty lines are comments and
// any other line has exactly its field count of finite numbers, or io::ReadError names the file and
// the line. Stamps do not decrease; odometry may repeat a stamp (the files do: 1–10 per robot) and
// sightings of one image share theirs. Barcodes and subjects are unique; σ > 0.
//
// WARNING
//  * The odometry is the *commanded* (v, ω), each held until the next record: the motion
//    processor's MotionHold::kForward.
//  * Each robot's files start seconds before it moves; stamps are Unix seconds (ms resolution).
#pragma once

#include <wolfpack/io/detail/io_inline.hpp>
#include <wolfpack/io/detail/text_lines.hpp>
#include <wolfpack/io/error.hpp>
#include <wolfpack/state/time_stamp.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wolfpack::io {

struct MrclamOdometry {
  TimeStamp t;
  double v = 0, w = 0;  // [m/s], [rad/s]
};
struct MrclamSighting {
  TimeStamp t;
  int barcode = 0;
  double range = 0, bearing = 0;  // [m], [rad]
};
struct MrclamPose {
  TimeStamp t;
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  // x, y [m], θ [rad]
};
struct MrclamLandmark {
  int subject = 0;
  Eigen::Vector2d p = Eigen::Vector2d::Zero(), sigma = Eigen::Vector2d::Ones();
};
struct MrclamRobot {
  std::vector<MrclamOdometry> odometry;
  std::vector<MrclamSighting> sightings;
  std::vector<MrclamPose> groundtruth;
};

struct MrclamDataset {
  std::map<int, int> subject_of_barcode;
  std::vector<MrclamLandmark> landmarks;
  std::array<MrclamRobot, 5> robots;

  std::optional<int> subjectOf(int barcode) const {
    const auto it = subject_of_barcode.find(barcode);
    if (it == subject_of_barcode.end()) return std::nullopt;
    return it->second;
  }
  static bool isLandmark(int subject) { return subject >= 6 && subject <= 20; }
  const MrclamLandmark* landmark(int subject) const {
    for (const auto& l : landmarks)
      if (l.subject == subject) return &l;
    return nullptr;
  }
};

/// The dataset folder `dir` (the files above).
WOLFPACK_IO_INLINE MrclamDataset readMrclam(const std::string& dir);
/// Its files one at a time.
WOLFPACK_IO_INLINE std::vector<MrclamOdometry> readMrclamOdometry(const std::string& path);
WOLFPACK_IO_INLINE std::vector<MrclamSighting> readMrclamMeasurements(const std::string& path);
WOLFPACK_IO_INLINE std::vector<MrclamPose> readMrclamGroundtruth(const std::string& path);
WOLFPACK_IO_INLINE std::map<int, int> readMrclamBarcodes(const std::string& path);  // barcode → subject
WOLFPACK_IO_INLINE std::vector<MrclamLandmark> readMrclamLandmarks(const std::string& path);

/// The ground truth at t: positions linear, the angle along the shorter arc; nullopt outside its span.
inline std::optional<Eigen::Vector3d> groundTruthAt(const std::vector<MrclamPose>& gt, TimeStamp t) {
  if (gt.empty() || t < gt.front().t || t > gt.back().t) return std::nullopt;
  const auto it = std::lower_bound(gt.begin(), gt.end(), t, [](const MrclamPose& p, TimeStamp s) { return p.t < s; });
  if (it->t == t) return it->pose;
  const MrclamPose& a = *(it - 1);
  const MrclamPose& b = *it;
  const double u = (t - a.t).seconds() / (b.t - a.t).seconds();
  constexpr double kTwoPi = 6.283185307179586;
  const double dth = std::remainder(b.pose[2] - a.pose[2], kTwoPi);
  Eigen::Vector3d p = a.pose + u * (b.pose - a.pose);
  p[2] = std::remainder(a.pose[2] + u * dth, kTwoPi);
  return p;
}

#if WOLFPACK_IO_DEFINITIONS  // io/detail/io_inline.hpp

namespace detail {

// Lines of N finite numbers with no time stamp (Barcodes.dat, Landmark_Groundtruth.dat).
template <int N, class Make>
void forEachNumberRow(const std::string& path, Make make) {
  std::ifstream in = openOrThrow(path);
  const std::string name = baseName(path);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (isComment(line)) continue;
    const std::string where = name + ":" + std::to_string(number);
    double v[N];
    const int count = forEachField(line, Separator::kWhitespace, [&](int k, std::string_view tok) {
      if (k >= N) return;
      if (!parseFinite(tok, v[k]))
        throw ReadError("wolfpack.io.parse", where,
                        "field " + std::to_string(k + 1) + " is not a finite number: \"" + std::string(tok) + "\"");
    });
    if (count != N)
      throw ReadError("wolfpack.io.parse", where,
                      "expected " + std::to_string(N) + " space-separated numbers, got " + std::to_string(count));
    make(v, where);
  }
  if (in.bad()) throw ReadError("wolfpack.io.file", path, "read error");
}

inline int integerField(double v, int field, const std::string& where) {
  if (v != std::floor(v) || std::abs(v) > 1e9)
    throw ReadError("wolfpack.io.parse", where, "field " + std::to_string(field) + " is not an integer: " + std::to_string(v));
  return static_cast<int>(v);
}

}  // namespace detail

WOLFPACK_IO_INLINE std::vector<MrclamOdometry> readMrclamOdometry(const std::string& path) {
  return detail::readRows<3, MrclamOdometry>(
      path, detail::Separator::kWhitespace, detail::kSeconds,
      [](TimeStamp t, const double (&v)[2], const std::string&) { return MrclamOdometry{t, v[0], v[1]}; }, {},
      detail::StampOrder::kNonDecreasing);
}

WOLFPACK_IO_INLINE std::vector<MrclamSighting> readMrclamMeasurements(const std::string& path) {
  return detail::readRows<4, MrclamSighting>(
      path, detail::Separator::kWhitespace, detail::kSeconds,
      [](TimeStamp t, const double (&v)[3], const std::string& where) {
        if (!(v[1] > 0))
          throw ReadError("wolfpack.io.range", where, "range must be > 0, got " + std::to_string(v[1]));
        return MrclamSighting{t, detail::integerField(v[0], 2, where), v[1], v[2]};
      },
      {}, detail::StampOrder::kNonDecreasing);
}

WOLFPACK_IO_INLINE std::vector<MrclamPose> readMrclamGroundtruth(const std::string& path) {
  return detail::readRows<4, MrclamPose>(path, detail::Separator::kWhitespace, detail::kSeconds,
                                         [](TimeStamp t, const double (&v)[3], const std::string&) {
    return MrclamPose{t, Eigen::Vector3d(v[0], v[1], v[2])};
  });
}

WOLFPACK_IO_INLINE std::map<int, int> readMrclamBarcodes(const std::string& path) {
  std::map<int, int> subject_of_barcode;
  std::map<int, int> barcode_of_subject;
  detail::forEachNumberRow<2>(path, [&](const double (&v)[2], const std::string& where) {
    const int subject = detail::integerField(v[0], 1, where), barcode = detail::integerField(v[1], 2, where);
    if (!barcode_of_subject.emplace(subject, barcode).second)
      throw ReadError("wolfpack.io.parse", where, "subject " + std::to_string(subject) + " is listed twice");
    if (!subject_of_barcode.emplace(barcode, subject).second)
      throw ReadError("wolfpack.io.parse", where, "barcode " + std::to_string(barcode) + " is listed twice");
  });
  return subject_of_barcode;
}

WOLFPACK_IO_INLINE std::vector<MrclamLandmark> readMrclamLandmarks(const std::string& path) {
  std::vector<MrclamLandmark> out;
  detail::forEachNumberRow<5>(path, [&](const double (&v)[5], const std::string& where) {
    const int subject = detail::integerField(v[0], 1, where);
    if (!(v[3] > 0) || !(v[4] > 0))
      throw ReadError("wolfpack.io.range", where, "the standard deviations must be > 0");
    for (const auto& l : out)
      if (l.subject == subject) throw ReadError("wolfpack.io.parse", where, "subject " + std::to_string(subject) + " is listed twice");
    out.push_back({subject, Eigen::Vector2d(v[1], v[2]), Eigen::Vector2d(v[3], v[4])});
  });
  return out;
}

WOLFPACK_IO_INLINE MrclamDataset readMrclam(const std::string& dir) {
  MrclamDataset d;
  d.subject_of_barcode = readMrclamBarcodes(dir + "/Barcodes.dat");
  d.landmarks = readMrclamLandmarks(dir + "/Landmark_Groundtruth.dat");
  for (int k = 0; k < 5; ++k) {
    const std::string robot = dir + "/Robot" + std::to_string(k + 1);
    d.robots[static_cast<std::size_t>(k)] = {readMrclamOdometry(robot + "_Odometry.dat"),
                                             readMrclamMeasurements(robot + "_Measurement.dat"),
                                             readMrclamGroundtruth(robot + "_Groundtruth.dat")};
  }
  return d;
}

#endif  // WOLFPACK_IO_DEFINITIONS

}  // namespace wolfpack::io
