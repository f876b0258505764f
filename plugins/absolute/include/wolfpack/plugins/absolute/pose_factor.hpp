// wolfpack/plugins/absolute/pose_factor.hpp — absolute (prior or GNSS-like) measurements of a frame's
// position, or of its whole pose, in the world frame, in 2D and 3D.
//
// What: two factors on a frame's P and O blocks (factor/factor.hpp), for Space2d and Space3d:
//   AbsolutePose<Space>      blocks (P, O), residual dimension 3 (2D) / 6 (3D):
//                            r = W · [ p − p_meas ; R ⊖ R_meas ],  R ⊖ R_meas = Log(R_meas⁻¹ R)
//                            J_r_p = W·[I ; 0],  J_r_o = W·[0 ; Jr⁻¹(R ⊖ R_meas)]
//   AbsolutePosition<Space>  block P, residual dimension 2 / 3:  r = W · (p − z),  J_r_p = W
// with W = sqrt_info (Wᵀ W = Σ⁻¹). The rotation error and its Jacobian are lie/'s minus().
// Each has evaluate<T>() on any scalar (double, ceres::Jet) and the solver's operator().
//
// Minimal use:
//   AbsolutePose<Space3d> prior(p_w_b, R_w_b, W);               // W: 6×6, rows (p; θ)
//   Eigen::Matrix<double, 6, 1> r = prior.residual(p, R);      // zero at (p_w_b, R_w_b)
//   AbsolutePosition<Space2d> fix(Eigen::Vector2d(x, y), W2);
//   // Ceres: ceres_backend::CostFunctionOf<AbsolutePose<Space3d>> (solver/ceres/cost_function.hpp)
//
// Invariants: Blocks = (FrameBlock<P>[, FrameBlock<O>]); residual rows are position first
// (Space::kDim), then rotation (1 in 2D, 3 in 3D); the Jacobian columns follow each block's tangent.
// Both are always evaluable (operator() returns true).
//
// WARNING
//  * Σ and W of AbsolutePose are ordered (position; rotation), with the rotation error in the
//    frame's own (body) tangent, as the right convention has it — not a world-frame angle error.
//  * The rotation error wraps at π: a prior more than π away from the estimate pulls the short way.
//  * A pose prior fixes the gauge of a problem; one prior per problem is the usual case.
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
struct AbsolutePose
    : FactorOn<Space, Space::kDim + KeyGroup<key::O, Space>::kTangentDim, FrameBlock<key::P>, FrameBlock<key::O>> {
  using Base =
      FactorOn<Space, Space::kDim + KeyGroup<key::O, Space>::kTangentDim, FrameBlock<key::P>, FrameBlock<key::O>>;
  using typename Base::Residual;
  template <class G>
  using Jacobian = typename Base::template Jacobian<G>;
  static constexpr meta::FixedString kName{"AbsolutePose"};
  static constexpr int kDim = Space::kDim;
  static constexpr int kR = Base::kResidualDim;
  using PGroup = KeyGroup<key::P, Space>;  // lie::R2d / R3d
  using OGroup = KeyGroup<key::O, Space>;  // lie::SO2d / SO3d
  static constexpr int kRotDim = OGroup::kTangentDim;
  template <class T>
  using OGroupOf = typename key::O::template Group<T, kDim>;

  Eigen::Matrix<double, kDim, 1> p_meas = Eigen::Matrix<double, kDim, 1>::Zero();  ///< p_w_b measured
  OGroup R_meas = OGroup::identity();                                                ///< R_w_b measured
  Eigen::Matrix<double, kR, kR> sqrt_info = Eigen::Matrix<double, kR, kR>::Identity();  ///< W, rows (p; θ)

  AbsolutePose() = default;
  AbsolutePose(const Eigen::Matrix<double, kDim, 1>& p, const OGroup& R, const Eigen::Matrix<double, kR, kR>& W)
      : p_meas(p), R_meas(R), sqrt_info(W) {}

  /// r on any scalar, with d r/dτ for each non-null pointer.
  template <class T>
  bool evaluate(const lie::Rn<T, kDim>& p, const OGroupOf<T>& o, Eigen::Matrix<T, kR, 1>& r,
                std::type_identity_t<Eigen::Matrix<T, kR, kDim>>* J_r_p = nullptr,
                std::type_identity_t<Eigen::Matrix<T, kR, kRotDim>>* J_r_o = nullptr) const {
    typename OGroupOf<T>::Jacobian J_e_o;
    Eigen::Matrix<T, kR, 1> e;
    e << p.coeffs() - p_meas.template cast<T>(), o.minus(R_meas.template cast<T>(), J_r_o ? &J_e_o : nullptr);
    const Eigen::Matrix<T, kR, kR> W = sqrt_info.template cast<T>();
    r = W * e;
    if (J_r_p) *J_r_p = W.template leftCols<kDim>();
    if (J_r_o) *J_r_o = W.template rightCols<kRotDim>() * J_e_o;
    return true;
  }

  template <class T>
  Eigen::Matrix<T, kR, 1> residual(const lie::Rn<T, kDim>& p, const OGroupOf<T>& o) const {
    Eigen::Matrix<T, kR, 1> r;
    (void)evaluate(p, o, r);
    return r;
  }

  bool operator()(const lie::Map<const PGroup>& p, const lie::Map<const OGroup>& o, Residual& r,
                  Jacobian<PGroup>* J_p, Jacobian<OGroup>* J_o) const {
    return evaluate(PGroup(p), OGroup(o), r, J_p, J_o);
  }
};

template <class Space>
struct AbsolutePosition : FactorOn<Space, Space::kDim, FrameBlock<key::P>> {
  using Base = FactorOn<Space, Space::kDim, FrameBlock<key::P>>;
  using typename Base::Residual;
  template <class G>
  using Jacobian = typename Base::template Jacobian<G>;
  static constexpr meta::FixedString kName{"AbsolutePosition"};
  static constexpr int kDim = Space::kDim;
  using PGroup = KeyGroup<key::P, Space>;

  Eigen::Matrix<double, kDim, 1> z = Eigen::Matrix<double, kDim, 1>::Zero();                ///< p_w_b measured
  Eigen::Matrix<double, kDim, kDim> sqrt_info = Eigen::Matrix<double, kDim, kDim>::Identity();  ///< W

  AbsolutePosition() = default;
  AbsolutePosition(const Eigen::Matrix<double, kDim, 1>& p, const Eigen::Matrix<double, kDim, kDim>& W)
      : z(p), sqrt_info(W) {}

  template <class T>
  bool evaluate(const lie::Rn<T, kDim>& p, Eigen::Matrix<T, kDim, 1>& r,
                std::type_identity_t<Eigen::Matrix<T, kDim, kDim>>* J_r_p = nullptr) const {
    const Eigen::Matrix<T, kDim, kDim> W = sqrt_info.template cast<T>();
    r = W * (p.coeffs() - z.template cast<T>());
    if (J_r_p) *J_r_p = W;
    return true;
  }

  template <class T>
  Eigen::Matrix<T, kDim, 1> residual(const lie::Rn<T, kDim>& p) const {
    Eigen::Matrix<T, kDim, 1> r;
    (void)evaluate(p, r);
    return r;
  }

  bool operator()(const lie::Map<const PGroup>& p, Residual& r, Jacobian<PGroup>* J_p) const {
    return evaluate(PGroup(p), r, J_p);
  }
};

}  // namespace wolfpack
