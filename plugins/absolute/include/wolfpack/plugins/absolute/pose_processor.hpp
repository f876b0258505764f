// wolfpack/plugins/absolute/pose_processor.hpp — processors of absolute pose and position
// measurements: the AbsoluteProcessor algorithm with this plugin's factors.
//
// What: AbsolutePoseProcessor<Space> (datum: PoseMeasurement<Space>) and
// AbsolutePositionProcessor<Space> (datum: PositionMeasurement<Space>), with the sensor policy
// AbsoluteSensor (no parameters). Each datum becomes one factor on the keyframe within tolerance.
//
// Minimal use:
//   using Fix = Sensor<"fix", AbsoluteSensor, AbsolutePoseProcessor<Space2d>>;
//   est.process<"fix">(t, PoseMeasurement<Space2d>{p, R, cov});
#pragma once

#include <wolfpack/plugins/absolute/pose_factor.hpp>
#include <wolfpack/problem/processors/absolute_processor.hpp>

#include <Eigen/Core>

#include <optional>

namespace wolfpack {

struct AbsoluteSensor {
  using StaticKeys = meta::TypeList<>;
  using DynamicKeys = meta::TypeList<>;
};

template <class Space>
struct PoseMeasurement {
  static constexpr int kR = AbsolutePose<Space>::kResidualDim;
  Eigen::Matrix<double, Space::kDim, 1> p = Eigen::Matrix<double, Space::kDim, 1>::Zero();
  KeyGroup<key::O, Space> R = KeyGroup<key::O, Space>::identity();
  Eigen::Matrix<double, kR, kR> covariance = Eigen::Matrix<double, kR, kR>::Identity();  // rows (p; θ)
};

template <class Space>
struct PositionMeasurement {
  Eigen::Matrix<double, Space::kDim, 1> p = Eigen::Matrix<double, Space::kDim, 1>::Zero();
  Eigen::Matrix<double, Space::kDim, Space::kDim> covariance = Eigen::Matrix<double, Space::kDim, Space::kDim>::Identity();
};

namespace absolute {
template <class Space>
struct PosePolicy {
  using Measurement = PoseMeasurement<Space>;
  using Factor = AbsolutePose<Space>;
  static std::optional<Factor> factor(const Measurement& m) {
    const auto W = sqrtInformation(m.covariance);
    if (!W) return std::nullopt;
    return Factor(m.p, m.R, *W);
  }
  static auto vector(const Measurement& m) {
    Eigen::Matrix<double, Space::kDim + KeyGroup<key::O, Space>::kAmbientDim, 1> z;
    z << m.p, m.R.coeffs();
    return z;
  }
  static const auto& covariance(const Measurement& m) { return m.covariance; }
};
template <class Space>
struct PositionPolicy {
  using Measurement = PositionMeasurement<Space>;
  using Factor = AbsolutePosition<Space>;
  static std::optional<Factor> factor(const Measurement& m) {
    const auto W = sqrtInformation(m.covariance);
    if (!W) return std::nullopt;
    return Factor(m.p, *W);
  }
  static const auto& vector(const Measurement& m) { return m.p; }
  static const auto& covariance(const Measurement& m) { return m.covariance; }
};
}  // namespace absolute

template <class Space>
using AbsolutePoseProcessor = AbsoluteProcessor<"absolute_pose", absolute::PosePolicy<Space>>;
template <class Space>
using AbsolutePositionProcessor = AbsoluteProcessor<"absolute_position", absolute::PositionPolicy<Space>>;

}  // namespace wolfpack
