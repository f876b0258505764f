// wolfpack/plugins/gnss/planar_fix.hpp — a planar GNSS antenna: a 2D position fix of a point at a
// lever arm from a ground robot's body, the lever arm a static sensor parameter (estimated or fixed).
//
// What: gnss::PlanarFixFactor is the residual of one fix z (the antenna's (east, north) in the
// problem's world frame) against the frame's p_w_b, θ and the antenna's p_b_a (ExtrinsicP, ℝ²):
//     r = W (p_w_b + R(θ) p_b_a − z),   WᵀW = Σ⁻¹;
//     J_r_p = W,  J_r_θ = W R(θ) Ĝ p_b_a (Ĝ = [[0, −1], [1, 0]]),  J_r_l = W R(θ).
// GnssPlanarFixProcessor is the core's AbsoluteProcessor with it (GnssPlanarFix {p, covariance}),
// on GnssSensor (its ExtrinsicP is ℝ² in a 2D Problem).
//
// Minimal use:
//   using Gnss = Sensor<"gnss", GnssSensor, GnssPlanarFixProcessor>;        // in a Problem<Space2d, …>
//   GnssPlanarFix fix{.p = z, .covariance = Eigen::Matrix2d::Identity() * 0.02 * 0.02};   // est.process<"gnss">(t, fix)
//   // examples/diff_drive: the lever arm estimated with the wheels' calibration
//
// WARNING: the lever arm is observable only when the robot turns (R(θ) p_b_a must change).
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/lie/rn.hpp>
#include <wolfpack/lie/so2.hpp>
#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/plugins/gnss/fix_processor.hpp>
#include <wolfpack/problem/processors/absolute_processor.hpp>
#include <wolfpack/state/space.hpp>
#include <wolfpack/state/state_key.hpp>

#include <Eigen/Core>

#include <optional>
#include <type_traits>

namespace wolfpack {
namespace gnss {

struct PlanarFixFactor : FactorOn<Space2d, 2, FrameBlock<key::P>, FrameBlock<key::O>, SensorBlock<key::ExtrinsicP>> {
  static constexpr meta::FixedString kName{"GnssPlanarFix"};
  template <class T>
  using Vec2 = Eigen::Matrix<T, 2, 1>;
  template <class T>
  using Mat2 = Eigen::Matrix<T, 2, 2>;
  template <class X>
  using NoDeduce = std::type_identity_t<X>;

  Eigen::Vector2d z = Eigen::Vector2d::Zero();              ///< antenna position fix [m]
  Eigen::Matrix2d sqrt_info = Eigen::Matrix2d::Identity();  ///< W, WᵀW = Σ⁻¹

  static std::optional<PlanarFixFactor> fromCovariance(const Eigen::Vector2d& z, const Eigen::Matrix2d& cov) {
    const auto W = sqrtInformation(cov);
    if (!W) return std::nullopt;
    PlanarFixFactor f;
    f.z = z;
    f.sqrt_info = *W;
    return f;
  }

  template <class T>
  bool evaluate(const lie::Rn<T, 2>& p, const lie::SO2<T>& o, const lie::Rn<T, 2>& l, Vec2<T>& r,
                NoDeduce<Mat2<T>>* J_r_p = nullptr, NoDeduce<Vec2<T>>* J_r_o = nullptr,
                NoDeduce<Mat2<T>>* J_r_l = nullptr) const {
    const Mat2<T> R = o.rotation(), W = sqrt_info.template cast<T>();
    r = W * (p.coeffs() + R * l.coeffs() - z.template cast<T>());
    if (J_r_p) *J_r_p = W;
    if (J_r_o) *J_r_o = W * R * Vec2<T>(-l.coeffs()[1], l.coeffs()[0]);
    if (J_r_l) *J_r_l = W * R;
    return true;
  }

  template <class T>
  Vec2<T> residual(const lie::Rn<T, 2>& p, const lie::SO2<T>& o, const lie::Rn<T, 2>& l) const {
    Vec2<T> r;
    (void)evaluate(p, o, l, r);
    return r;
  }

  bool operator()(const lie::Map<const lie::R2d>& p, const lie::Map<const lie::SO2d>& o,
                  const lie::Map<const lie::R2d>& l, Residual& r, Jacobian<lie::R2d>* J_p, Jacobian<lie::SO2d>* J_o,
                  Jacobian<lie::R2d>* J_l) const {
    (void)evaluate(lie::R2d(p), lie::SO2d(o), lie::R2d(l), r, J_p, J_o, J_l);
    return r.allFinite();
  }
};

}  // namespace gnss

struct GnssPlanarFix {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();               // antenna position [m]
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  // [m²]
};

namespace gnss {
struct PlanarPolicy {
  using Measurement = GnssPlanarFix;
  using Factor = PlanarFixFactor;
  static std::optional<Factor> factor(const Measurement& m) { return PlanarFixFactor::fromCovariance(m.p, m.covariance); }
  static const Eigen::Vector2d& vector(const Measurement& m) { return m.p; }
  static const Eigen::Matrix2d& covariance(const Measurement& m) { return m.covariance; }
};
}  // namespace gnss

using GnssPlanarFixProcessor = AbsoluteProcessor<"gnss_planar_fix", gnss::PlanarPolicy>;

}  // namespace wolfpack
