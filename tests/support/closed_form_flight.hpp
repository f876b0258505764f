// tests/support/closed_form_flight.hpp — a closed-form 3D flight for IMU tests and benchmarks: exact
// position, velocity, orientation and the IMU readings they imply (with constant biases), so that an
// estimator's error is measured against the truth and not against another integration.
//   R(t) = Rz(ψ) Rx(φ), ψ = 0.6 sin 1.3t + 0.4t, φ = 0.3 sin 2.1t;  p(t) = (3 sin 0.5t, 2(1 − cos 0.7t), 0.5 sin 0.9t)
// Used by tests/solver/tiny_window_test.cpp and benchmarks/tiny_window_bench.cpp.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace wolfpack::test::flight {

using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;
inline M3 rotX(double a) { return Eigen::AngleAxisd(a, V3::UnitX()).toRotationMatrix(); }
inline M3 rotZ(double a) { return Eigen::AngleAxisd(a, V3::UnitZ()).toRotationMatrix(); }
inline double psi(double t) { return 0.6 * std::sin(1.3 * t) + 0.4 * t; }
inline double phi(double t) { return 0.3 * std::sin(2.1 * t); }
inline M3 rotation(double t) { return rotZ(psi(t)) * rotX(phi(t)); }
inline V3 position(double t) { return V3(3 * std::sin(0.5 * t), 2 * (1 - std::cos(0.7 * t)), 0.5 * std::sin(0.9 * t)); }
inline V3 velocity(double t) { return V3(1.5 * std::cos(0.5 * t), 1.4 * std::sin(0.7 * t), 0.45 * std::cos(0.9 * t)); }
inline V3 acceleration(double t) {
  return V3(-0.75 * std::sin(0.5 * t), 0.98 * std::cos(0.7 * t), -0.405 * std::sin(0.9 * t));
}
inline V3 bodyRate(double t) {
  const double psi_dot = 0.78 * std::cos(1.3 * t) + 0.4, phi_dot = 0.63 * std::cos(2.1 * t);
  return rotX(phi(t)).transpose() * V3(0, 0, psi_dot) + V3(phi_dot, 0, 0);
}
inline const V3 kGravity(0, 0, -9.81), kBa(0.05, -0.03, 0.04), kBg(0.004, -0.003, 0.005), kLever(0.1, -0.05, 0.08);

/// The IMU reading (specific force, body rate, plus the biases) at t, in scalar S.
template <class S>
Eigen::Matrix<S, 6, 1> imuAt(double t) {
  Eigen::Matrix<S, 6, 1> u;
  u << (rotation(t).transpose() * (acceleration(t) - kGravity) + kBa).cast<S>(), (bodyRate(t) + kBg).cast<S>();
  return u;
}

}  // namespace wolfpack::test::flight
