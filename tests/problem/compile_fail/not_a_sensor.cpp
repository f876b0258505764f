// expect: a part is not a Sensor
#include "problem/composition_fixtures.hpp"
#include <wolfpack/state/space.hpp>
using namespace wolfpack;
using namespace wolfpack::test::comp;
template struct wolfpack::Composition<Space3d, ImuSensor>;
