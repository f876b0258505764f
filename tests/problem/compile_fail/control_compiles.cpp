// expect-success: the harness itself compiles a correct composition (so a failure above is the check's)
#include "problem/composition_fixtures.hpp"
#include <wolfpack/state/space.hpp>
using namespace wolfpack;
using namespace wolfpack::test::comp;
template struct wolfpack::Composition<Space3d, Sensor<"imu", ImuSensor, ImuProcessor>, Sensor<"gnss", GnssSensor, FixProcessor>>;
