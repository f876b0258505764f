// wolfpack/motion/pose_types.hpp — the decoupled manifolds that motion models use for deltas and states.
//
// What: Pose2 (p ∈ ℝ², R ∈ SO2), Pose3 (p ∈ ℝ³, R ∈ SO3) and NavState (p, v ∈ ℝ³, R ∈ SO3). Each is
// a product manifold with a *decoupled* right-plus, the same one the tree's P, V and O state blocks
// use (position and velocity additive, orientation right-multiplied):
//   X ⊕ τ = (p + τ_p, [v + τ_v,] R·Exp(τ_θ)),   Y ⊖ X = (p_Y − p_X, [v_Y − v_X,] Log(R_X⁻¹ R_Y)).
// So the Jacobians a motion model gives with respect to a delta or a state are column blocks that map
// one-to-one onto the solver's parameter blocks.
//
// Minimal use:
//   motion::NavState<double> x = motion::NavState<double>::identity();
//   Eigen::Matrix<double, 9, 1> tau;         // (τ_p, τ_v, τ_θ)
//   tau << 1, 0, 0, 0.5, 0, 0, 0, 0, 0.1;
//   auto y = x.plus(tau);                    // y.minus(x) == tau
//
// Invariants: R holds a unit quaternion / unit complex number (the lie types keep it).
// Tangent order: Pose2 (p 2, θ 1); Pose3 (p 3, θ 3); NavState (p 3, v 3, θ 3).
//
// WARNING:
//   * These are not SE(2)/SE(3): their plus does not couple translation and rotation. Do not mix
//     their tangents with lie::SE3's.
#pragma once

#include <wolfpack/lie/so2.hpp>
#include <wolfpack/lie/so3.hpp>

#include <Eigen/Core>

namespace wolfpack::motion {

namespace detail {
/// Fills the rotation block of a decoupled plus/minus Jacobian; the translation blocks are ±I.
template <class Jac, class RotJac>
inline void setDecoupled(Jac* J, int rot_offset, const RotJac& J_rot, typename Jac::Scalar sign) {
  J->setZero();
  J->diagonal().head(rot_offset).setConstant(sign);
  J->template bottomRightCorner<RotJac::RowsAtCompileTime, RotJac::ColsAtCompileTime>() = J_rot;
}
}  // namespace detail

/// The common operations of a decoupled manifold; Derived lists its parts in `kRotOffset` order.
template <class Derived, class S, int TangentDim, int RotOffset, class Rot>
class Decoupled {
 public:
  using Scalar = S;
  static constexpr int kTangentDim = TangentDim;
  static constexpr int kRotOffset = RotOffset;  // tangent index where the rotation part starts
  using Tangent = Eigen::Matrix<S, kTangentDim, 1>;
  using Jacobian = Eigen::Matrix<S, kTangentDim, kTangentDim>;
  using Rotation = Rot;
  using Group = Derived;  // the value type, as for lie groups (what the Jacobian checker looks for)

  /// X ⊕ τ;  J_out_self = diag(I, Exp(τ_θ)⁻¹ adjoint),  J_out_tau = diag(I, Jr(τ_θ)).
  Derived plus(const Tangent& tau, Jacobian* J_out_self = nullptr, Jacobian* J_out_tau = nullptr) const {
    typename Rot::Jacobian J_r_self, J_r_tau;
    Derived out = self();
    out.linear() += tau.template head<kRotOffset>();
    out.R = self().R.plus(tau.template tail<Rot::kTangentDim>(), J_out_self ? &J_r_self : nullptr,
                          J_out_tau ? &J_r_tau : nullptr);
    if (J_out_self) detail::setDecoupled(J_out_self, kRotOffset, J_r_self, S(1));
    if (J_out_tau) detail::setDecoupled(J_out_tau, kRotOffset, J_r_tau, S(1));
    return out;
  }

  /// X ⊖ Y;  J_out_self = diag(I, Jr⁻¹(τ_θ)),  J_out_other = diag(−I, −Jl⁻¹(τ_θ)).
  Tangent minus(const Derived& other, Jacobian* J_out_self = nullptr, Jacobian* J_out_other = nullptr) const {
    typename Rot::Jacobian J_r_self, J_r_other;
    Tangent tau;
    tau.template head<kRotOffset>() = self().linear() - other.linear();
    tau.template tail<Rot::kTangentDim>() =
        self().R.minus(other.R, J_out_self ? &J_r_self : nullptr, J_out_other ? &J_r_other : nullptr);
    if (J_out_self) detail::setDecoupled(J_out_self, kRotOffset, J_r_self, S(1));
    if (J_out_other) detail::setDecoupled(J_out_other, kRotOffset, J_r_other, S(-1));
    return tau;
  }

  bool isApprox(const Derived& other, const S& prec = Eigen::NumTraits<S>::dummy_precision()) const {
    return minus(other).squaredNorm() <= prec * prec;
  }

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
};

/// Planar pose: tangent (p_x, p_y, θ).
template <class S>
struct Pose2 : Decoupled<Pose2<S>, S, 3, 2, lie::SO2<S>> {
  Eigen::Matrix<S, 2, 1> p = Eigen::Matrix<S, 2, 1>::Zero();
  lie::SO2<S> R;

  Pose2() = default;
  Pose2(const Eigen::Matrix<S, 2, 1>& p_, const lie::SO2<S>& R_) : p(p_), R(R_) {}
  static Pose2 identity() { return Pose2(); }
  auto& linear() { return p; }
  const auto& linear() const { return p; }
  template <class T>
  Pose2<T> cast() const { return Pose2<T>(p.template cast<T>(), R.template cast<T>()); }
};

/// 3D pose: tangent (p 3, θ 3).
template <class S>
struct Pose3 : Decoupled<Pose3<S>, S, 6, 3, lie::SO3<S>> {
  Eigen::Matrix<S, 3, 1> p = Eigen::Matrix<S, 3, 1>::Zero();
  lie::SO3<S> R;

  Pose3() = default;
  Pose3(const Eigen::Matrix<S, 3, 1>& p_, const lie::SO3<S>& R_) : p(p_), R(R_) {}
  static Pose3 identity() { return Pose3(); }
  auto& linear() { return p; }
  const auto& linear() const { return p; }
  template <class T>
  Pose3<T> cast() const { return Pose3<T>(p.template cast<T>(), R.template cast<T>()); }
};

/// Position, velocity and orientation (an IMU state, or an IMU delta Δp, Δv, ΔR): tangent (p, v, θ).
template <class S>
struct NavState : Decoupled<NavState<S>, S, 9, 6, lie::SO3<S>> {
  // p and v side by side so that linear() is one 6-vector view.
  Eigen::Matrix<S, 6, 1> pv = Eigen::Matrix<S, 6, 1>::Zero();
  lie::SO3<S> R;

  NavState() = default;
  NavState(const Eigen::Matrix<S, 3, 1>& p_, const Eigen::Matrix<S, 3, 1>& v_, const lie::SO3<S>& R_) : R(R_) {
    // Fixed-size halves, not `pv << p_, v_`: the comma initializer's dynamic block made GCC 12 -O3 see a
    // 4-float packet load from a 3-float vector (a false -Warray-bounds, an error under -Werror).
    pv.template head<3>() = p_;
    pv.template tail<3>() = v_;
  }
  static NavState identity() { return NavState(); }
  auto p() { return pv.template head<3>(); }
  auto p() const { return pv.template head<3>(); }
  auto v() { return pv.template tail<3>(); }
  auto v() const { return pv.template tail<3>(); }
  auto& linear() { return pv; }
  const auto& linear() const { return pv; }
  template <class T>
  NavState<T> cast() const {
    NavState<T> out;
    out.pv = pv.template cast<T>();
    out.R = R.template cast<T>();
    return out;
  }
};

}  // namespace wolfpack::motion
