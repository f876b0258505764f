// Imu<double>::stepCombined, the combined form's per-sample update, alone in its TU (README.md: why).
#include <wolfpack/motion/models/imu.hpp>

namespace wolfpack::motion {
template void Imu<double>::stepCombined(Delta&, T_::DeltaCov&, T_::CalibJac&, T_::CalibJac&, T_::CalibCov&, const Data&,
                                        const Calib&, double) const;
}  // namespace wolfpack::motion
