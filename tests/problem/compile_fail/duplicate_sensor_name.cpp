// expect: two sensors have the same name
#include "problem/composition_fixtures.hpp"
#include <wolfpack/state/space.hpp>
using namespace wolfpack;
using namespace wolfpack::test::comp;
template struct wolfpack::Composition<Space3d, Sensor<"imu", ImuSensor, ImuProcessor>, Sensor<"imu", GnssSensor, FixProcessor>>;
