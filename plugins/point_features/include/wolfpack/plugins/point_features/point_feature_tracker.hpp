// wolfpack/plugins/point_features/point_feature_tracker.hpp — a 2D point-feature sensor and its
// tracker: the core's FeatureTracker with PointFeature2d and association by track id.
//
// What: PointFeatureSensor (no parameter blocks: points are measured in the body frame) delivers
// captures of PointObservation2d {id, point, covariance}; `id` is the front-end's track label (a
// detector's descriptor match, a simulator's point index): a feature of incoming continues the
// track of the feature of last with the same id. The factor of a match uses Σ_i + Σ_j.
//
// Minimal use:
//   using Points = Sensor<"points", PointFeatureSensor, PointFeatureTracker>;
//   std::vector<PointObservation2d> obs{{.id = 4, .point = Eigen::Vector2d(2.0, 0.5)}};
//   est.process<"points">(t, std::span<const PointObservation2d>(obs));
//
// WARNING
//  * Ids must be unique within a capture: a repeated id continues one track only (the first).
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/motion/status.hpp>
#include <wolfpack/plugins/point_features/point_feature_factor.hpp>
#include <wolfpack/problem/processors/feature_tracker.hpp>

#include <Eigen/Core>

#include <optional>

namespace wolfpack {

struct PointFeatureSensor {
  using StaticKeys = meta::TypeList<>;
  using DynamicKeys = meta::TypeList<>;
};

struct PointObservation2d {
  int id = -1;                                                       ///< track label
  Eigen::Vector2d point = Eigen::Vector2d::Zero();                   ///< in the body frame [m]
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity() * 1e-4;  ///< of point
};

namespace point_features {

struct TrackerPolicy {
  using Observation = PointObservation2d;
  using Factor = PointFeature2d;
  static motion::Status check(const Observation& o) {
    if (!o.point.allFinite() || !o.covariance.allFinite()) return motion::Status::kNonFinite;
    if (!sqrtInformation(o.covariance)) return motion::Status::kBadCovariance;
    return motion::Status::kOk;
  }
  static bool matches(const Observation& in_last, const Observation& in_incoming) {
    return in_last.id >= 0 && in_last.id == in_incoming.id;
  }
  static std::optional<Factor> factor(const Observation& in_origin, const Observation& in_last) {
    const auto W = sqrtInformation(Eigen::Matrix2d(in_origin.covariance + in_last.covariance));
    if (!W) return std::nullopt;
    return Factor(in_origin.point, in_last.point, *W);
  }
  static auto vector(const Observation& o) { return o.point; }
  static const auto& covariance(const Observation& o) { return o.covariance; }
};

}  // namespace point_features

using PointFeatureTracker = FeatureTracker<"point_feature_tracker", point_features::TrackerPolicy>;

}  // namespace wolfpack
