// wolfpack/plugins/gnss/fix_factor.hpp — a GNSS position fix as a factor on a frame's P and O and the
// antenna's lever arm.
//
// What: gnss::FixFactor is the residual of one position fix z (the antenna position, in the local ENU
// frame of geodetic.hpp, which is the problem's world frame) against the frame's position p_w_b,
// orientation R_w_b and the antenna's position in the body p_b_a (the sensor's ExtrinsicP):
//     r = W (p_w_b + R_w_b p_b_a − z),      WᵀW = Σ⁻¹ (Σ the fix covariance, ENU, m²).
// Tangent Jacobians, right convention (docs/conventions.md: R ⊕ δθ = R Exp(δθ)):
//     J_r_p = W,   J_r_q = −W R [p_b_a]×,   J_r_l = W R.
// It is a wolfpack factor (factor/factor.hpp): FactorOn<Space3d, 3, FrameBlock<P>, FrameBlock<O>,
// SensorBlock<ExtrinsicP>>, so the Ceres adapter takes it as is (CostFunctionOf<FixFactor>).
//
// Minimal use:
//   const gnss::LocalEnu enu(origin);                                   // geodetic.hpp
//   auto f = gnss::FixFactor::fromCovariance(enu.toEnu(fix), cov_enu);  // std::nullopt: cov not SPD
//   gnss::FixFactor::Residual r; gnss::FixFactor::Jacobian<lie::SO3d> J_q;
//   (*f)(lie::Map<const lie::R3d>(p), lie::Map<const lie::SO3d>(q), lie::Map<const lie::R3d>(lever), r, nullptr,
//        &J_q, nullptr);                                                // p, q, lever: the blocks' storage
//   problem.AddResidualBlock(new ceres_backend::CostFunctionOf<gnss::FixFactor>(*f), loss, p, q, lever);
//
// Invariants
//  * sqrt_info is LOWER triangular: W = L⁻¹ with Σ = L Lᵀ (Cholesky), as the motion factors'
//    (sqrtInformation, factor/factor.hpp); any W with WᵀW = Σ⁻¹ gives the same cost, so a user may set
//    an upper-triangular or full one directly.
//  * residual() is generic on the scalar (double, ceres::Jet); operator() evaluates the same
//    arithmetic (bit for bit, with or without Jacobians), adds the analytic Jacobians and returns
//    false only for a non-finite residual.
//  * No allocation, no exceptions, no iostream.
//
// WARNING
//  * z is the ANTENNA's position, not the body's: with a nonzero lever arm the body is at
//    z − R_w_b p_b_a. Fix the ExtrinsicP block (or give it a prior) unless the trajectory excites
//    rotation enough to observe it — with constant heading the lever arm and p are not separable.
//  * The world frame must BE the ENU frame the fixes were converted into (one LocalEnu origin for
//    the whole run). A world frame of another heading (e.g. an IMU-initialized one) needs an
//    estimated ENU↔world rotation, which this factor does not have.
//  * Receivers report NED or ENU covariances, sometimes as standard deviations: convert to an ENU
//    covariance in m² first (NED → ENU swaps the first two axes and negates the third).
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/lie/rn.hpp>
#include <wolfpack/lie/so3.hpp>
#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/state/space.hpp>
#include <wolfpack/state/state_key.hpp>

#include <Eigen/Core>

#include <cmath>
#include <optional>

namespace wolfpack::gnss {

struct FixFactor : FactorOn<Space3d, 3, FrameBlock<key::P>, FrameBlock<key::O>, SensorBlock<key::ExtrinsicP>> {
  static constexpr meta::FixedString kName{"GnssFix"};

  Eigen::Vector3d z = Eigen::Vector3d::Zero();                  ///< antenna position fix, local ENU [m]
  Eigen::Matrix3d sqrt_info = Eigen::Matrix3d::Identity();      ///< W, WᵀW = Σ⁻¹ (lower triangular from fromCovariance)

  /// The factor of fix z with covariance cov (ENU, m²); std::nullopt if cov is not SPD.
  static std::optional<FixFactor> fromCovariance(const Eigen::Vector3d& z, const Eigen::Matrix3d& cov) {
    const auto W = sqrtInformation(cov);  // factor/factor.hpp
    if (!W) return std::nullopt;
    FixFactor f;
    f.z = z;
    f.sqrt_info = *W;
    return f;
  }

  /// W (p + R l − z) for any scalar T (double, ceres::Jet).
  template <class T>
  Eigen::Matrix<T, 3, 1> residual(const Eigen::Matrix<T, 3, 1>& p_w_b, const lie::SO3<T>& R_w_b,
                                  const Eigen::Matrix<T, 3, 1>& p_b_a) const {
    const Eigen::Matrix<T, 3, 3> R = R_w_b.rotation();
    const Eigen::Matrix<T, 3, 1> e = p_w_b + R * p_b_a - z.cast<T>();
    return sqrt_info.cast<T>() * e;
  }

  bool operator()(const lie::Map<const lie::R3d>& p, const lie::Map<const lie::SO3d>& q,
                  const lie::Map<const lie::R3d>& lever, Residual& r, Jacobian<lie::R3d>* J_p,
                  Jacobian<lie::SO3d>* J_q, Jacobian<lie::R3d>* J_l) const {
    // The same arithmetic as residual<double>(), whichever Jacobians are asked for: the residual
    // does not change by a bit with the request.
    const Eigen::Matrix3d R = q.rotation();
    const Eigen::Vector3d p_b_a = lever.coeffs();
    const Eigen::Vector3d e = p.coeffs() + R * p_b_a - z;
    r = sqrt_info * e;
    if (J_p) *J_p = sqrt_info;
    if (J_q) *J_q = -(sqrt_info * R) * lie::SO3d::hat(p_b_a);  // d(R Exp(δθ) l)/dδθ = −R [l]×
    if (J_l) *J_l = sqrt_info * R;
    return r.allFinite();
  }
};

}  // namespace wolfpack::gnss
