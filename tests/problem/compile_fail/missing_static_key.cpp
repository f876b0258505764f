// expect: does not list Key in its StaticKeys
#include "problem/composition_fixtures.hpp"
#include <wolfpack/state/space.hpp>
using namespace wolfpack;
using namespace wolfpack::test::comp;
// The fix factor needs the antenna lever arm (ExtrinsicP), which the IMU sensor policy lacks.
template struct wolfpack::Composition<Space3d, Sensor<"gnss", ImuSensor, FixProcessor>>;
