// plugins/range_bearing/tests/range_bearing_fixtures.hpp — scenes for the range-bearing tests: a frame,
// a sensor mounting and a landmark, and the measurement computed independently of the factor (plain
// rotation matrices and std::atan2).
#pragma once

#include <wolfpack/io/noise.hpp>
#include <wolfpack/lie/rn.hpp>
#include <wolfpack/lie/so2.hpp>

#include <Eigen/Core>

#include <cmath>
#include <random>

namespace wolfpack::test::range_bearing {

struct Scene {
  lie::R2d p;   // p_w_b
  lie::SO2d o;  // R_w_b
  lie::R2d ps;  // p_b_s
  lie::SO2d os; // R_b_s
  lie::R2d l;   // p_w_l
};

inline Eigen::Matrix2d rot(double a) {
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R;
}

/// The landmark in the sensor frame, R_sᵀ (Rᵀ (l − p) − p_s), with explicit matrices.
inline Eigen::Vector2d landmarkInSensor(const Scene& s) {
  return rot(s.os.angle()).transpose() *
         (rot(s.o.angle()).transpose() * (s.l.coeffs() - s.p.coeffs()) - s.ps.coeffs());
}

/// (range, bearing) of the landmark, the reference model.
inline Eigen::Vector2d measure(const Scene& s) {
  const Eigen::Vector2d l_s = landmarkInSensor(s);
  return Eigen::Vector2d(l_s.norm(), std::atan2(l_s.y(), l_s.x()));
}

/// A random frame and mounting, and a landmark at range [1, 6] m from the sensor in any direction.
inline Scene randomScene(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), angle(-3.1, 3.1), range(1.0, 6.0);
  Scene s{lie::R2d(3 * wolfpack::io::drawVector<2>(u, rng)), lie::SO2d(angle(rng)), lie::R2d(0.5 * wolfpack::io::drawVector<2>(u, rng)),
          lie::SO2d(angle(rng)), lie::R2d()};
  const double bearing = angle(rng), r = range(rng);
  const Eigen::Vector2d l_s = r * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
  s.l = lie::R2d(Eigen::Vector2d(s.p.coeffs() + rot(s.o.angle()) * (s.ps.coeffs() + rot(s.os.angle()) * l_s)));
  return s;
}

}  // namespace wolfpack::test::range_bearing
