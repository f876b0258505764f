// tests/motion/motion_factor_check.hpp — a motion factor's four Jacobians (states and calibrations at both
// ends) against numeric differentiation and autodiff, through the shared checker (support/jacobian_check*.hpp).
// factorOn(std::type_identity<T>{}) returns the same factor on scalar T (MotionFactor::cast).
#pragma once

#include "support/jacobian_check_autodiff.hpp"

#include <type_traits>

namespace wolfpack::test {

template <class Factor, class FactorOn, class State, class Calib>
void checkMotionFactorJacobians(const Factor& factor, FactorOn factorOn, const State& x_i, const State& x_j,
                                const Calib& c_i, const Calib& c_j) {
  typename Factor::J_res_state J_xi, J_xj;
  typename Factor::J_res_calib J_ci, J_cj;
  (void)factor.residual(x_i, x_j, c_i, c_j, &J_xi, &J_xj, &J_ci, &J_cj);
  checkJacobianAll(J_xi, [&](const auto& x_) {
    using T = ScalarOfArg<decltype(x_)>;
    return factorOn(std::type_identity<T>{}).residual(x_, castLike(x_, x_j), castLike(x_, c_i), castLike(x_, c_j));
  }, x_i, {1e-5, 1e-6});
  checkJacobianAll(J_xj, [&](const auto& x_) {
    using T = ScalarOfArg<decltype(x_)>;
    return factorOn(std::type_identity<T>{}).residual(castLike(x_, x_i), x_, castLike(x_, c_i), castLike(x_, c_j));
  }, x_j, {1e-5, 1e-6});
  if constexpr (Factor::kCalibDim > 0) {
    checkJacobianAll(J_ci, [&](const auto& c_) {
      using T = ScalarOfArg<decltype(c_)>;
      return factorOn(std::type_identity<T>{}).residual(castLike(c_, x_i), castLike(c_, x_j), c_, castLike(c_, c_j));
    }, c_i, {1e-5, 1e-6});
    checkJacobianAll(J_cj, [&](const auto& c_) {
      using T = ScalarOfArg<decltype(c_)>;
      return factorOn(std::type_identity<T>{}).residual(castLike(c_, x_i), castLike(c_, x_j), castLike(c_, c_i), c_);
    }, c_j, {1e-5, 1e-6});
  }
}

}  // namespace wolfpack::test
