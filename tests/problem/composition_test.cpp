// Composition<Space, Parts...>: what a Problem derives from its parts at compile time. The refusals
// are tested by the compile-fail cases in compile_fail/ (each must fail with its message).
#include "problem/composition_fixtures.hpp"

#include <wolfpack/state/space.hpp>

#include <catch2/catch.hpp>

using namespace wolfpack;
using namespace wolfpack::test::comp;

namespace {
using C = Composition<Space3d, Sensor<"imu", ImuSensor, ImuProcessor>, Sensor<"gnss", GnssSensor, FixProcessor>,
                      Sensor<"lidar", GnssSensor, RangeBearingProcessor, FixProcessor>>;

// A frame carries the union of the processors' keys, in first-declared order.
static_assert(std::is_same_v<C::FrameKeys, meta::TypeList<key::P, key::V, key::O>>);
// Factor and landmark kinds: each once, although FixProcessor serves two sensors.
static_assert(std::is_same_v<C::FactorKinds, meta::TypeList<ImuFactor, FixFactor, RangeBearingFactor>>);
static_assert(std::is_same_v<C::LandmarkKinds, meta::TypeList<PointLandmark>>);
static_assert(meta::Size<C::Processors> == 4);
// Dispatch by name resolves to an index at compile time.
static_assert(C::kSensorIndex<"imu"> == 0 && C::kSensorIndex<"gnss"> == 1 && C::kSensorIndex<"lidar"> == 2);

// A problem without an IMU has no V on its frames.
using C2 = Composition<Space2d, Sensor<"lidar", GnssSensor, RangeBearingProcessor>>;
static_assert(std::is_same_v<C2::FrameKeys, meta::TypeList<key::P, key::O>>);
}  // namespace

TEST_CASE("problem: composition derives frame keys, factor and landmark kinds, sensor indices", "[problem]") {
  // Everything above is checked at compile time; here the same facts at run time, for the report.
  CHECK(meta::Size<C::FrameKeys> == 3);
  CHECK(meta::Size<C::FactorKinds> == 3);
  CHECK(C::kSensorIndex<"lidar"> == 2);
  CHECK(meta::Size<C2::FrameKeys> == 2);
}
