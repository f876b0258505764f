// wolfpack/io/euroc.hpp — readers for the EuRoC MAV dataset (Burri et al., IJRR 2016).
//
// What: readEurocImu() reads `mav0/imu0/data.csv` (ns, gyro xyz [rad/s], acc xyz [m/s²]);
// readEurocGroundTruth() the full-state ground truth (ns, p, q wxyz, v, gyro bias, acc bias — the
// `groundtruth_*_fullstate_*.csv` and `state_groundtruth_estimate0/data.csv` layout, IMU frame);
// readEurocImuSensor() the noise figures and T_BS of `mav0/imu0/sensor.yaml`. interpolate() gives
// the ground truth at any time inside it (positions, velocities and biases linearly, rotations by
// slerp).
//
// Minimal use:
//   auto imu = io::readEurocImu(dir + "/mav0/imu0/data.csv");
//   auto gt = io::readEurocGroundTruth(dir + "/groundtruth_V1_01_easy_fullstate_20hz.csv");
//   io::EurocState x = io::interpolate(gt, imu[100].t);
//
// Errors: a file that cannot be opened, a malformed line (wrong number of fields, a field that is not
// a number, NaN/Inf), or stamps that do not increase strictly raise io::ReadError whose message names
// the file and the line: `[wolfpack.io.parse] data.csv:12: expected 7 comma-separated numbers, got 6`.
// No line is silently skipped; lines starting with '#' (the header) and empty lines are comments.
//
// WARNING
//  * The IMU file lists the gyroscope first; wolfpack's IMU data is (acc, gyro).
//  * The full-rate TUM ground truth of EuRoC is the Vicon marker's pose, not the IMU's (see
//    shared/data/README.md): use the full-state file for frame-exact comparisons.
#pragma once

#include <wolfpack/io/detail/io_inline.hpp>
#include <wolfpack/io/detail/text_lines.hpp>
#include <wolfpack/io/error.hpp>
#include <wolfpack/lie/so3.hpp>
#include <wolfpack/state/time_stamp.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace wolfpack::io {

struct EurocImuSample {
  TimeStamp t;
  Eigen::Vector3d gyro;  // [rad/s], sensor frame
  Eigen::Vector3d acc;   // [m/s²], sensor frame
};

struct EurocState {
  TimeStamp t;
  Eigen::Vector3d p;     // IMU position in the world [m]
  Eigen::Quaterniond q;  // IMU orientation in the world
  Eigen::Vector3d v;     // IMU velocity in the world [m/s]
  Eigen::Vector3d b_g;   // gyroscope bias [rad/s]
  Eigen::Vector3d b_a;   // accelerometer bias [m/s²]
};

struct EurocImuSensor {
  Eigen::Matrix4d T_B_S = Eigen::Matrix4d::Identity();
  double rate_hz = 0;
  double gyro_noise = 0;  // gyroscope_noise_density [rad/s/√Hz]
  double gyro_drift = 0;  // gyroscope_random_walk [rad/s²/√Hz]
  double acc_noise = 0;   // accelerometer_noise_density [m/s²/√Hz]
  double acc_drift = 0;   // accelerometer_random_walk [m/s³/√Hz]
};

/// The IMU's `data.csv`: `t_ns, gyro (3), acc (3)`, time stamps strictly increasing.
WOLFPACK_IO_INLINE std::vector<EurocImuSample> readEurocImu(const std::string& path);
/// The full-state ground truth (`state_groundtruth_estimate0/data.csv`): t, p, q (w first), v, b_g, b_a.
WOLFPACK_IO_INLINE std::vector<EurocState> readEurocGroundTruth(const std::string& path);
/// The IMU's `sensor.yaml`: T_BS (4×4, row-major `data: [...]`), rate and the four noise figures.
WOLFPACK_IO_INLINE EurocImuSensor readEurocImuSensor(const std::string& path);

/// The ground truth at t (linear in p, v, biases; slerp in q). t must lie inside [front, back].
inline EurocState interpolate(const std::vector<EurocState>& gt, TimeStamp t) {
  if (gt.empty() || t < gt.front().t || t > gt.back().t)
    throw std::out_of_range("wolfpack::io::interpolate: time outside the ground truth");
  auto hi = std::lower_bound(gt.begin(), gt.end(), t, [](const EurocState& s, TimeStamp x) { return s.t < x; });
  if (hi->t == t) return *hi;
  const EurocState& a = *(hi - 1);
  const EurocState& b = *hi;
  const double f = (t - a.t).seconds() / (b.t - a.t).seconds();
  return EurocState{t,
                    a.p + f * (b.p - a.p),
                    a.q.slerp(f, b.q),
                    a.v + f * (b.v - a.v),
                    a.b_g + f * (b.b_g - a.b_g),
                    a.b_a + f * (b.b_a - a.b_a)};
}

#if WOLFPACK_IO_DEFINITIONS  // io/detail/io_inline.hpp

WOLFPACK_IO_INLINE std::vector<EurocImuSample> readEurocImu(const std::string& path) {
  return detail::readRows<7, EurocImuSample>(path, detail::Separator::kComma, detail::kNanoseconds,
                                             [](TimeStamp t, const double (&v)[6], const std::string&) {
    return EurocImuSample{t, Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector3d(v[3], v[4], v[5])};
  });
}

WOLFPACK_IO_INLINE std::vector<EurocState> readEurocGroundTruth(const std::string& path) {
  return detail::readRows<17, EurocState>(path, detail::Separator::kComma, detail::kNanoseconds,
                                          [](TimeStamp t, const double (&v)[16], const std::string&) {
    return EurocState{t,
                      Eigen::Vector3d(v[0], v[1], v[2]),
                      Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized(),
                      Eigen::Vector3d(v[7], v[8], v[9]),
                      Eigen::Vector3d(v[10], v[11], v[12]),
                      Eigen::Vector3d(v[13], v[14], v[15])};
  });
}

WOLFPACK_IO_INLINE EurocImuSensor readEurocImuSensor(const std::string& path) {
  std::ifstream in = detail::openOrThrow(path);
  const std::string name = detail::baseName(path);
  std::string text = "\n", line;  // a leading newline: every key, the first one too, follows a '\n'
  std::vector<int> line_of(1, 1);   // line number of every character, for messages
  for (int number = 1; std::getline(in, line); ++number) {
    const auto hash = line.find('#');
    if (hash != std::string::npos && line.rfind("%YAML", 0) != 0) line.erase(hash);
    text += line + "\n";
    line_of.resize(text.size(), number);
  }
  auto scalar = [&](const std::string& key) {
    const auto at = text.find("\n" + key + ":");
    if (at == std::string::npos) throw ReadError("wolfpack.io.parse", name, "missing key \"" + key + "\"");
    const auto begin = at + key.size() + 2;
    const auto end = text.find('\n', begin);
    const std::string value = text.substr(begin, end - begin);
    char* stop = nullptr;
    const double v = std::strtod(value.c_str(), &stop);
    if (stop == value.c_str() || !std::isfinite(v) || value.find_first_not_of(" \t\r", stop - value.c_str()) != std::string::npos)
      throw ReadError("wolfpack.io.parse", name + ":" + std::to_string(line_of[at + 1]),
                      "\"" + key + "\" is not a number: \"" + value + "\"");
    return v;
  };
  // The same rules as the JSON path (problem_json.hpp): a zero noise figure made every IMU factor
  // singular, so each one was dropped and the run ended with exit 0.
  auto positive = [&](const std::string& key) {
    const double v = scalar(key);
    if (!(v > 0)) {
      char shown[32];
      std::snprintf(shown, sizeof shown, "%g", v);
      throw ReadError("wolfpack.io.range", name + ":" + std::to_string(line_of[text.find("\n" + key + ":") + 1]),
                      "\"" + key + "\" must be > 0, got " + shown);
    }
    return v;
  };
  EurocImuSensor s;
  s.rate_hz = positive("rate_hz");
  s.gyro_noise = positive("gyroscope_noise_density");
  s.gyro_drift = positive("gyroscope_random_walk");
  s.acc_noise = positive("accelerometer_noise_density");
  s.acc_drift = positive("accelerometer_random_walk");
  const auto tbs = text.find("\nT_BS:");
  const auto data = tbs == std::string::npos ? tbs : text.find("data:", tbs);
  const auto open = data == std::string::npos ? data : text.find('[', data);
  const auto close = open == std::string::npos ? open : text.find(']', open);
  if (close == std::string::npos) throw ReadError("wolfpack.io.parse", name, "missing T_BS data: [16 numbers]");
  std::string numbers = text.substr(open + 1, close - open - 1);
  std::replace(numbers.begin(), numbers.end(), ',', ' ');
  const char* p = numbers.c_str();
  int n = 0;
  bool finite = true;
  for (char* stop = nullptr;; p = stop) {
    const double v = std::strtod(p, &stop);
    if (stop == p) break;
    finite = finite && std::isfinite(v);  // strtod reads nan, inf and 1e400 (= inf) as numbers
    if (n < 16) s.T_B_S(n / 4, n % 4) = v;
    ++n;
  }
  const std::string where = name + ":" + std::to_string(line_of[open]);
  if (n != 16 || std::string_view(p).find_first_not_of(" \t\r\n") != std::string_view::npos)
    throw ReadError("wolfpack.io.parse", where, "T_BS data must hold 16 numbers, got " + std::to_string(n));
  if (!finite) throw ReadError("wolfpack.io.parse", where, "T_BS data must be finite numbers (nan, inf or out of range)");
  // A rigid transform, as the JSON path requires of R_b_s: anything else was integrated as given.
  const Eigen::Matrix3d R = s.T_B_S.topLeftCorner<3, 3>();
  if (!lie::isRotationMatrix(R) || s.T_B_S.row(3) != Eigen::RowVector4d(0, 0, 0, 1))
    throw ReadError("wolfpack.io.range", where,
                    std::string("T_BS must be a rigid transform (rotation ") + lie::kRotationMatrixRule +
                        "; last row 0 0 0 1)");
  return s;
}

#endif  // WOLFPACK_IO_DEFINITIONS

}  // namespace wolfpack::io
