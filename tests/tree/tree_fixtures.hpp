// tests/tree/tree_fixtures.hpp — a small 2D composition that exercises every kind of place
// (frame, capture, sensor and landmark blocks) without any solver: the tree tests' world.
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/problem/composition.hpp>
#include <wolfpack/state/space.hpp>
#include <wolfpack/tree/tree.hpp>

namespace wolfpack::test::treefx {

struct Point {
  using Keys = meta::TypeList<key::P>;
  static constexpr meta::FixedString kName{"Point"};
  int id = 0;
};
// Between two frames (odometry-like).
struct Between : FactorOn<Space2d, 3, FrameBlock<key::P, 0>, FrameBlock<key::O, 0>, FrameBlock<key::P, 1>, FrameBlock<key::O, 1>> {
  static constexpr meta::FixedString kName{"Between"};
};
// Frame → landmark through a sensor's static extrinsics.
struct Observation : FactorOn<Space2d, 2, FrameBlock<key::P>, FrameBlock<key::O>, SensorBlock<key::ExtrinsicP>, LandmarkBlock<Point, key::P>> {
  static constexpr meta::FixedString kName{"Observation"};
};
// Two frames and the dynamic parameter of the capture at each (drift-like).
struct Drift : FactorOn<Space2d, 4, FrameBlock<key::P, 0>, CaptureBlock<key::Intrinsics<2>, 0>, FrameBlock<key::P, 1>,
                        CaptureBlock<key::Intrinsics<2>, 1>> {
  static constexpr meta::FixedString kName{"Drift"};
};

struct OdomSensor {
  using StaticKeys = meta::TypeList<>;
  using DynamicKeys = meta::TypeList<>;
};
struct OdomProc {
  using FrameKeys = meta::TypeList<key::P, key::O>;
  using Factors = meta::TypeList<Between>;
  using Landmarks = meta::TypeList<>;
};
struct RbSensor {
  using StaticKeys = meta::TypeList<key::ExtrinsicP>;
  using DynamicKeys = meta::TypeList<>;
};
struct RbProc {
  using FrameKeys = meta::TypeList<key::P, key::O>;
  using Factors = meta::TypeList<Observation>;
  using Landmarks = meta::TypeList<Point>;
};
struct DriftSensor {
  using StaticKeys = meta::TypeList<>;
  using DynamicKeys = meta::TypeList<key::Intrinsics<2>>;
};
struct DriftProc {
  using FrameKeys = meta::TypeList<key::P, key::V>;
  using Factors = meta::TypeList<Drift>;
  using Landmarks = meta::TypeList<>;
};

using C = Composition<Space2d, Sensor<"odom", OdomSensor, OdomProc>, Sensor<"rb", RbSensor, RbProc>,
                      Sensor<"drift", DriftSensor, DriftProc>>;
using Tree = tree::Tree<C>;

}  // namespace wolfpack::test::treefx
