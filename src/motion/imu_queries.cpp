// Imu<double>'s ⊞, ⊟ with its Jacobian products, and the fused frame's conversion: what a state query,
// a buffer's result and the tree's factors call.
#include <wolfpack/motion/models/imu.hpp>

namespace wolfpack::motion {
template Imu<double>::State Imu<double>::plus(const State&, const Delta&, double, T_::J_state_state*,
                                              T_::J_state_delta*) const;
template Imu<double>::Delta Imu<double>::between(const State&, const State&, double, T_::J_delta_state*,
                                                 T_::J_delta_state*) const;
template void Imu<double>::betweenJacobiansTimes(const State&, const State&, double, const Delta&,
                                                 const T_::J_delta_delta&, T_::J_delta_state*,
                                                 T_::J_delta_state*) const;
template void Imu<double>::fusedToRight(const Delta&, T_::DeltaCov*, T_::CalibJac*) const;
}  // namespace wolfpack::motion
