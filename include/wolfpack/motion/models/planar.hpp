// wolfpack/motion/models/planar.hpp — the kinematics shared by the planar motion models.
//
// What: PlanarKinematics<S> gives the ∘, ⊞ and ⊟ of a Pose2 delta (odom2d, its twist variant and the
// differential drive all integrate the same planar deltas; they differ only in f, g and the noise),
// and arc() the exact displacement of a constant-curvature motion, the g of the twist and
// differential-drive models:
//   arc(s, θ) = (s·sin θ/θ, s·(1 − cos θ)/θ, θ),  with series near θ = 0.
//
// Pose2 composition (the pose of a delta is relative to the start of the delta):
//   (p, R) ∘ (δp, δR) = (p + R δp, R δR);  ⊞ is the same operation, ⊟ its inverse.
//
// WARNING
//  * Angles accumulate in SO2 (unit complex), so a delta of several turns is seen modulo 2π.
#pragma once

#include <wolfpack/lie/detail/math.hpp>
#include <wolfpack/motion/pose_types.hpp>

#include <Eigen/Core>

#include <cmath>

namespace wolfpack::motion {

template <class S>
struct PlanarKinematics {
  using Vec2 = Eigen::Matrix<S, 2, 1>;
  using Mat2 = Eigen::Matrix<S, 2, 2>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;

  /// (p, R) ∘ (δp, δR);  J_A = [I, R S δp; 0, 1],  J_B = diag(R, 1),  S = [0 −1; 1 0].
  static Pose2<S> compose(const Pose2<S>& A, const Pose2<S>& B, Mat3* J_A = nullptr, Mat3* J_B = nullptr) {
    const Mat2 R = A.R.rotation();
    const Vec2 Rdp = R * B.p;
    if (J_A) {
      J_A->setIdentity();
      J_A->template block<2, 1>(0, 2) = Vec2(-Rdp.y(), Rdp.x());  // R S δp = S R δp in 2D
    }
    if (J_B) {
      J_B->setIdentity();
      J_B->template block<2, 2>(0, 0) = R;
    }
    return Pose2<S>(A.p + Rdp, A.R.compose(B.R));
  }

  /// (R_iᵀ(p_j − p_i), R_iᵀR_j);  J_i = [−R_iᵀ, −S Δp; 0, −1],  J_j = diag(R_iᵀ, 1).
  static Pose2<S> between(const Pose2<S>& x_i, const Pose2<S>& x_j, Mat3* J_i = nullptr, Mat3* J_j = nullptr) {
    const Mat2 Rt = x_i.R.rotation().transpose();
    const Pose2<S> D(Rt * (x_j.p - x_i.p), x_i.R.between(x_j.R));
    if (J_i) {
      J_i->setZero();
      J_i->template block<2, 2>(0, 0) = -Rt;
      J_i->template block<2, 1>(0, 2) = Vec2(D.p.y(), -D.p.x());  // −S Δp
      (*J_i)(2, 2) = S(-1);
    }
    if (J_j) {
      J_j->setIdentity();
      J_j->template block<2, 2>(0, 0) = Rt;
    }
    return D;
  }

  /// The constant-curvature displacement of length s turning θ; J_out_in (3×2) w.r.t. (s, θ).
  static Pose2<S> arc(S s, S th, Eigen::Matrix<S, 3, 2>* J_out_in = nullptr) {
    using std::cos;
    using std::sin;
    S s1, s2, ds1, ds2;  // sinθ/θ, (1−cosθ)/θ and their derivatives in θ
    const S th2 = th * th;
    if (th2 < lie::detail::seriesThresholdSq<S>()) {
      s1 = lie::detail::horner(th2, {1., -1. / 6, 1. / 120, -1. / 5040, 1. / 362880});
      s2 = th * lie::detail::horner(th2, {1. / 2, -1. / 24, 1. / 720, -1. / 40320, 1. / 3628800});
      ds1 = th * lie::detail::horner(th2, {-1. / 3, 1. / 30, -1. / 840, 1. / 45360, -1. / 3991680});
      ds2 = lie::detail::horner(th2, {1. / 2, -1. / 8, 1. / 144, -1. / 5760, 1. / 403200});
    } else {
      const S c = cos(th), sn = sin(th);
      s1 = sn / th;
      s2 = (S(1) - c) / th;
      ds1 = (th * c - sn) / th2;
      ds2 = (th * sn - S(1) + c) / th2;
    }
    if (J_out_in) {
      *J_out_in << s1, s * ds1, s2, s * ds2, S(0), S(1);
    }
    return Pose2<S>(Vec2(s * s1, s * s2), lie::SO2<S>(th));
  }
};

}  // namespace wolfpack::motion
