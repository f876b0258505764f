// compile_time_bench: the motion core — the IMU pre-integrator with covariance and bias Jacobian, a
// state query and the motion factor's residual with its Jacobians — as a desktop user compiles it,
// linking wolfpack::motion (the IMU's code compiled there); header-only: motion_core_header_only.cpp.
#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#include <Eigen/Core>

using namespace wolfpack;

double integrate(const Eigen::Matrix<double, 6, 1>* samples, int n) {
  motion::Preintegrator<motion::Imu, double> pre(motion::Imu<double>(motion::ImuParams<double>{}));
  pre.reset(TimeStamp::fromSeconds(0), Eigen::Matrix<double, 6, 1>::Zero());
  for (int k = 0; k < n; ++k)
    if (pre.integrate(TimeStamp::fromSeconds(0.005 * (k + 1)), samples[k]) != motion::Status::kOk) return -1;
  const motion::NavState<double> x0 = motion::NavState<double>::identity();
  const motion::NavState<double> x1 = pre.state(x0);
  const motion::MotionFactor<motion::Imu<double>> factor(pre.model(), pre.result());
  using F = motion::MotionFactor<motion::Imu<double>>;
  F::J_res_state J_i, J_j;
  F::J_res_calib J_ci, J_cj;
  const Eigen::Matrix<double, 6, 1> c = Eigen::Matrix<double, 6, 1>::Zero();
  return factor.residual(x0, x1, c, c, &J_i, &J_j, &J_ci, &J_cj).norm() + J_i.norm();
}
