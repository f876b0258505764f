// MotionFactor<ImuCombined<double>>: the combined IMU factor (15×15 whitening) and its Jacobians.
#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/motion/motion_factor.hpp>

namespace wolfpack::motion {
template class MotionFactor<ImuCombined<double>>;
}  // namespace wolfpack::motion
