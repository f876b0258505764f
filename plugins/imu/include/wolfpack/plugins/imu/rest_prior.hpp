// wolfpack/plugins/imu/rest_prior.hpp — a start at rest as the first gyro bias prior of a Problem.
//
// What: applyRestPrior(bias, rest) puts what a motion::ImuRest measured (motion/models/imu_rest.hpp)
// into the ImuSensor's bias parameter (the BlockInit of key::ImuBias in ProblemParams): the gyro
// half of the value and σ become the parameters' prior updated by the rest (information adds, per
// axis); the accelerometer half stays (σ 1e3 where the parameters gave no prior: a prior is on the
// whole block). False, and nothing changed, unless the rest is kRest and the block's value and σ,
// when given, have 6 entries.
//
// Minimal use:
//   auto& bias = std::get<0>(params.sensors).dynamic_params[0];  // the ImuSensor's key::ImuBias
//   if (rest.close() == motion::RestState::kRest) applyRestPrior(bias, rest);
//
// WARNING: only the user knows the run starts at rest (motion/models/imu_rest.hpp's warnings).
#pragma once

#include <wolfpack/motion/models/imu_rest.hpp>
#include <wolfpack/problem/problem_params.hpp>

#include <Eigen/Core>

namespace wolfpack {

inline bool applyRestPrior(BlockInit& bias, const motion::ImuRest<double>& rest) {
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  if (rest.state() != motion::RestState::kRest) return false;
  if ((bias.value && bias.value->size() != 6) || (bias.sigma && bias.sigma->size() != 6)) return false;
  Vector6d value = bias.value ? Vector6d(*bias.value) : Vector6d::Zero();
  Vector6d sigma = bias.sigma ? Vector6d(*bias.sigma) : Vector6d::Constant(-1);  // none: the rest's alone
  const auto gyro = rest.updateGyroPrior({value.tail<3>(), sigma.tail<3>()});
  if (!(gyro.sigma.array() > 0).all()) return false;  // noise-free samples: no usable σ
  value.tail<3>() = gyro.mean;
  sigma.tail<3>() = gyro.sigma;
  if (!bias.sigma) sigma.head<3>().setConstant(1e3);
  bias.value = value;
  bias.sigma = sigma;
  return true;
}

}  // namespace wolfpack
