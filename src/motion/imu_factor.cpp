// MotionFactor<Imu<double>>: the IMU factor's whitening and residual with its Jacobians.
#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/motion/motion_factor.hpp>

namespace wolfpack::motion {
template class MotionFactor<Imu<double>>;
}  // namespace wolfpack::motion
