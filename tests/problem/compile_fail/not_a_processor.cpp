// expect: lists a processor without `using FrameKeys`
#include "problem/composition_fixtures.hpp"
#include <wolfpack/state/space.hpp>
using namespace wolfpack;
using namespace wolfpack::test::comp;
struct NotAProcessor {};
template struct wolfpack::Composition<Space3d, Sensor<"imu", ImuSensor, NotAProcessor>>;
