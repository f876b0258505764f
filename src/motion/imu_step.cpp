// Imu<double>::step, the plain per-sample update, alone in its TU (README.md: why).
#include <wolfpack/motion/models/imu.hpp>

namespace wolfpack::motion {
template void Imu<double>::step(Delta&, T_::DeltaCov*, T_::CalibJac*, const Data&, const Calib&, double) const;
}  // namespace wolfpack::motion
