// tests/support/jacobian_check_autodiff.hpp — the autodiff leg of the Jacobian checker (ceres::Jet).
//
// What: autodiffJacobian(f, x) computes d(f(x ⊕ τ) ⊖ f(x))/dτ at τ = 0 exactly, by seeding
// ceres::Jet<double, n> on the tangent perturbation: τ_j = Jet(0, j), x_jet = x.cast<Jet>() ⊕ τ,
// y = f(x_jet) ⊖ f(x).cast<Jet>(), J.row(i) = y_i.v. It goes through the same code paths as the
// double evaluation (the series branches at τ = 0 included), so it checks that the library is
// Jet-safe as well as the analytic Jacobian.
//
// Minimal use (f generic on the scalar; held arguments through castLike):
//   checkJacobianAutodiff(J_c_a, [&](const auto& a_) { return a_.compose(castLike(a_, b)); }, a);
//   checkJacobianAll(J_c_a, same_lambda, a);      // numeric and autodiff in one call
//
// Invariants: x has scalar double; f must be callable with both x's type and its Jet version.
//
// WARNING:
//   * Lambdas taking `const SO3d&` (not `const auto&`) compile for the numeric checker only.
//   * Held double arguments mixed with jets do not compile (Eigen refuses mixed scalars):
//     wrap them in castLike(x_, held).
#pragma once

#include "support/jacobian_check.hpp"

#include <ceres/jet.h>

namespace wolfpack::test {

/// The exact Jacobian of f at x through forward-mode automatic differentiation.
template <class F, class X>
auto autodiffJacobian(F&& f, const X& x) {
  using Xp = PlainOf<X>;
  static_assert(std::is_same_v<ScalarOf<Xp>, double>, "wolfpack::test::autodiffJacobian(f, x): x must have scalar double");
  constexpr int n = kTangentDimOf<Xp>;
  using Jet = ceres::Jet<double, n>;
  const Xp x0 = plainOf(x);
  Eigen::Matrix<Jet, n, 1> tau;
  for (int j = 0; j < n; ++j) tau[j] = Jet(0.0, j);
  const auto x_jet = perturb(castTo<Jet>(x0), tau);
  const auto y_jet = plainOf(f(x_jet));
  using YJ = std::decay_t<decltype(y_jet)>;
  const YJ y0 = castTo<Jet>(plainOf(f(x0)));
  const auto d = difference(y_jet, y0);
  constexpr int m = kTangentDimOf<YJ>;
  Eigen::Matrix<double, m, n> J;
  for (int i = 0; i < m; ++i) J.row(i) = d[i].v.transpose();
  return J;
}

/// Catch2 check: J_analytic against autodiffJacobian(f, x) (only opt.tol is used).
template <class JA, class F, class X>
bool checkJacobianAutodiff(const Eigen::MatrixBase<JA>& J_analytic, F&& f, const X& x, JacobianCheckOptions opt = {1e-9},
                           CallSite loc = CallSite::here()) {
  const auto J_ad = autodiffJacobian(f, x);
  return detail::reportJacobianCheck(compareJacobians(J_analytic, J_ad, opt.tol, "autodiff"), loc,
                                     "checkJacobianAutodiff");
}

/// Both checks: numeric (tolerance opt.tol, step opt.step) and autodiff (tolerance autodiff_tol).
template <class JA, class F, class X>
bool checkJacobianAll(const Eigen::MatrixBase<JA>& J_analytic, F&& f, const X& x, JacobianCheckOptions opt = {},
                      double autodiff_tol = 1e-9, CallSite loc = CallSite::here()) {
  const bool numeric_ok = detail::reportJacobianCheck(
      compareJacobians(J_analytic, numericJacobian(f, x, opt.step), opt.tol), loc, "checkJacobianAll (numeric)");
  const bool autodiff_ok = detail::reportJacobianCheck(
      compareJacobians(J_analytic, autodiffJacobian(f, x), autodiff_tol, "autodiff"), loc,
      "checkJacobianAll (autodiff)");
  return numeric_ok && autodiff_ok;
}

}  // namespace wolfpack::test
