// Odom2d<double>: its step through the generic pipeline and its factor (hello_wolfpack's and every
// 2D odometry Problem's motion), compiled once.
#include <wolfpack/motion/models/odom2d.hpp>
#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>

namespace wolfpack::motion {
template void referenceStep<Odom2d<double>>(const Odom2d<double>&, Odom2d<double>::Delta&,
                                            ModelTypes<Odom2d<double>>::DeltaCov*, ModelTypes<Odom2d<double>>::CalibJac*,
                                            const Odom2d<double>::Data&, const Odom2d<double>::Calib&, double,
                                            ModelTypes<Odom2d<double>>::CalibJac*, ModelTypes<Odom2d<double>>::CalibCov*);
template class MotionFactor<Odom2d<double>>;
}  // namespace wolfpack::motion
