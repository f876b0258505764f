// expect: no sensor has this name
#include "problem/composition_fixtures.hpp"
#include <wolfpack/state/space.hpp>
using namespace wolfpack;
using namespace wolfpack::test::comp;
using C = wolfpack::Composition<Space3d, Sensor<"imu", ImuSensor, ImuProcessor>>;
constexpr auto i = C::kSensorIndex<"gps">;
