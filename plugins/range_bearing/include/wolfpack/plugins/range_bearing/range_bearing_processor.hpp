// wolfpack/plugins/range_bearing/range_bearing_processor.hpp — the range-and-bearing sensor and its
// processor: the core's LandmarkTracker with this plugin's landmark, factor and association by id.
//
// What: RangeBearingSensor has static extrinsics Ps, Os (fixed or estimated, from the parameters:
// self-calibration). RangeBearingProcessor takes a capture of RangeBearingObservation {id, range,
// bearing, covariance}; known ids are tracked landmarks, new ids become PointLandmark2d
// initialized by the inverse model from the keyframe's and sensor's current estimates.
//
// Minimal use:
//   using Rb = Sensor<"rb", RangeBearingSensor, RangeBearingProcessor>;
//   std::vector<RangeBearingObservation> obs{{.id = 1, .range = 2.0, .bearing = 0.3}};
//   est.process<"rb">(t, std::span<const RangeBearingObservation>(obs));
#pragma once

#include <wolfpack/plugins/range_bearing/point_landmark.hpp>
#include <wolfpack/plugins/range_bearing/range_bearing_factor.hpp>
#include <wolfpack/problem/processors/landmark_tracker.hpp>

#include <Eigen/Core>

#include <optional>

namespace wolfpack {

struct RangeBearingSensor {
  using StaticKeys = meta::TypeList<key::ExtrinsicP, key::ExtrinsicO>;
  using DynamicKeys = meta::TypeList<>;
};

struct RangeBearingObservation {
  int id = PointLandmark2d::kNoId;
  double range = 0.0;    // [m]
  double bearing = 0.0;  // [rad], in the sensor frame
  Eigen::Matrix2d covariance = Eigen::Vector2d(0.01, 0.0001).asDiagonal();  // (range, bearing)
};

namespace range_bearing {
struct TrackerPolicy {
  using Observation = RangeBearingObservation;
  using Landmark = PointLandmark2d;
  using Factor = RangeBearing2d;
  static int id(const Observation& o) { return o.id; }
  static int id(const Landmark& l) { return l.id; }
  static Landmark makeLandmark(const Observation& o) { return Landmark{o.id}; }
  static Eigen::Vector2d vector(const Observation& o) { return Eigen::Vector2d(o.range, o.bearing); }
  static const Eigen::Matrix2d& covariance(const Observation& o) { return o.covariance; }
  static std::optional<Factor> factor(const Observation& o) { return factorOf<Factor>(o); }
  /// F(z, W) of an observation, W from its covariance; nullopt when that is not SPD (any factor
  /// built from (range, bearing) and W: RangeBearing2d, RangeBearingBiased2d).
  template <class F>
  static std::optional<F> factorOf(const Observation& o) {
    const auto W = sqrtInformation(o.covariance);
    if (!W) return std::nullopt;
    return F(Eigen::Vector2d(o.range, o.bearing), *W);
  }
  template <class Frame, class SensorNode, class LandmarkNode>
  static void initialize(const Frame& f, const SensorNode& s, const Observation& o, LandmarkNode& l) {
    const Eigen::Vector2d p = landmarkFromObservation(
        f.blocks.state.template get<key::P>().value(), f.blocks.state.template get<key::O>().value(),
        s.blocks.state.template get<key::ExtrinsicP>().value(), s.blocks.state.template get<key::ExtrinsicO>().value(),
        Eigen::Vector2d(o.range, o.bearing));
    l.blocks.state.template get<key::P>().setValue(lie::R2d(p));
  }
};
}  // namespace range_bearing

using RangeBearingProcessor = LandmarkTracker<"range_bearing", range_bearing::TrackerPolicy>;

}  // namespace wolfpack
