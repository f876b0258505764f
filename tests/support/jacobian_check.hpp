// tests/support/jacobian_check.hpp — THE Jacobian checker of wolfpack (numeric, manifold-aware).
//
// What: numericJacobian(f, x) computes d(f(x ⊕ τ) ⊖ f(x))/dτ at τ = 0 by central differences,
// where x and f(x) may each be
//   * a lie group (anything with kTangentDim, Tangent, plus(), minus(), e.g. lie::SO3d): perturbed
//     by ⊕ along each tangent basis vector, compared by ⊖ (right convention, docs/conventions.md);
//   * a fixed-size Eigen column vector (or an expression evaluating to one): perturbed by +,
//     compared by −;
//   * an arithmetic scalar: a 1-vector.
// checkJacobian(J_analytic, f, x) compares it with an analytic Jacobian inside a Catch2 test and,
// on failure, prints both matrices, their difference and the caller's location.
// The autodiff cross-check (ceres::Jet) lives in jacobian_check_autodiff.hpp, so that users of this
// header do not pay for Ceres.
//
// Minimal use — one input at a time, the others held by the lambda:
//   Eigen::Matrix3d J_c_a, J_c_b;
//   const SO3d c = a.compose(b, &J_c_a, &J_c_b);
//   checkJacobian(J_c_a, [&](const auto& a_) { return a_.compose(b); }, a);
//   checkJacobian(J_c_b, [&](const auto& b_) { return a.compose(b_); }, b);
// Write the lambda generically (`const auto&`, held values through castLike(a_, b)) and the same
// lambda also serves checkJacobianAutodiff / checkJacobianAll.
//
// Tolerance: passes when max|J_analytic − J_numeric| ≤ tol · max(1, max|J_numeric|) (default
// tol = 1e-6 with step h = 1e-6 in double: central differences err by ~h²·|f'''| + ε/h ≈ 1e-10).
//
// WARNING:
//   * Step across a discontinuity and the numeric Jacobian is garbage: keep the input at least
//     a few steps away from log's cut (rotation angle π) when checking log-like outputs.
//   * The output is compared to f(x) by ⊖, so f must be deterministic and continuous at x.
//   * In float, use a larger step (≈1e-3) and tolerance (≈1e-3), or check in double.
#pragma once

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>
#include <string>
#include <type_traits>

namespace wolfpack::test {

/// Where a check was called from, for its report. Not std::source_location: Debian 12's clang 14
/// cannot compile libstdc++'s (it lacks __builtin_source_location); both compilers have these two.
struct CallSite {
  const char* file;
  unsigned line;
  static constexpr CallSite here(const char* file = __builtin_FILE(), unsigned line = __builtin_LINE()) {
    return {file, line};
  }
};

// ---------------------------------------------------------------------------------------------
// How a value is perturbed and compared: the three kinds of manifold the checker knows.

/// A lie group value type (not a Map): has kTangentDim, Tangent, and is its own Group.
template <class X>
concept LieGroupValue = requires {
  X::kTangentDim;
  typename X::Tangent;
  typename X::Group;
} && std::is_same_v<X, typename X::Group>;

/// A fixed-size Eigen column vector (after evaluation).
template <class X>
concept FixedVector = std::is_base_of_v<Eigen::MatrixBase<X>, X> && X::ColsAtCompileTime == 1 &&
                      X::RowsAtCompileTime != Eigen::Dynamic;

/// The value of f(x) to work with: Eigen expressions evaluated, Maps of groups converted.
template <class Y>
auto plainOf(const Y& y) {
  if constexpr (std::is_base_of_v<Eigen::MatrixBase<Y>, Y>) {
    return typename Y::PlainObject(y);
  } else if constexpr (requires { typename Y::Group; }) {
    return typename Y::Group(y);
  } else {
    return y;
  }
}
template <class Y>
using PlainOf = decltype(plainOf(std::declval<const Y&>()));

template <class X>
struct ManifoldTraits {  // the scalar case (double, float, ceres::Jet)
  static constexpr int kDim = 1;
  using Scalar = X;
};
template <LieGroupValue X>
struct ManifoldTraits<X> {
  static constexpr int kDim = X::kTangentDim;
  using Scalar = typename X::Scalar;
};
template <FixedVector X>
struct ManifoldTraits<X> {
  static constexpr int kDim = X::RowsAtCompileTime;
  using Scalar = typename X::Scalar;
};

template <class X>
inline constexpr int kTangentDimOf = ManifoldTraits<X>::kDim;
template <class X>
using ScalarOf = typename ManifoldTraits<X>::Scalar;
template <class X>
using TangentOf = Eigen::Matrix<ScalarOf<X>, kTangentDimOf<X>, 1>;

/// x ⊕ d (groups), x + d (vectors and scalars).
template <class X, class D>
X perturb(const X& x, const D& d) {
  if constexpr (LieGroupValue<X>) {
    return x.plus(typename X::Tangent(d));
  } else if constexpr (FixedVector<X>) {
    return X(x + d);
  } else {
    return X(x + d[0]);
  }
}

/// y ⊖ y0 (groups), y − y0 (vectors and scalars), as a tangent vector.
template <class Y>
TangentOf<Y> difference(const Y& y, const Y& y0) {
  if constexpr (LieGroupValue<Y>) {
    return y.minus(y0);
  } else if constexpr (FixedVector<Y>) {
    return y - y0;
  } else {
    TangentOf<Y> d;
    d[0] = y - y0;
    return d;
  }
}

/// x with scalar T (groups and Eigen: .cast<T>(), evaluated; scalars: T(x)).
template <class T, class X>
auto castTo(const X& x) {
  if constexpr (LieGroupValue<X>) {
    return x.template cast<T>();
  } else if constexpr (FixedVector<X>) {
    return x.template cast<T>().eval();
  } else {
    return T(x);
  }
}

/// `value` cast to the scalar type of `like`: how a generic lambda holds its other arguments,
/// e.g. [&](const auto& a_) { return a_.compose(castLike(a_, b)); } works for doubles and jets.
template <class Like, class X>
auto castLike(const Like& /*like*/, const X& value) {
  return castTo<ScalarOf<PlainOf<Like>>>(plainOf(value));
}

// ---------------------------------------------------------------------------------------------
// The numeric Jacobian.

/// J = d(f(x ⊕ τ) ⊖ f(x))/dτ at τ = 0, by central differences with step h:
/// column j = [(f(x ⊕ h eⱼ) ⊖ f(x)) − (f(x ⊕ −h eⱼ) ⊖ f(x))] / 2h.
template <class F, class X>
auto numericJacobian(F&& f, const X& x, double h = 1e-6) {
  using Xp = PlainOf<X>;
  using Y = PlainOf<decltype(f(std::declval<const Xp&>()))>;
  using S = ScalarOf<Xp>;
  constexpr int n = kTangentDimOf<Xp>;
  constexpr int m = kTangentDimOf<Y>;
  const Xp x0 = plainOf(x);
  const Y y0 = plainOf(f(x0));
  Eigen::Matrix<S, m, n> J;
  for (int j = 0; j < n; ++j) {
    TangentOf<Xp> d = TangentOf<Xp>::Zero();
    d[j] = S(h);
    const Y y_p = plainOf(f(perturb(x0, d)));
    const Y y_m = plainOf(f(perturb(x0, TangentOf<Xp>(-d))));
    J.col(j) = (difference(y_p, y0) - difference(y_m, y0)) / S(2 * h);
  }
  return J;
}

// ---------------------------------------------------------------------------------------------
// Comparing, and the Catch2 helper.

struct JacobianCheckOptions {
  double tol = 1e-6;   ///< relative to max(1, max|J_reference|)
  double step = 1e-6;  ///< central-difference step
};

struct JacobianComparison {
  bool ok = false;
  double max_error = 0;  ///< max |J_analytic − J_reference|
  double bound = 0;      ///< what it had to stay under
  std::string report;    ///< both matrices and their difference
};

namespace detail {
/// The comparison and its report on dense matrices (support/test_support.cpp: compiled once).
JacobianComparison compareJacobiansDense(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& reference,
                                         double tol, const char* reference_name);
}  // namespace detail

template <class JA, class JR>
JacobianComparison compareJacobians(const Eigen::MatrixBase<JA>& analytic, const Eigen::MatrixBase<JR>& reference,
                                    double tol, const char* reference_name = "numeric") {
  static_assert(JA::RowsAtCompileTime == JR::RowsAtCompileTime && JA::ColsAtCompileTime == JR::ColsAtCompileTime,
                "wolfpack::test::compareJacobians(analytic, reference): the analytic Jacobian has the wrong size "
                "for this function and input (rows = output tangent size, cols = input tangent size)");
  return detail::compareJacobiansDense(analytic.template cast<double>(), reference.template cast<double>(), tol,
                                       reference_name);
}

namespace detail {
inline bool reportJacobianCheck(const JacobianComparison& c, const CallSite& loc, const char* what) {
  INFO(what << " called from " << loc.file << ":" << loc.line << "\n" << c.report);
  CHECK(c.ok);
  return c.ok;
}
}  // namespace detail

/// Catch2 check: J_analytic against numericJacobian(f, x). Returns whether it passed.
template <class JA, class F, class X>
bool checkJacobian(const Eigen::MatrixBase<JA>& J_analytic, F&& f, const X& x, JacobianCheckOptions opt = {},
                   CallSite loc = CallSite::here()) {
  const auto J_numeric = numericJacobian(f, x, opt.step);
  return detail::reportJacobianCheck(compareJacobians(J_analytic, J_numeric, opt.tol), loc, "checkJacobian");
}

}  // namespace wolfpack::test
