// wolfpack/io/victoria_park.hpp — the Victoria Park dataset as GTSAM ships it: a car's odometry
// between consecutive poses and laser-extracted tree landmarks seen from them, association given.
//
// What: readVictoriaPark(path) reads `ODOMETRY i j dx dy dθ` + the 6 upper-triangular entries of
// the increment's covariance (c11 c12 c13 c22 c23 c33: x, y, θ of pose j in pose i) and
// `LANDMARK i l x y` + 3 (c11 c12 c22: the landmark's position in pose i's frame, its covariance),
// in file order.
//
// Minimal use:
//   const io::VictoriaPark vp = io::readVictoriaPark(path);   // ../shared/data/victoria_park/victoria_park.txt
//   for (const io::VpOdometry& o : vp.odometry) use(o.from, o.to, o.delta, o.covariance);
//
// Invariants: '#' and empty lines are comments; every other line is one of the two records with
// exactly its field count of finite numbers, or io::ReadError names the file and the line.
// Poses and landmarks share one id space (GTSAM's convention: "ODOMETRY 4 6" skips landmark 5):
// the odometry is one chain from pose 0, each record starting where the last ended, to a larger id;
// a sighting follows the odometry of the pose it is made from; covariances are symmetric positive
// definite. VictoriaPark::poses lists the pose ids along the chain.
//
// WARNING: the file has no time stamps; a consumer gives the poses its own (the example: 0.1 s apart).
#pragma once

#include <wolfpack/io/detail/io_inline.hpp>
#include <wolfpack/io/detail/text_lines.hpp>
#include <wolfpack/io/error.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cmath>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace wolfpack::io {

struct VpOdometry {
  int from = 0, to = 0;
  Eigen::Vector3d delta = Eigen::Vector3d::Zero();             // (x, y, θ) of pose `to` in pose `from`
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  int line = 0;
};
struct VpSighting {
  int pose = 0, landmark = 0;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();                 // in the pose's frame [m]
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  int line = 0;
};
struct VictoriaPark {
  std::vector<int> poses;  // pose ids along the chain: poses[k + 1] = odometry[k].to
  std::vector<VpOdometry> odometry;
  std::vector<VpSighting> sightings;
};

/// The dataset in `path` (the records and invariants above).
WOLFPACK_IO_INLINE VictoriaPark readVictoriaPark(const std::string& path);

#if WOLFPACK_IO_DEFINITIONS  // io/detail/io_inline.hpp

WOLFPACK_IO_INLINE VictoriaPark readVictoriaPark(const std::string& path) {
  std::ifstream in = detail::openOrThrow(path);
  const std::string name = detail::baseName(path);
  VictoriaPark vp;
  std::string line;
  auto integer = [](double v, int field, const std::string& where) {
    if (!(v >= 0 && v <= 2e9) || v != std::floor(v))  // range first: a cast of 1e300 to int is undefined
      throw ReadError("wolfpack.io.parse", where, "field " + std::to_string(field) + " is not an index (an integer >= 0)");
    return static_cast<int>(v);
  };
  for (int number = 1; std::getline(in, line); ++number) {
    if (detail::isComment(line)) continue;
    const std::string where = name + ":" + std::to_string(number);
    std::string tag;
    std::vector<double> v;
    detail::forEachField(line, detail::Separator::kWhitespace, [&](int k, std::string_view tok) {
      if (k == 0) {
        tag = tok;
        return;
      }
      double x = 0;
      if (!detail::parseFinite(tok, x))
        throw ReadError("wolfpack.io.parse", where, "field " + std::to_string(k + 1) + " is not a finite number: \"" + std::string(tok) + "\"");
      v.push_back(x);
    });
    const bool odometry = tag == "ODOMETRY";
    if (!odometry && tag != "LANDMARK")
      throw ReadError("wolfpack.io.parse", where, "unknown record \"" + tag + "\" (known: ODOMETRY, LANDMARK)");
    const std::size_t expected = odometry ? 11 : 7;
    if (v.size() != expected)
      throw ReadError("wolfpack.io.parse", where,
                      tag + ": expected " + std::to_string(expected) + " numbers after the tag, got " + std::to_string(v.size()));
    if (odometry) {
      VpOdometry o;
      o.from = integer(v[0], 2, where);
      o.to = integer(v[1], 3, where);
      const int expect_from = vp.odometry.empty() ? 0 : vp.odometry.back().to;
      if (o.from != expect_from || o.to <= o.from)
        throw ReadError("wolfpack.io.parse", where,
                        "odometry " + std::to_string(o.from) + " -> " + std::to_string(o.to) + ": expected " +
                            std::to_string(expect_from) + " -> a larger id (one chain along the poses)");
      if (vp.poses.empty()) vp.poses.push_back(o.from);
      vp.poses.push_back(o.to);
      o.delta = Eigen::Vector3d(v[2], v[3], v[4]);
      o.covariance << v[5], v[6], v[7], v[6], v[8], v[9], v[7], v[9], v[10];
      if (Eigen::LLT<Eigen::Matrix3d>(o.covariance).info() != Eigen::Success)
        throw ReadError("wolfpack.io.range", where, "the covariance is not positive definite");
      o.line = number;
      vp.odometry.push_back(o);
    } else {
      VpSighting s;
      s.pose = integer(v[0], 2, where);
      s.landmark = integer(v[1], 3, where);
      const int reached = vp.odometry.empty() ? 0 : vp.odometry.back().to;
      if (s.pose != reached)
        throw ReadError("wolfpack.io.parse", where,
                        "a sighting from pose " + std::to_string(s.pose) + " where the odometry is at pose " + std::to_string(reached) +
                            " (a sighting follows its pose's odometry)");
      s.p = Eigen::Vector2d(v[2], v[3]);
      s.covariance << v[4], v[5], v[5], v[6];
      if (Eigen::LLT<Eigen::Matrix2d>(s.covariance).info() != Eigen::Success)
        throw ReadError("wolfpack.io.range", where, "the covariance is not positive definite");
      s.line = number;
      vp.sightings.push_back(s);
    }
  }
  if (in.bad()) throw ReadError("wolfpack.io.file", path, "read error");
  return vp;
}

#endif  // WOLFPACK_IO_DEFINITIONS

}  // namespace wolfpack::io
