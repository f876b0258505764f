// wolfpack/plugins/range_bearing/range_bearing_factor.hpp — the 2D range-and-bearing factor between a
// frame, the sensor's mounting and a point landmark; its inverse model; the square-root information.
//
// What: RangeBearing2d constrains the frame pose (p, R) = (p_w_b, R_w_b), the sensor extrinsics
// (p_s, R_s) = (p_b_s, R_b_s) and a PointLandmark2d l = p_w_l with one measurement
// z = (range, bearing) of the landmark in the sensor frame:
//   l_s = R_s⁻¹ (R⁻¹ (l − p) − p_s)                         the landmark in the sensor frame
//   h   = [ |l_s| ; atan2(l_s.y, l_s.x) ]                   the predicted measurement
//   r   = W · [ |l_s| − z_range ; Exp(h_bearing) ⊖ Exp(z_bearing) ]    (bearing error in (−π, π])
// with W = sqrt_info (Wᵀ W = Σ⁻¹) and the tangent Jacobians of r w.r.t. every block (right
// convention, docs/conventions.md), chained from lie/'s inverse() and act() Jacobians.
// range_bearing::landmarkFromObservation() is the inverse model (a new landmark's first estimate);
// wolfpack::sqrtInformation() (factor/factor.hpp) turns a measurement covariance into W.
//
// Minimal use:
//   const auto W = sqrtInformation(Eigen::Matrix2d(Eigen::Vector2d(0.01, 1e-4).asDiagonal()));
//   RangeBearing2d f(Eigen::Vector2d(range, bearing), *W);       // W empty: Σ not positive definite
//   Eigen::Vector2d l0 = range_bearing::landmarkFromObservation(p, o, ps, os, f.z);
//   Eigen::Vector2d r = f.residual(p, o, ps, os, lie::R2d(l0));    // zero; any scalar (double, Jet)
//   // Ceres: ceres_backend::CostFunctionOf<RangeBearing2d> (solver/ceres/cost_function.hpp)
//
// Invariants: Blocks = (frame P, frame O, sensor Ps, sensor Os, landmark P), Groups = (R2d, SO2d,
// R2d, SO2d, R2d), kResidualDim = 2. evaluate() and operator() fail (return false, r set to NaN)
// when |l_s| ≤ kMinRange: the bearing is undefined there and its Jacobian grows as 1/|l_s|.
//
// WARNING
//  * The bearing is measured from the sensor's x axis, counter-clockwise, in radians; z holds
//    (range, bearing), in that order, and so do r, W and Σ.
//  * The residual wraps the bearing error, not the bearing: z near +π and a prediction near −π give
//    a small error. A bearing error near ±π (a wrong association) is discontinuous there.
//  * A landmark at the sensor (or a sensor mounted on the landmark) is not evaluable: give such an
//    observation no factor.
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/lie/rn.hpp>
#include <wolfpack/lie/so2.hpp>
#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/plugins/range_bearing/point_landmark.hpp>
#include <wolfpack/state/space.hpp>
#include <wolfpack/state/state_key.hpp>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

namespace wolfpack {

struct RangeBearing2d : FactorOn<Space2d, 2, FrameBlock<key::P>, FrameBlock<key::O>, SensorBlock<key::ExtrinsicP>,
                                 SensorBlock<key::ExtrinsicO>, LandmarkBlock<PointLandmark2d, key::P>> {
  static constexpr meta::FixedString kName{"RangeBearing"};
  /// |l_s| at or below which the factor is not evaluable (m).
  static constexpr double kMinRange = 1e-9;

  template <class T>
  using Vec2 = Eigen::Matrix<T, 2, 1>;
  template <class T>
  using Mat2 = Eigen::Matrix<T, 2, 2>;
  template <class X>
  using NoDeduce = std::type_identity_t<X>;  // T comes from the blocks, so a Jacobian may be nullptr

  Eigen::Vector2d z = Eigen::Vector2d::Zero();              ///< (range, bearing) measured
  Eigen::Matrix2d sqrt_info = Eigen::Matrix2d::Identity();  ///< W, Wᵀ W = Σ⁻¹

  RangeBearing2d() = default;
  RangeBearing2d(const Eigen::Vector2d& z_range_bearing, const Eigen::Matrix2d& W)
      : z(z_range_bearing), sqrt_info(W) {}

  /// r on any scalar (double, ceres::Jet), with d r/dτ for each non-null pointer; false (r = NaN)
  /// when |l_s| ≤ kMinRange.
  template <class T>
  bool evaluate(const lie::Rn<T, 2>& p, const lie::SO2<T>& o, const lie::Rn<T, 2>& ps, const lie::SO2<T>& os,
                const lie::Rn<T, 2>& l, Vec2<T>& r, NoDeduce<Mat2<T>>* J_r_p = nullptr,
                NoDeduce<Vec2<T>>* J_r_o = nullptr, NoDeduce<Mat2<T>>* J_r_ps = nullptr,
                NoDeduce<Vec2<T>>* J_r_os = nullptr, NoDeduce<Mat2<T>>* J_r_l = nullptr) const {
    using std::sqrt;
    const bool want = J_r_p || J_r_o || J_r_ps || J_r_os || J_r_l;
    // l_b = R⁻¹ (l − p), l_s = R_s⁻¹ (l_b − p_s): d(l − p)/dp = −I, d(l − p)/dl = I.
    Eigen::Matrix<T, 1, 1> J_oi_o, J_osi_os;
    Vec2<T> J_lb_oi, J_ls_osi;
    Mat2<T> J_lb_d, J_ls_e;
    const lie::SO2<T> o_inv = o.inverse(want ? &J_oi_o : nullptr);
    const Vec2<T> l_b = o_inv.act(Vec2<T>(l.coeffs() - p.coeffs()), want ? &J_lb_oi : nullptr, want ? &J_lb_d : nullptr);
    const lie::SO2<T> os_inv = os.inverse(want ? &J_osi_os : nullptr);
    const Vec2<T> l_s = os_inv.act(Vec2<T>(l_b - ps.coeffs()), want ? &J_ls_osi : nullptr, want ? &J_ls_e : nullptr);

    const T range2 = l_s.squaredNorm();
    if (!(range2 > T(kMinRange * kMinRange))) {
      r.setConstant(T(std::numeric_limits<double>::quiet_NaN()));
      return false;
    }
    const T range = sqrt(range2);
    // Bearing error Exp(atan2(l_s)) ⊖ Exp(z_bearing) = Log(Exp(−z_b)·Exp(h_b)) ∈ (−π, π]; SO2's
    // constructor from (cos, sin) normalizes l_s.
    const Vec2<T> e(range - T(z[0]), lie::SO2<T>(l_s).minus(lie::SO2<T>(T(z[1])))[0]);
    const Mat2<T> W = sqrt_info.template cast<T>();
    r = W * e;
    if (!want) return true;

    // d e/d l_s: range l_sᵀ/|l_s|, bearing (−y, x)/|l_s|² (SO2's ⊖ has unit Jacobian).
    Mat2<T> J_e_ls;
    J_e_ls << l_s[0] / range, l_s[1] / range, -l_s[1] / range2, l_s[0] / range2;
    const Mat2<T> J_r_ls = W * J_e_ls;
    const Mat2<T> J_r_lb = J_r_ls * J_ls_e;
    const Mat2<T> J_r_d = J_r_lb * J_lb_d;  // d = l − p
    if (J_r_p) *J_r_p = -J_r_d;
    if (J_r_o) *J_r_o = J_r_lb * J_lb_oi * J_oi_o;
    if (J_r_ps) *J_r_ps = -J_r_lb;
    if (J_r_os) *J_r_os = J_r_ls * J_ls_osi * J_osi_os;
    if (J_r_l) *J_r_l = J_r_d;
    return true;
  }

  /// r alone (NaN when not evaluable): the generic form tests and autodiff call.
  template <class T>
  Vec2<T> residual(const lie::Rn<T, 2>& p, const lie::SO2<T>& o, const lie::Rn<T, 2>& ps, const lie::SO2<T>& os,
                   const lie::Rn<T, 2>& l) const {
    Vec2<T> r;
    (void)evaluate(p, o, ps, os, l, r);
    return r;
  }

  /// The solver's call (factor/factor.hpp): blocks viewed in place, tangent Jacobians.
  bool operator()(const lie::Map<const lie::R2d>& p, const lie::Map<const lie::SO2d>& o,
                  const lie::Map<const lie::R2d>& ps, const lie::Map<const lie::SO2d>& os,
                  const lie::Map<const lie::R2d>& l, Residual& r, Jacobian<lie::R2d>* J_p, Jacobian<lie::SO2d>* J_o,
                  Jacobian<lie::R2d>* J_ps, Jacobian<lie::SO2d>* J_os, Jacobian<lie::R2d>* J_l) const {
    return evaluate(lie::R2d(p), lie::SO2d(o), lie::R2d(ps), lie::SO2d(os), lie::R2d(l), r, J_p, J_o, J_ps, J_os, J_l);
  }
};

namespace range_bearing {

/// The inverse model: the landmark (world frame) that a frame (p, o) with extrinsics (ps, os)
/// observes at z = (range, bearing), l = p + R (p_s + R_s (range cos b, range sin b)).
inline Eigen::Vector2d landmarkFromObservation(const lie::R2d& p, const lie::SO2d& o, const lie::R2d& ps,
                                               const lie::SO2d& os, const Eigen::Vector2d& z) {
  const Eigen::Vector2d l_s = lie::SO2d(z[1]).act(Eigen::Vector2d(z[0], 0.0));
  return p.coeffs() + o.act(ps.coeffs() + os.act(l_s));
}


}  // namespace range_bearing

}  // namespace wolfpack
