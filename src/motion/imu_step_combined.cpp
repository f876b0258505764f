// Imu<double>::stepCombined, the combined form's per-sample update, alone in its TU (README.md: why).
#include <wolfpack/motion/models/imu.hpp>

namespace wolfpack::motion {
template void detail::ImuD::stepCombined(detail::ImuD::Delta&, detail::ImuDTypes::DeltaCov&,
                                         detail::ImuDTypes::CalibJac&, detail::ImuDTypes::CalibJac&,
                                         detail::ImuDTypes::CalibCov&, const detail::ImuD::Data&,
                                         const detail::ImuD::Calib&, double) const;
}  // namespace wolfpack::motion
