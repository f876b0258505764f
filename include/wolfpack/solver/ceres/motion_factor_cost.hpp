// wolfpack/solver/ceres/motion_factor_cost.hpp — motion::MotionFactor<Model> as a Ceres cost
// function over the tree's P, [V,] O and calibration blocks.
//
// What: MotionCostFunction<Model> is the ceres::SizedCostFunction (CostFunctionOf) of
// MotionFactorBlocks<Model> (factor/motion_factor_blocks.hpp, which lists the blocks and their order).
//
// Minimal use:
//   using Cost = ceres_backend::MotionCostFunction<motion::Imu<double>>;
//   motion::MotionFactor<motion::Imu<double>> f(pre.model(), pre.result());
//   problem.AddResidualBlock(new Cost(ceres_backend::MotionFactorCost<motion::Imu<double>>(f)), nullptr,
//                            p_i, v_i, q_i, p_j, v_j, q_j, b_i, b_j);
//   problem.SetManifold(q_i, new ceres_backend::LieManifold<lie::SO3d>);   // and q_j
//
// WARNING
//  * Give the orientation blocks LieManifold<SO2d> / LieManifold<SO3d> and nothing (Euclidean) to
//    the others. (ceres::EigenQuaternionManifold also converges, but in its own tangent: manifold.hpp.)
#pragma once

#include <wolfpack/factor/motion_factor_blocks.hpp>
#include <wolfpack/solver/ceres/cost_function.hpp>

namespace wolfpack::ceres_backend {

using wolfpack::StateBlocks;
template <class Model>
using MotionFactorCost = wolfpack::MotionFactorBlocks<Model>;

/// The ceres::SizedCostFunction of a motion factor: CostFunction<MotionFactorBlocks<Model>, blocks…>.
template <class Model>
using MotionCostFunction = CostFunctionOf<MotionFactorBlocks<Model>>;

}  // namespace wolfpack::ceres_backend
