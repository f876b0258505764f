// wolfpack/lie/detail/math.hpp — scalar machinery shared by the groups (not API).
//
// Everything here is templated on the scalar and written for three kinds of it: double, float and
// ceres::Jet. Near-zero angles use truncated Taylor series in the *squared* angle θ², so a jet never
// goes through sqrt(0) and the derivatives of the series are exact polynomials.
//
// Series thresholds (θ² below which the series is used) are chosen per precision so that both
// branches are accurate to about machine precision:
//   * the closed forms of (θ − sin θ)/θ³, (cos θ − 1 + θ²/2)/θ⁴, … cancel catastrophically and lose
//     about ε/θ⁴ absolutely; the series (5 terms, remainder ~θ¹⁰/11!) is used below θ² = 1e-2 in
//     double and below θ² = 0.25 in float, where that loss is ≤ 1e-12 resp. 2e-6 (times θ³ in every
//     Jacobian that uses it);
//   * the quaternion logarithm atan(x)/x has a slowly converging series (1 − x²/3 + x⁴/5 …); it is
//     used ten times lower (x² < 1e-3 resp. 2.5e-2), where five terms leave < 1e-16 resp. 1e-9.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <utility>

namespace wolfpack::lie::detail {

/// Tag for the constructors that take coefficients already known to satisfy the invariant.
struct Unchecked {
  explicit constexpr Unchecked() = default;
};
inline constexpr Unchecked kUnchecked{};

/// c[0] + c[1] x + c[2] x² + … (Horner), unrolled by the template rather than left to the optimizer:
/// a loop that -Os or -O2 keeps rolled converts each double coefficient at run time, and on an FPU
/// without double (Cortex-M4F) each conversion is a library call.
template <class S, std::size_t N, std::size_t... I>
inline S hornerUnrolled(const S& x, const double (&c)[N], std::index_sequence<I...>) {
  S r = S(c[N - 1]);
  ((r = r * x + S(c[N - 2 - I])), ...);
  return r;
}
template <class S, std::size_t N>
inline S horner(const S& x, const double (&c)[N]) {
  return hornerUnrolled(x, c, std::make_index_sequence<N - 1>{});
}

template <class S>
inline bool isDoublePrecision() {
  return Eigen::NumTraits<S>::epsilon() < S(1e-10);
}

/// θ² below which the Jacobian-coefficient series are used (see the header comment).
template <class S>
inline S seriesThresholdSq() {
  return S(isDoublePrecision<S>() ? 1e-2 : 2.5e-1);
}

/// |v|² below which the quaternion-log series in x² = |v|²/w² is used.
template <class S>
inline S logSeriesThresholdSq() {
  return S(isDoublePrecision<S>() ? 1e-3 : 2.5e-2);
}

/// An angle θ ≥ 0 (or signed, for SO2/SE2) described by θ², with its half-angle sine and cosine
/// when it is not small. Every coefficient below is an even function of θ and is evaluated by its
/// series when `small`, by its half-angle closed form otherwise (accurate up to θ = π and beyond).
template <class S>
struct Angle {
  S th2;         // θ²
  S th = S(0);  // θ            (valid when !small)
  S sh = S(0);  // sin(θ/2)     (valid when !small)
  S ch = S(1);  // cos(θ/2)     (valid when !small)
  bool small = true;

  /// From θ² only (computes θ, sin(θ/2), cos(θ/2) when not small).
  static Angle fromSq(const S& theta_sq) {
    using std::cos;
    using std::sin;
    using std::sqrt;
    Angle a{theta_sq};
    a.small = theta_sq < seriesThresholdSq<S>();
    if (!a.small) {
      a.th = sqrt(theta_sq);
      a.sh = sin(S(0.5) * a.th);
      a.ch = cos(S(0.5) * a.th);
    }
    return a;
  }
  /// From a signed angle θ (SO2, SE2): no sqrt at all.
  static Angle fromSigned(const S& theta) {
    using std::cos;
    using std::sin;
    Angle a{theta * theta};
    a.small = a.th2 < seriesThresholdSq<S>();
    if (!a.small) {
      a.th = theta;
      a.sh = sin(S(0.5) * theta);
      a.ch = cos(S(0.5) * theta);
    }
    return a;
  }
  /// From quantities already known (quaternion log): θ², θ, sin(θ/2), cos(θ/2).
  static Angle fromHalf(const S& theta_sq, const S& theta, const S& s, const S& c) {
    Angle a{theta_sq, theta, s, c};
    a.small = theta_sq < seriesThresholdSq<S>();
    return a;
  }

  /// sin(θ/2)/θ
  S shOverTh() const { return small ? horner(th2, {1. / 2, -1. / 48, 1. / 3840, -1. / 645120, 1. / 185794560}) : sh / th; }
  /// cos(θ/2)
  S cosHalf() const { return small ? horner(th2, {1., -1. / 8, 1. / 384, -1. / 46080, 1. / 10321920}) : ch; }
  /// sin θ / θ
  S a() const { return small ? horner(th2, {1., -1. / 6, 1. / 120, -1. / 5040, 1. / 362880}) : S(2) * sh * ch / th; }
  /// (1 − cos θ) / θ²
  S b() const { return small ? horner(th2, {1. / 2, -1. / 24, 1. / 720, -1. / 40320, 1. / 3628800}) : S(2) * sh * sh / th2; }
  /// (θ − sin θ) / θ³
  S c() const {
    return small ? horner(th2, {1. / 6, -1. / 120, 1. / 5040, -1. / 362880, 1. / 39916800})
                 : (th - S(2) * sh * ch) / (th2 * th);
  }
  /// 1/θ² − (1 + cos θ)/(2 θ sin θ) = 1/θ² − cot(θ/2)/(2θ)   (singular at θ = 2π)
  S d() const {
    return small ? horner(th2, {1. / 12, 1. / 720, 1. / 30240, 1. / 1209600, 1. / 47900160})
                 : S(1) / th2 - ch / (S(2) * th * sh);
  }
  /// (b − 1/2)/θ² = (1 − θ²/2 − cos θ)/θ⁴
  S e() const {
    return small ? horner(th2, {-1. / 24, 1. / 720, -1. / 40320, 1. / 3628800, -1. / 479001600})
                 : (b() - S(0.5)) / th2;
  }
  /// (c − 1/6)/θ² = (θ − sin θ − θ³/6)/θ⁵
  S f() const {
    return small ? horner(th2, {-1. / 120, 1. / 5040, -1. / 362880, 1. / 39916800, -1. / 6227020800.})
                 : (c() - S(1) / S(6)) / th2;
  }
};

/// [v]×, the 3×3 skew-symmetric matrix with [v]× w = v × w.
template <class Derived>
inline Eigen::Matrix<typename Derived::Scalar, 3, 3> skew(const Eigen::MatrixBase<Derived>& v) {
  using S = typename Derived::Scalar;
  Eigen::Matrix<S, 3, 3> m;
  m << S(0), -v[2], v[1],  //
      v[2], S(0), -v[0],   //
      -v[1], v[0], S(0);
  return m;
}

/// a × b, written out: Eigen's vectorized cross product for 3-float vectors loads 4-float packets
/// from 3-float storage (g++ 12 flags it with -Warray-bounds), and this is as fast for 3 scalars.
template <class A, class B>
inline Eigen::Matrix<typename A::Scalar, 3, 1> cross(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return Eigen::Matrix<typename A::Scalar, 3, 1>(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                                 a[0] * b[1] - a[1] * b[0]);
}

/// One Newton step towards unit norm, q ← q (3 − |q|²)/2: no sqrt, keeps products of unit
/// quaternions (or complex numbers) on the manifold to first order, leaves jets' tangent parts alone.
template <class Derived>
inline void renormalize(Eigen::MatrixBase<Derived>& q) {
  using S = typename Derived::Scalar;
  q *= (S(3) - q.squaredNorm()) * S(0.5);
}

}  // namespace wolfpack::lie::detail
