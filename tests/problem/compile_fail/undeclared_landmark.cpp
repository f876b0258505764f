// expect: does not list Landmark in its Landmarks
#include "problem/composition_fixtures.hpp"
#include <wolfpack/state/space.hpp>
using namespace wolfpack;
using namespace wolfpack::test::comp;
struct ForgetfulProcessor {
  using FrameKeys = meta::TypeList<key::P, key::O>;
  using Factors = meta::TypeList<RangeBearingFactor>;
  using Landmarks = meta::TypeList<>;
};
template struct wolfpack::Composition<Space2d, Sensor<"lidar", GnssSensor, ForgetfulProcessor>>;
