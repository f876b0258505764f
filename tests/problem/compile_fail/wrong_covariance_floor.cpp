// expect: covarianceFloor must be `DeltaCov covarianceFloor(S dt) const`
#include <wolfpack/motion/models/odom2d.hpp>
#include <wolfpack/motion/preintegrator.hpp>
using namespace wolfpack;
// A floor with a second parameter: HasCovarianceFloor would not see it and a
// standstill would silently cut the chain again.
template <class S>
struct AlmostFloored : motion::Odom2dTwist<S> {
  using motion::Odom2dTwist<S>::Odom2dTwist;
  typename motion::ModelTypes<motion::Odom2dTwist<S>>::DeltaCov covarianceFloor(S T, int) const {
    return motion::ModelTypes<motion::Odom2dTwist<S>>::DeltaCov::Identity() * T;
  }
};
motion::Preintegrator<AlmostFloored, double, 8> pre;
