// expect: does not list Key in its DynamicKeys
#include "problem/composition_fixtures.hpp"
#include <wolfpack/state/space.hpp>
using namespace wolfpack;
using namespace wolfpack::test::comp;
// The IMU factor needs a per-capture bias; a GNSS sensor policy has none.
template struct wolfpack::Composition<Space3d, Sensor<"imu", GnssSensor, ImuProcessor>>;
