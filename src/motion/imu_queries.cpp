// Imu<double>'s ⊞, ⊟ with its Jacobian products, and the fused frame's conversion: what a state query,
// a buffer's result and the tree's factors call.
#include <wolfpack/motion/models/imu.hpp>

namespace wolfpack::motion {
template detail::ImuD::State detail::ImuD::plus(const detail::ImuD::State&, const detail::ImuD::Delta&, double,
                                                detail::ImuDTypes::J_state_state*,
                                                detail::ImuDTypes::J_state_delta*) const;
template detail::ImuD::Delta detail::ImuD::between(const detail::ImuD::State&, const detail::ImuD::State&, double,
                                                   detail::ImuDTypes::J_delta_state*,
                                                   detail::ImuDTypes::J_delta_state*) const;
template void detail::ImuD::betweenJacobiansTimes(const detail::ImuD::State&, const detail::ImuD::State&, double,
                                                  const detail::ImuD::Delta&, const detail::ImuDTypes::J_delta_delta&,
                                                  detail::ImuDTypes::J_delta_state*,
                                                  detail::ImuDTypes::J_delta_state*) const;
template void detail::ImuD::fusedToRight(const detail::ImuD::Delta&, detail::ImuDTypes::DeltaCov*,
                                         detail::ImuDTypes::CalibJac*) const;
}  // namespace wolfpack::motion
