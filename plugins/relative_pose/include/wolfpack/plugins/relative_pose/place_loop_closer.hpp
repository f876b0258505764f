// wolfpack/plugins/relative_pose/place_loop_closer.hpp — a simulated "place" sensor and its loop
// closer: the core's LoopCloser with place ids as descriptors and RelativePose<Space2d> as factor.
//
// What: PlaceSensor (no parameter blocks) reports a PlaceObservation when the robot is at a place it
// recognizes: the place id (the descriptor) and the robot's pose in the frame of that place's first
// visit (p, θ) with its covariance (zero at the first visit itself: the place's origin). The policy
// place_ids::LoopClosurePolicy
//   * similarity: 1 for the same id (≥ 0), else 0;
//   * confirm: composes the two reports into the pose of the current frame in the candidate's,
//     T_c⁻¹ T_j = [R_cᵀ(p_j − p_c) ; Log(R_cᵀ R_j)] (relative_pose::relativePose, whose Jacobians
//     carry both covariances: Σ = J_c Σ_c J_cᵀ + J_j Σ_j J_jᵀ), and rejects it when that relative
//     translation is longer than kMaxRange (the sensor's reach: a longer one is perceptual aliasing);
//   * factor: RelativePose<Space2d> with W from sqrtInformation(Σ) (factor/factor.hpp).
//
// Minimal use:
//   using Places = Sensor<"place", PlaceSensor, PlaceLoopCloser>;
//   est.process<"place">(t, PlaceObservation{.place = 0, .p = Eigen::Vector2d(0.1, 0.0), .theta = 0.02});
//
// Invariants: a closure's measurement is frame j (the newer) in frame c (the candidate, older).
//
// WARNING
//  * The reports of one place must all refer to the same first visit; the first visit's report is
//    (0, 0, 0) with zero covariance, and is exact.
//  * place < 0 means "no place recognized": such a datum is stored but never similar to anything.
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/lie/rn.hpp>
#include <wolfpack/lie/so2.hpp>
#include <wolfpack/plugins/relative_pose/relative_pose_factor.hpp>
#include <wolfpack/problem/processors/loop_closer.hpp>
#include <wolfpack/state/space.hpp>

#include <Eigen/Core>

#include <cmath>
#include <optional>

namespace wolfpack {

struct PlaceSensor {
  using StaticKeys = meta::TypeList<>;
  using DynamicKeys = meta::TypeList<>;
};

struct PlaceObservation {
  int place = -1;                                       ///< place id, the descriptor (< 0: none)
  Eigen::Vector2d p = Eigen::Vector2d::Zero();          ///< this pose in the first visit's frame [m]
  double theta = 0.0;                                   ///< [rad]
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero(); ///< of (p, θ)
};

/// A relative pose measurement of frame j in frame i: (p, θ) and its covariance.
struct RelativePoseMeasurement2d {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double theta = 0.0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
};

namespace place_ids {

struct LoopClosurePolicy {
  using Datum = PlaceObservation;
  using Measurement = RelativePoseMeasurement2d;
  using Factor = RelativePose<Space2d>;
  static constexpr double kMaxRange = 5.0;  ///< [m] the place sensor's reach

  static bool valid(const Datum& d) { return d.p.allFinite() && std::isfinite(d.theta) && d.covariance.allFinite(); }
  static double similarity(const Datum& current, const Datum& stored) {
    return current.place >= 0 && current.place == stored.place ? 1.0 : 0.0;
  }
  static std::optional<Measurement> confirm(const Datum& current, const Datum& candidate) {
    Factor::JP<double> J_pc, J_pj;
    Factor::JO<double> J_oc, J_oj;
    const Eigen::Vector3d z = relative_pose::relativePose<Space2d>(
        lie::R2d(candidate.p), lie::SO2d(candidate.theta), lie::R2d(current.p), lie::SO2d(current.theta), &J_pc, &J_oc,
        &J_pj, &J_oj);
    if (z.head<2>().norm() > kMaxRange) return std::nullopt;
    Eigen::Matrix3d J_c, J_j;
    J_c << J_pc, J_oc;
    J_j << J_pj, J_oj;
    return Measurement{z.head<2>(), z[2], J_c * candidate.covariance * J_c.transpose() + J_j * current.covariance * J_j.transpose()};
  }
  static std::optional<Factor> factor(const Measurement& m) {
    const auto W = sqrtInformation(m.covariance);
    if (!W) return std::nullopt;
    return Factor(m.p, lie::SO2d(m.theta), *W);
  }
  static Eigen::Vector3d vector(const Measurement& m) { return Eigen::Vector3d(m.p.x(), m.p.y(), m.theta); }
  static const auto& covariance(const Measurement& m) { return m.covariance; }
};

}  // namespace place_ids

using PlaceLoopCloser = LoopCloser<"place_loop_closer", place_ids::LoopClosurePolicy>;

}  // namespace wolfpack
