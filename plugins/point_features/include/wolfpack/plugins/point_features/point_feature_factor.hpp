// wolfpack/plugins/point_features/point_feature_factor.hpp — one point seen from two frames: the
// feature-to-feature factor of a tracked point (no landmark).
//
// What: PointFeature<Space> constrains frame i (p_i, R_i) and a later frame j (p_j, R_j) with one
// track: the same world point seen at z_i in frame i and at z_j in frame j (body frames):
//   r = W · ( R_jᵀ (R_i z_i + p_i − p_j) − z_j )
// i.e. z_i carried into the world by frame i, then into frame j, compared with z_j. W = sqrt_info
// (Wᵀ W = Σ⁻¹); the tangent Jacobians of r w.r.t. the four blocks (right convention) are chained
// from lie/'s act() and inverse() Jacobians. PointFeature2d = PointFeature<Space2d>.
//
// Minimal use:
//   const auto W = sqrtInformation(Eigen::Matrix2d(Sigma_i + Sigma_j));      // factor/factor.hpp
//   PointFeature2d f(z_i, z_j, *W);
//   Eigen::Vector2d r = f.residual(p_i, R_i, p_j, R_j);        // zero at the truth; any scalar
//   // Ceres: ceres_backend::CostFunctionOf<PointFeature2d> (solver/ceres/cost_function.hpp)
//
// Invariants: Blocks = (FrameBlock<P, 0>, FrameBlock<O, 0>, FrameBlock<P, 1>, FrameBlock<O, 1>), frame 0
// the older (i); kResidualDim = kDim. Always evaluable.
//
// WARNING
//  * One factor constrains the relative pose along two directions only: a relative pose needs two
//    tracks or more (three in 3D, not collinear with the motion).
//  * The residual is in frame j: the noise of z_i enters rotated by R_jᵀR_i, so Σ_i + Σ_j is exact
//    for isotropic Σ_i only.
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
struct PointFeature : FactorOn<Space, Space::kDim, FrameBlock<key::P, 0>, FrameBlock<key::O, 0>, FrameBlock<key::P, 1>,
                               FrameBlock<key::O, 1>> {
  using Base = FactorOn<Space, Space::kDim, FrameBlock<key::P, 0>, FrameBlock<key::O, 0>, FrameBlock<key::P, 1>,
                        FrameBlock<key::O, 1>>;
  using typename Base::Residual;
  template <class G>
  using Jacobian = typename Base::template Jacobian<G>;
  static constexpr meta::FixedString kName{"PointFeature"};
  static constexpr int kDim = Space::kDim;
  using PGroup = KeyGroup<key::P, Space>;
  using OGroup = KeyGroup<key::O, Space>;
  static constexpr int kRotDim = OGroup::kTangentDim;
  template <class T>
  using OGroupOf = typename key::O::template Group<T, kDim>;
  template <class T>
  using Vec = Eigen::Matrix<T, kDim, 1>;
  template <class T>
  using JP = std::type_identity_t<Eigen::Matrix<T, kDim, kDim>>;
  template <class T>
  using JO = std::type_identity_t<Eigen::Matrix<T, kDim, kRotDim>>;

  Vec<double> z_i = Vec<double>::Zero();  ///< the point in frame i
  Vec<double> z_j = Vec<double>::Zero();  ///< the point in frame j
  Eigen::Matrix<double, kDim, kDim> sqrt_info = Eigen::Matrix<double, kDim, kDim>::Identity();  ///< W

  PointFeature() = default;
  PointFeature(const Vec<double>& zi, const Vec<double>& zj, const Eigen::Matrix<double, kDim, kDim>& W)
      : z_i(zi), z_j(zj), sqrt_info(W) {}

  template <class T>
  bool evaluate(const lie::Rn<T, kDim>& p_i, const OGroupOf<T>& o_i, const lie::Rn<T, kDim>& p_j,
                const OGroupOf<T>& o_j, Vec<T>& r, JP<T>* J_r_pi = nullptr, JO<T>* J_r_oi = nullptr,
                JP<T>* J_r_pj = nullptr, JO<T>* J_r_oj = nullptr) const {
    using Rot = OGroupOf<T>;
    const bool want = J_r_pi || J_r_oi || J_r_pj || J_r_oj;
    Eigen::Matrix<T, kDim, kRotDim> J_a_oi, J_q_inv;
    Eigen::Matrix<T, kDim, kDim> J_q_w;
    typename Rot::Jacobian J_inv_oj;
    // a = R_i z_i, w = a + p_i − p_j (the point relative to frame j, in the world), q = R_j⁻¹ w.
    const Vec<T> a = o_i.act(z_i.template cast<T>(), want ? &J_a_oi : nullptr);
    const Vec<T> w = a + p_i.coeffs() - p_j.coeffs();
    const Rot o_j_inv = o_j.inverse(want ? &J_inv_oj : nullptr);
    const Vec<T> q = o_j_inv.act(w, want ? &J_q_inv : nullptr, want ? &J_q_w : nullptr);
    const Eigen::Matrix<T, kDim, kDim> W = sqrt_info.template cast<T>();
    r = W * (q - z_j.template cast<T>());
    if (!want) return true;
    const Eigen::Matrix<T, kDim, kDim> J_r_w = W * J_q_w;
    if (J_r_pi) *J_r_pi = J_r_w;
    if (J_r_pj) *J_r_pj = -J_r_w;
    if (J_r_oi) *J_r_oi = J_r_w * J_a_oi;
    if (J_r_oj) *J_r_oj = W * J_q_inv * J_inv_oj;
    return true;
  }

  template <class T>
  Vec<T> residual(const lie::Rn<T, kDim>& p_i, const OGroupOf<T>& o_i, const lie::Rn<T, kDim>& p_j,
                  const OGroupOf<T>& o_j) const {
    Vec<T> r;
    (void)evaluate(p_i, o_i, p_j, o_j, r);
    return r;
  }

  bool operator()(const lie::Map<const PGroup>& p_i, const lie::Map<const OGroup>& o_i,
                  const lie::Map<const PGroup>& p_j, const lie::Map<const OGroup>& o_j, Residual& r,
                  Jacobian<PGroup>* J_pi, Jacobian<OGroup>* J_oi, Jacobian<PGroup>* J_pj, Jacobian<OGroup>* J_oj) const {
    return evaluate(PGroup(p_i), OGroup(o_i), PGroup(p_j), OGroup(o_j), r, J_pi, J_oi, J_pj, J_oj);
  }
};

using PointFeature2d = PointFeature<Space2d>;

}  // namespace wolfpack
