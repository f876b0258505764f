// wolfpack/lie/detail/so3_math.hpp — rotation formulas shared by SO3, SE3 and SE23 (not API).
//
// Notation: θ ∈ ℝ³ a rotation vector, θ = |θ|, Θ = [θ]×; coefficients a..f from detail::Angle.
//   Exp(θ) = quaternion (sin(θ/2) θ/θ, cos(θ/2))
//   Jr(θ)  = I − b Θ + c Θ²          Jl(θ) = Jr(−θ) = I + b Θ + c Θ²
//   Jr⁻¹(θ) = I + ½ Θ + d Θ²         Jl⁻¹(θ) = I − ½ Θ + d Θ²
//   Q(ρ, θ): the upper-right block of the SE(3) left Jacobian (Barfoot, "State Estimation for
//   Robotics", eq. 7.86), written with c, e, f so that it has a series near θ = 0.
#pragma once

#include <wolfpack/lie/detail/math.hpp>

#include <Eigen/Core>

#include <cmath>

namespace wolfpack::lie::detail::so3 {

template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;

/// Unit quaternion coefficients (x y z w) of Exp(θ); `ang` receives θ's Angle.
template <class S>
inline Eigen::Matrix<S, 4, 1> expQuat(const Vec3<S>& theta, Angle<S>& ang) {
  ang = Angle<S>::fromSq(theta.squaredNorm());
  Eigen::Matrix<S, 4, 1> q;
  q.template head<3>() = ang.shOverTh() * theta;
  q[3] = ang.cosHalf();
  return q;
}

/// Log of a unit quaternion (v, w): θ ∈ [0, π] (the sign of q is chosen so that w ≥ 0, which keeps
/// θ = 2·atan2(|v|, w) accurate all the way to π); `ang` receives θ's Angle.
template <class S, class V>
inline Vec3<S> logQuat(const Eigen::MatrixBase<V>& q, Angle<S>& ang) {
  using std::atan2;
  using std::sqrt;
  Vec3<S> v = q.template head<3>();
  S w = q[3];
  if (w < S(0)) {
    v = -v;
    w = -w;
  }
  const S s2 = v.squaredNorm();
  if (s2 < logSeriesThresholdSq<S>()) {
    // 2·atan(x)/x / w with x = |v|/w: no sqrt, exact derivatives at the identity.
    const S x2 = s2 / (w * w);
    const Vec3<S> theta = (S(2) / w * horner(x2, {1., -1. / 3, 1. / 5, -1. / 7, 1. / 9})) * v;
    ang = Angle<S>::fromSq(theta.squaredNorm());  // small by construction: no trig is evaluated
    return theta;
  }
  const S s = sqrt(s2);
  const S th = S(2) * atan2(s, w);
  const S n = sqrt(s2 + w * w);  // 1 up to round-off; keeps sin/cos(θ/2) consistent with θ
  ang = Angle<S>::fromHalf(th * th, th, s / n, w / n);
  return (th / s) * v;
}

/// Jr(θ) = (1 − cθ²) I − b Θ + c θθᵀ
template <class S>
inline Mat3<S> rjac(const Vec3<S>& theta, const Angle<S>& ang) {
  const S b = ang.b(), c = ang.c();
  Mat3<S> J = c * theta * theta.transpose();
  J.diagonal().array() += S(1) - c * ang.th2;
  J -= b * skew(theta);
  return J;
}

/// Jr⁻¹(θ) = (1 − dθ²) I + ½ Θ + d θθᵀ
template <class S>
inline Mat3<S> rjacInv(const Vec3<S>& theta, const Angle<S>& ang) {
  const S d = ang.d();
  Mat3<S> J = d * theta * theta.transpose();
  J.diagonal().array() += S(1) - d * ang.th2;
  J += S(0.5) * skew(theta);
  return J;
}

/// Jl(θ) x = x + b θ×x + c θ×(θ×x)   (the SE(3) "V" matrix applied to a vector)
template <class S>
inline Vec3<S> ljacTimes(const Vec3<S>& theta, const Angle<S>& ang, const Vec3<S>& x) {
  const Vec3<S> tx = cross(theta, x);
  return x + ang.b() * tx + ang.c() * cross(theta, tx);
}

/// Jl⁻¹(θ) x = x − ½ θ×x + d θ×(θ×x)
template <class S>
inline Vec3<S> ljacInvTimes(const Vec3<S>& theta, const Angle<S>& ang, const Vec3<S>& x) {
  const Vec3<S> tx = cross(theta, x);
  return x - S(0.5) * tx + ang.d() * cross(theta, tx);
}

/// Q(ρ, θ) = ½P + c (ΘP + PΘ + ΘPΘ) − e (ΘΘP + PΘΘ − 3ΘPΘ) − ½(e − 3f)(ΘPΘΘ + ΘΘPΘ),  P = [ρ]×.
/// The SE(3) left Jacobian is [[Jl, Q(ρ,θ)], [0, Jl]]; the right one is [[Jr, Q(−ρ,−θ)], [0, Jr]].
template <class S>
inline Mat3<S> qBlock(const Vec3<S>& rho, const Vec3<S>& theta, const Angle<S>& ang) {
  const Mat3<S> P = skew(rho);
  const Mat3<S> T = skew(theta);
  const Mat3<S> TP = T * P;
  const Mat3<S> PT = P * T;
  const Mat3<S> TPT = TP * T;
  const Mat3<S> TTP = T * TP;
  const Mat3<S> PTT = PT * T;
  const S c = ang.c(), e = ang.e(), f = ang.f();
  return S(0.5) * P + c * (TP + PT + TPT) - e * (TTP + PTT - S(3) * TPT) -
         (S(0.5) * (e - S(3) * f)) * (TPT * T + T * TPT);
}

}  // namespace wolfpack::lie::detail::so3
