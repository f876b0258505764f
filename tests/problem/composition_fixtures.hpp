// tests/problem/composition_fixtures.hpp — minimal sensor, processor and factor policies: just the
// declarations Composition reads, so the compile-time derivations and checks can be tested alone.
#pragma once

#include <wolfpack/problem/composition.hpp>

namespace wolfpack::test::comp {

struct ImuSensor {
  using StaticKeys = meta::TypeList<>;
  using DynamicKeys = meta::TypeList<key::ImuBias>;
};
struct GnssSensor {
  using StaticKeys = meta::TypeList<key::ExtrinsicP>;
  using DynamicKeys = meta::TypeList<>;
};
struct ImuFactor {
  static constexpr int kResidualDim = 15;
  using Blocks = meta::TypeList<FrameBlock<key::P, 0>, FrameBlock<key::V, 0>, FrameBlock<key::O, 0>,
                                CaptureBlock<key::ImuBias, 0>, FrameBlock<key::P, 1>, FrameBlock<key::V, 1>,
                                FrameBlock<key::O, 1>, CaptureBlock<key::ImuBias, 1>>;
};
struct ImuProcessor {
  using FrameKeys = meta::TypeList<key::P, key::V, key::O>;
  using Factors = meta::TypeList<ImuFactor>;
  using Landmarks = meta::TypeList<>;
};
struct FixFactor {
  static constexpr int kResidualDim = 3;
  using Blocks = meta::TypeList<FrameBlock<key::P>, FrameBlock<key::O>, SensorBlock<key::ExtrinsicP>>;
};
struct FixProcessor {
  using FrameKeys = meta::TypeList<key::P, key::O>;
  using Factors = meta::TypeList<FixFactor>;
  using Landmarks = meta::TypeList<>;
};
struct PointLandmark {};
struct RangeBearingFactor {
  static constexpr int kResidualDim = 2;
  using Blocks = meta::TypeList<FrameBlock<key::P>, FrameBlock<key::O>, LandmarkBlock<PointLandmark, key::P>>;
};
struct RangeBearingProcessor {
  using FrameKeys = meta::TypeList<key::P, key::O>;
  using Factors = meta::TypeList<RangeBearingFactor>;
  using Landmarks = meta::TypeList<PointLandmark>;
};

}  // namespace wolfpack::test::comp
