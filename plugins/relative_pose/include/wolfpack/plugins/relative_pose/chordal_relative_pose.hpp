// wolfpack/plugins/relative_pose/chordal_relative_pose.hpp — a relative pose with SE-Sync's isotropic
// chordal cost: the objective whose global optimum SE-Sync certifies (Rosen et al., IJRR 2019).
//
// What: ChordalRelativePose<Space> constrains frame i (p_i, R_i) and frame j (p_j, R_j) with a
// measurement (z_p, R_z) of frame j in frame i, and isotropic weights τ (translation) and κ
// (rotation):
//   r = [ √τ (R_iᵀ (p_j − p_i) − z_p) ;  √κ vec(R_iᵀ R_j − R_z) ]
// so that ‖r‖² = τ‖t_j − t_i − R_i z_p‖² + κ‖R_j − R_i R_z‖²_F, one term of SE-Sync's cost (R_i is
// orthogonal). The rotation residual is the chordal (Frobenius) distance, d² entries, not Log: the
// cost is then exactly the one whose optimum SE-Sync publishes, and a solver that reaches it can be
// checked against those figures digit for digit. Tangent Jacobians (right convention): R Exp(δ) moves
// R_iᵀ R_j by −Ĝ_k D on i's side and D Ĝ_k on j's, with Ĝ_k the generators.
//
// Minimal use:
//   ChordalRelativePose<Space2d> f(z_p, lie::SO2d(z_th), std::sqrt(tau), std::sqrt(kappa));
//   Eigen::Matrix<double, 6, 1> r = f.residual(p_i, R_i, p_j, R_j);   // zero at the truth; any scalar
//   // its weights from a g2o edge: pose_graph::isotropicWeights() (pose_graph.hpp)
//
// Invariants: Blocks = (FrameBlock<P, 0>, FrameBlock<O, 0>, FrameBlock<P, 1>, FrameBlock<O, 1>), frame 0
// the measuring frame i (it need not be the older); kResidualDim = d + d² (6 in 2D, 12 in 3D).
//
// WARNING: a full information matrix is not representable here (that is RelativePose's job): the
// weights are SE-Sync's isotropic reduction of it, so this factor's optimum differs from g2o's χ²
// optimum by design.
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/lie/rn.hpp>
#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/state/space.hpp>
#include <wolfpack/state/state_key.hpp>

#include <Eigen/Core>

#include <type_traits>

namespace wolfpack {

template <class Space>
struct ChordalRelativePose
    : FactorOn<Space, Space::kDim + Space::kDim * Space::kDim, FrameBlock<key::P, 0>, FrameBlock<key::O, 0>,
               FrameBlock<key::P, 1>, FrameBlock<key::O, 1>> {
  using Base = FactorOn<Space, Space::kDim + Space::kDim * Space::kDim, FrameBlock<key::P, 0>, FrameBlock<key::O, 0>,
                        FrameBlock<key::P, 1>, FrameBlock<key::O, 1>>;
  using typename Base::Residual;
  template <class G>
  using Jacobian = typename Base::template Jacobian<G>;
  static constexpr meta::FixedString kName{"ChordalRelativePose"};
  static constexpr int kDim = Space::kDim;
  static constexpr int kR = Base::kResidualDim;
  using PGroup = KeyGroup<key::P, Space>;
  using OGroup = KeyGroup<key::O, Space>;
  static constexpr int kRotDim = OGroup::kTangentDim;
  template <class T>
  using OGroupOf = typename key::O::template Group<T, kDim>;
  template <class T>
  using JP = std::type_identity_t<Eigen::Matrix<T, kR, kDim>>;
  template <class T>
  using JO = std::type_identity_t<Eigen::Matrix<T, kR, kRotDim>>;
  using Mat = Eigen::Matrix<double, kDim, kDim>;

  Eigen::Matrix<double, kDim, 1> z_p = Eigen::Matrix<double, kDim, 1>::Zero();  ///< p of frame j in frame i
  Mat R_z = Mat::Identity();                                                    ///< R of frame j in frame i
  double sqrt_tau = 1.0, sqrt_kappa = 1.0;

  ChordalRelativePose() = default;
  ChordalRelativePose(const Eigen::Matrix<double, kDim, 1>& p, const OGroup& R, double sqrt_tau_, double sqrt_kappa_)
      : z_p(p), R_z(R.rotation()), sqrt_tau(sqrt_tau_), sqrt_kappa(sqrt_kappa_) {}

  /// Ĝ_k, the k-th generator of so(d) (2D: the one, [[0, −1], [1, 0]]).
  template <class T>
  static Eigen::Matrix<T, kDim, kDim> generator(int k) {
    Eigen::Matrix<T, kDim, kDim> G = Eigen::Matrix<T, kDim, kDim>::Zero();
    if constexpr (kDim == 2) {
      G(0, 1) = T(-1);
      G(1, 0) = T(1);
    } else {
      const int a = (k + 1) % 3, b = (k + 2) % 3;  // [e_k]×
      G(b, a) = T(1);
      G(a, b) = T(-1);
    }
    return G;
  }

  /// r on any scalar, with d r/dτ for each non-null pointer.
  template <class T>
  bool evaluate(const lie::Rn<T, kDim>& p_i, const OGroupOf<T>& o_i, const lie::Rn<T, kDim>& p_j,
                const OGroupOf<T>& o_j, Eigen::Matrix<T, kR, 1>& r, JP<T>* J_r_pi = nullptr, JO<T>* J_r_oi = nullptr,
                JP<T>* J_r_pj = nullptr, JO<T>* J_r_oj = nullptr) const {
    using M = Eigen::Matrix<T, kDim, kDim>;
    const M Ri_t = o_i.rotation().transpose();
    const M D = Ri_t * o_j.rotation();
    const Eigen::Matrix<T, kDim, 1> q = Ri_t * (p_j.coeffs() - p_i.coeffs());
    const T st(sqrt_tau), sk(sqrt_kappa);
    r.template head<kDim>() = st * (q - z_p.template cast<T>());
    const M E = sk * (D - R_z.template cast<T>());
    r.template tail<kDim * kDim>() = Eigen::Map<const Eigen::Matrix<T, kDim * kDim, 1>>(E.data());
    if (J_r_pi) {
      J_r_pi->setZero();
      J_r_pi->template topRows<kDim>() = -st * Ri_t;
    }
    if (J_r_pj) {
      J_r_pj->setZero();
      J_r_pj->template topRows<kDim>() = st * Ri_t;
    }
    for (int k = 0; k < kRotDim; ++k) {
      const M G = generator<T>(k);
      if (J_r_oi) {
        const M dD = -sk * (G * D);
        J_r_oi->col(k).template head<kDim>() = -st * (G * q);
        J_r_oi->col(k).template tail<kDim * kDim>() = Eigen::Map<const Eigen::Matrix<T, kDim * kDim, 1>>(dD.data());
      }
      if (J_r_oj) {
        const M dD = sk * (D * G);
        J_r_oj->col(k).template head<kDim>().setZero();
        J_r_oj->col(k).template tail<kDim * kDim>() = Eigen::Map<const Eigen::Matrix<T, kDim * kDim, 1>>(dD.data());
      }
    }
    return true;
  }

  template <class T>
  Eigen::Matrix<T, kR, 1> residual(const lie::Rn<T, kDim>& p_i, const OGroupOf<T>& o_i, const lie::Rn<T, kDim>& p_j,
                                   const OGroupOf<T>& o_j) const {
    Eigen::Matrix<T, kR, 1> r;
    (void)evaluate(p_i, o_i, p_j, o_j, r);
    return r;
  }

  bool operator()(const lie::Map<const PGroup>& p_i, const lie::Map<const OGroup>& o_i,
                  const lie::Map<const PGroup>& p_j, const lie::Map<const OGroup>& o_j, Residual& r,
                  Jacobian<PGroup>* J_pi, Jacobian<OGroup>* J_oi, Jacobian<PGroup>* J_pj, Jacobian<OGroup>* J_oj) const {
    return evaluate(PGroup(p_i), OGroup(o_i), PGroup(p_j), OGroup(o_j), r, J_pi, J_oi, J_pj, J_oj);
  }
};

}  // namespace wolfpack
