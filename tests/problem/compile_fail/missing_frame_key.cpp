// expect: its processor does not list Key in its FrameKeys
#include "problem/composition_fixtures.hpp"
#include <wolfpack/state/space.hpp>
using namespace wolfpack;
using namespace wolfpack::test::comp;
struct ImuWithoutV {  // its factor needs V, which it forgot to declare
  using FrameKeys = meta::TypeList<key::P, key::O>;
  using Factors = meta::TypeList<ImuFactor>;
  using Landmarks = meta::TypeList<>;
};
template struct wolfpack::Composition<Space3d, Sensor<"imu", ImuSensor, ImuWithoutV>>;
