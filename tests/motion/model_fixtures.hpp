// tests/motion/model_fixtures.hpp — how the motion tests make each model, its samples and its points.
//
// Fixture<M> for every model template M: model<T>() builds M<T> with fixed non-trivial parameters
// (so the same model exists for double and ceres::Jet), data(rng) a plausible sample, calib() a
// plausible calibration, dt a plausible time step. The generic tests iterate over `AllModels`, a
// list of ModelTag<M>.
#pragma once

#include <wolfpack/motion/models/diffdrive.hpp>
#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/motion/models/odom2d.hpp>
#include <wolfpack/motion/models/odom3d.hpp>
#include <wolfpack/motion/models/reported_covariance.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#include <Eigen/Core>

#include <random>
#include <tuple>

namespace wolfpack::test {

using Rng = std::mt19937;

template <class V>
V uniform(Rng& rng, double lo, double hi) {
  std::uniform_real_distribution<double> d(lo, hi);
  V v;
  for (int i = 0; i < v.size(); ++i) v[i] = typename V::Scalar(d(rng));
  return v;
}

template <template <class> class M>
struct Fixture;

template <>
struct Fixture<motion::Imu> {
  static constexpr const char* kName = "imu";
  static constexpr double dt = 0.005;
  template <class T>
  static motion::ImuParams<T> params() {
    motion::ImuParams<double> p;
    p.acc_noise = 0.08;  // large enough that the Monte Carlo is not dominated by round-off
    p.gyro_noise = 0.004;
    p.acc_drift = 0.001;
    p.gyro_drift = 0.0001;
    p.R_b_s = lie::SO3d::exp(Eigen::Vector3d(0.1, -0.2, 0.3)).rotation();  // exercise the mounting
    return p.cast<T>();
  }
  template <class T>
  static motion::Imu<T> model() {
    return motion::Imu<T>(params<T>());
  }
  static Eigen::Matrix<double, 6, 1> data(Rng& rng) {
    Eigen::Matrix<double, 6, 1> u;
    u << uniform<Eigen::Vector3d>(rng, -2, 2) + Eigen::Vector3d(0, 0, 9.81), uniform<Eigen::Vector3d>(rng, -1, 1);
    return u;
  }
  static Eigen::Matrix<double, 6, 1> calib() { return (Eigen::Matrix<double, 6, 1>() << 0.1, -0.05, 0.2, 0.01, -0.02, 0.015).finished(); }
  /// At rest and level: the sensor reads gravity's reaction through its mounting, plus the biases.
  static Eigen::Matrix<double, 6, 1> standstill() {
    Eigen::Matrix<double, 6, 1> u;
    u << params<double>().R_b_s.transpose() * Eigen::Vector3d(0, 0, 9.81), Eigen::Vector3d::Zero();
    return u + calib();
  }
};

template <>
struct Fixture<motion::Odom2d> {
  static constexpr const char* kName = "odom2d";
  static constexpr double dt = 0.01;
  template <class T>
  static motion::Odom2d<T> model() {
    return motion::Odom2d<T>(motion::OdometryNoise<double>{1e-4, 1e-4, 1e-4, 1e-8, 1e-8}.cast<T>());
  }
  static Eigen::Vector3d data(Rng& rng) { return uniform<Eigen::Vector3d>(rng, -0.05, 0.05); }
  static Eigen::Matrix<double, 0, 1> calib() { return {}; }
  static Eigen::Vector3d standstill() { return Eigen::Vector3d::Zero(); }
};

template <>
struct Fixture<motion::Odom2dTwist> {
  static constexpr const char* kName = "odom2d_twist";
  static constexpr double dt = 0.0143;  // MRCLAM's ~70 Hz
  template <class T>
  static motion::Odom2dTwist<T> model() {
    return motion::Odom2dTwist<T>(motion::TwistNoise<T>{T(0.02), T(0.02)});
  }
  static Eigen::Vector2d data(Rng& rng) {  // the yaw rate drawn first (io/noise.hpp says why the order is spelled out)
    const double w = uniform<Eigen::Vector2d>(rng, -1, 1)(0);
    return Eigen::Vector2d(uniform<Eigen::Vector2d>(rng, 0.1, 1.0)(0), w);
  }
  static Eigen::Matrix<double, 0, 1> calib() { return {}; }
  static Eigen::Vector2d standstill() { return Eigen::Vector2d::Zero(); }
};

template <>
struct Fixture<motion::Odom3d> {
  static constexpr const char* kName = "odom3d";
  static constexpr double dt = 0.01;
  template <class T>
  static motion::Odom3d<T> model() {
    return motion::Odom3d<T>(motion::OdometryNoise<double>{1e-4, 1e-4, 1e-4, 1e-8, 1e-8}.cast<T>());
  }
  static Eigen::Matrix<double, 6, 1> data(Rng& rng) {
    Eigen::Matrix<double, 6, 1> u;
    u << uniform<Eigen::Vector3d>(rng, -0.05, 0.05), uniform<Eigen::Vector3d>(rng, -0.03, 0.03);
    return u;
  }
  static Eigen::Matrix<double, 0, 1> calib() { return {}; }
  static Eigen::Matrix<double, 6, 1> standstill() { return Eigen::Matrix<double, 6, 1>::Zero(); }
};

template <>
struct Fixture<motion::DiffDrive> {
  static constexpr const char* kName = "diffdrive";
  static constexpr double dt = 0.01;
  template <class T>
  static motion::DiffDrive<T> model() {
    return motion::DiffDrive<T>(motion::WheelNoise<T>{T(1e-4), T(1e-8)});
  }
  static Eigen::Vector2d data(Rng& rng) { return uniform<Eigen::Vector2d>(rng, 0.05, 0.3); }
  static Eigen::Vector3d calib() { return Eigen::Vector3d(0.098, 0.102, 0.52); }
  static Eigen::Vector2d standstill() { return Eigen::Vector2d::Zero(); }
};

/// Increments with their own covariance: Base's increments, a random SPD Σ_δ per sample.
template <template <class> class Base, template <class> class M>
struct ReportedFixture {
  static constexpr double dt = Fixture<Base>::dt;
  template <class T>
  static M<T> model() {
    return M<T>();
  }
  static typename M<double>::Data data(Rng& rng) {
    using Cov = typename M<double>::Covariance;
    constexpr int n = Cov::RowsAtCompileTime;
    Cov A;
    for (int c = 0; c < n; ++c) A.col(c) = uniform<Eigen::Matrix<double, n, 1>>(rng, -0.01, 0.01);
    return M<double>::sample(Fixture<Base>::data(rng), A * A.transpose() + Cov::Identity() * 1e-5);
  }
  static Eigen::Matrix<double, 0, 1> calib() { return {}; }
  static typename M<double>::Data standstill() {
    using Cov = typename M<double>::Covariance;
    return M<double>::sample(Fixture<Base>::standstill(), Cov::Identity() * 1e-6);
  }
};
template <>
struct Fixture<motion::Odom2dWithCovariance> : ReportedFixture<motion::Odom2d, motion::Odom2dWithCovariance> {
  static constexpr const char* kName = "odom2d_cov";
};
template <>
struct Fixture<motion::Odom3dWithCovariance> : ReportedFixture<motion::Odom3d, motion::Odom3dWithCovariance> {
  static constexpr const char* kName = "odom3d_cov";
};

/// A model template as a type, for TEMPLATE_LIST_TEST_CASE: its fixture, and pre-integrators of it.
template <template <class> class M>
struct ModelTag {
  template <class T>
  using Model = M<T>;
  using Fx = Fixture<M>;
  template <std::size_t N = 1024, motion::Track Tr = motion::Track::kAll>
  using Pre = motion::Preintegrator<M, double, N, Tr>;
};

using AllModels = std::tuple<ModelTag<motion::Imu>, ModelTag<motion::Odom2d>, ModelTag<motion::Odom2dTwist>,
                             ModelTag<motion::Odom3d>, ModelTag<motion::DiffDrive>>;
// Not in AllModels: Odom2dWithCovariance / Odom3dWithCovariance. Their kinematics are Odom2d's and
// Odom3d's (forwarded), and every generic test on them (autodiff over 9- and 27-row data) cost ~1 min
// of sanitizer compile; preintegrator_test.cpp checks what they add (the one-sample covariance is
// Σ_δ, the fused step equals the generic one, a bad Σ is refused, a split shares Σ by time).

/// The scalar of a generic lambda's argument (double, or a ceres::Jet in autodiff checks).
template <class X>
using ScalarOfArg = typename std::decay_t<X>::Scalar;

}  // namespace wolfpack::test
