// wolfpack::motion is a compiled library: linking it declares the IMU's double code extern, so this
// TU's integrate/residual calls must resolve in the installed archive.
#ifndef WOLFPACK_MOTION_PRECOMPILED
#error "linking wolfpack::motion must define WOLFPACK_MOTION_PRECOMPILED (its INTERFACE_COMPILE_DEFINITIONS)"
#endif
#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#include <cmath>

// At rest (the accelerometer reads −g) for 1 s: the motion factor is zero between two equal states.
bool motionLibraryWorks() {
  using namespace wolfpack;
  motion::Preintegrator<motion::Imu, double> pre{motion::Imu<double>()};
  pre.reset(TimeStamp::fromSeconds(0));
  Eigen::Matrix<double, 6, 1> u;
  u << 0, 0, 9.81, 0, 0, 0;
  for (int k = 1; k <= 200; ++k)
    if (pre.integrate(TimeStamp::fromSeconds(0.005 * k), u) != motion::Status::kOk) return false;
  const motion::NavState<double> x = motion::NavState<double>::identity();
  const motion::MotionFactor<motion::Imu<double>> f(pre.model(), pre.result());
  const Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  return f.valid() && f.residual(x, pre.state(x), b, b).norm() < 1e-9 && pre.state(x).p().norm() < 1e-9;
}
