// Imu<double>::step, the plain per-sample update, alone in its TU (README.md: why).
#include <wolfpack/motion/models/imu.hpp>

namespace wolfpack::motion {
template void detail::ImuD::step(detail::ImuD::Delta&, detail::ImuDTypes::DeltaCov*, detail::ImuDTypes::CalibJac*,
                                 const detail::ImuD::Data&, const detail::ImuD::Calib&, double) const;
}  // namespace wolfpack::motion
