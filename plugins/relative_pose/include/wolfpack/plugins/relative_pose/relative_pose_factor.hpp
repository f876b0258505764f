// wolfpack/plugins/relative_pose/relative_pose_factor.hpp — a measured relative pose between two
// frames (a loop closure, a scan match), in 2D and 3D.
//
// What: RelativePose<Space> constrains frame i (p_i, R_i) and a later frame j (p_j, R_j) with a
// measurement (z_p, R_z) of frame j in frame i:
//   r = W · [ R_iᵀ (p_j − p_i) − z_p ;  Log(R_zᵀ R_iᵀ R_j) ]
// with W = sqrt_info (Wᵀ W = Σ⁻¹, rows (position; rotation)) and the tangent Jacobians of r w.r.t.
// the four blocks (right convention, docs/conventions.md), chained from lie/'s inverse(), act(),
// compose() and minus() Jacobians. relative_pose::relativePose() is the same expression without a
// measurement (z = identity, W = I): the relative pose of two poses and its Jacobians, which a
// policy uses to compose measurements and propagate their covariance.
//
// Minimal use:
//   const auto W = sqrtInformation(Eigen::Matrix3d(Eigen::Vector3d(1e-4, 1e-4, 1e-6).asDiagonal()));
//   RelativePose<Space2d> f(z_p, lie::SO2d(z_th), *W);           // frame j seen from frame i
//   Eigen::Vector3d r = f.residual(p_i, R_i, p_j, R_j);          // zero at the truth; any scalar
//   // Ceres: ceres_backend::CostFunctionOf<RelativePose<Space2d>> (solver/ceres/cost_function.hpp)
//
// Invariants: Blocks = (FrameBlock<P, 0>, FrameBlock<O, 0>, FrameBlock<P, 1>, FrameBlock<O, 1>): frame 0
// is the older frame i, frame 1 the newer j (the tree orders a factor's frames in time);
// kResidualDim = kDim + rotation tangent (3 in 2D, 6 in 3D). Always evaluable.
//
// WARNING
//  * The measurement is frame j in frame i (T_i⁻¹ T_j), not the reverse; Σ and W are ordered
//    (position; rotation), the rotation error in frame j's tangent.
//  * The rotation error wraps at π (2D) / |θ| = π (3D): a measurement more than π off pulls the short way.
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
struct RelativePose : FactorOn<Space, Space::kDim + KeyGroup<key::O, Space>::kTangentDim, FrameBlock<key::P, 0>,
                               FrameBlock<key::O, 0>, FrameBlock<key::P, 1>, FrameBlock<key::O, 1>> {
  using Base = FactorOn<Space, Space::kDim + KeyGroup<key::O, Space>::kTangentDim, FrameBlock<key::P, 0>,
                        FrameBlock<key::O, 0>, FrameBlock<key::P, 1>, FrameBlock<key::O, 1>>;
  using typename Base::Residual;
  template <class G>
  using Jacobian = typename Base::template Jacobian<G>;
  static constexpr meta::FixedString kName{"RelativePose"};
  static constexpr int kDim = Space::kDim;
  static constexpr int kR = Base::kResidualDim;
  using PGroup = KeyGroup<key::P, Space>;  // lie::R2d / R3d
  using OGroup = KeyGroup<key::O, Space>;  // lie::SO2d / SO3d
  static constexpr int kRotDim = OGroup::kTangentDim;
  template <class T>
  using OGroupOf = typename key::O::template Group<T, kDim>;
  template <class T>
  using JP = std::type_identity_t<Eigen::Matrix<T, kR, kDim>>;
  template <class T>
  using JO = std::type_identity_t<Eigen::Matrix<T, kR, kRotDim>>;

  Eigen::Matrix<double, kDim, 1> z_p = Eigen::Matrix<double, kDim, 1>::Zero();  ///< p of frame j in frame i
  OGroup R_z = OGroup::identity();                                                ///< R of frame j in frame i
  Eigen::Matrix<double, kR, kR> sqrt_info = Eigen::Matrix<double, kR, kR>::Identity();  ///< W, rows (p; θ)

  RelativePose() = default;
  RelativePose(const Eigen::Matrix<double, kDim, 1>& p, const OGroup& R, const Eigen::Matrix<double, kR, kR>& W)
      : z_p(p), R_z(R), sqrt_info(W) {}

  /// r on any scalar, with d r/dτ for each non-null pointer.
  template <class T>
  bool evaluate(const lie::Rn<T, kDim>& p_i, const OGroupOf<T>& o_i, const lie::Rn<T, kDim>& p_j,
                const OGroupOf<T>& o_j, Eigen::Matrix<T, kR, 1>& r, JP<T>* J_r_pi = nullptr, JO<T>* J_r_oi = nullptr,
                JP<T>* J_r_pj = nullptr, JO<T>* J_r_oj = nullptr) const {
    using Rot = OGroupOf<T>;
    using JRot = typename Rot::Jacobian;
    const bool want = J_r_pi || J_r_oi || J_r_pj || J_r_oj;
    JRot J_inv_oi, J_d_inv, J_d_oj, J_e_d;
    Eigen::Matrix<T, kDim, kRotDim> J_q_inv;
    Eigen::Matrix<T, kDim, kDim> J_q_dp;
    // q = R_i⁻¹ (p_j − p_i): d(p_j − p_i)/dp_i = −I, /dp_j = I.
    const Rot o_i_inv = o_i.inverse(want ? &J_inv_oi : nullptr);
    const Eigen::Matrix<T, kDim, 1> q =
        o_i_inv.act(Eigen::Matrix<T, kDim, 1>(p_j.coeffs() - p_i.coeffs()), want ? &J_q_inv : nullptr, want ? &J_q_dp : nullptr);
    // D = R_i⁻¹ R_j, e_o = D ⊖ R_z = Log(R_zᵀ D).
    const Rot d = o_i_inv.compose(o_j, want ? &J_d_inv : nullptr, want ? &J_d_oj : nullptr);
    Eigen::Matrix<T, kR, 1> e;
    e << q - z_p.template cast<T>(), d.minus(R_z.template cast<T>(), want ? &J_e_d : nullptr);
    const Eigen::Matrix<T, kR, kR> W = sqrt_info.template cast<T>();
    r = W * e;
    if (!want) return true;
    const auto W_p = W.template leftCols<kDim>();
    const auto W_o = W.template rightCols<kRotDim>();
    if (J_r_pi) *J_r_pi = -W_p * J_q_dp;
    if (J_r_pj) *J_r_pj = W_p * J_q_dp;
    if (J_r_oi) *J_r_oi = (W_p * J_q_inv + W_o * J_e_d * J_d_inv) * J_inv_oi;
    if (J_r_oj) *J_r_oj = W_o * J_e_d * J_d_oj;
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

namespace relative_pose {

/// The relative pose of (p_j, R_j) in (p_i, R_i), [R_iᵀ(p_j − p_i) ; Log(R_iᵀ R_j)], with its
/// Jacobians w.r.t. the four blocks: RelativePose's residual at z = identity, W = I.
template <class Space>
Eigen::Matrix<double, RelativePose<Space>::kR, 1> relativePose(
    const KeyGroup<key::P, Space>& p_i, const KeyGroup<key::O, Space>& o_i, const KeyGroup<key::P, Space>& p_j,
    const KeyGroup<key::O, Space>& o_j, typename RelativePose<Space>::template JP<double>* J_pi = nullptr,
    typename RelativePose<Space>::template JO<double>* J_oi = nullptr,
    typename RelativePose<Space>::template JP<double>* J_pj = nullptr,
    typename RelativePose<Space>::template JO<double>* J_oj = nullptr) {
  Eigen::Matrix<double, RelativePose<Space>::kR, 1> r;
  (void)RelativePose<Space>{}.evaluate(p_i, o_i, p_j, o_j, r, J_pi, J_oi, J_pj, J_oj);
  return r;
}

}  // namespace relative_pose

}  // namespace wolfpack
