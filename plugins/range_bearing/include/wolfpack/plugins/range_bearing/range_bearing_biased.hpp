// wolfpack/plugins/range_bearing/range_bearing_biased.hpp — a range-bearing sensor whose range has a
// bearing-dependent bias, estimated as a static sensor parameter (the paper's self-calibration).
//
// What: a camera that measures range from a target's apparent size reads long near the image centre
// and short towards its edges (MRCLAM's: +0.12 m at bearing 0, −0.30 m at ±0.5 rad). The bias is
// modelled as b(β) = c₀ + c₂ β² of the *measured* bearing β, with c = (c₀, c₂) the sensor's static
// key::Intrinsics<2> ("I", fixed or estimated with a prior, from the parameters):
//   RangeBearingBiased2d   r = RangeBearing2d's r + W (c₀ + c₂ β², 0)ᵀ, i.e. the range error is
//                          |l_s| + b(β) − range; its Jacobian w.r.t. c is W (1, β²; 0, 0)ᵀ.
//   RangeBearingBiasedSensor      static keys Ps, Os, I.
//   RangeBearingBiasedProcessor   the core's LandmarkTracker with this factor; a new landmark is
//                                 initialized from the range corrected by the current c.
//
// Minimal use:
//   using Rb = Sensor<"rb", RangeBearingBiasedSensor, RangeBearingBiasedProcessor>;
//   // JSON: "rb": {"parameters": {"I": {"value": [0, 0], "sigma": [0.5, 2.0]}}, …}: estimated from 0
//   RangeBearingBiased2d f(Eigen::Vector2d(range, bearing), W);   // W from sqrtInformation(Σ)
//
// WARNING: b depends on the measured bearing, not the estimated one: the model is a property of the
// measurement (where in the image the target is), and it keeps the factor's bearing Jacobians those
// of RangeBearing2d.
#pragma once

#include <wolfpack/plugins/range_bearing/range_bearing_factor.hpp>
#include <wolfpack/plugins/range_bearing/range_bearing_processor.hpp>
#include <wolfpack/problem/processors/landmark_tracker.hpp>

#include <Eigen/Core>

#include <optional>

namespace wolfpack {

struct RangeBearingBiased2d
    : FactorOn<Space2d, 2, FrameBlock<key::P>, FrameBlock<key::O>, SensorBlock<key::ExtrinsicP>,
               SensorBlock<key::ExtrinsicO>, SensorBlock<key::Intrinsics<2>>, LandmarkBlock<PointLandmark2d, key::P>> {
  static constexpr meta::FixedString kName{"RangeBearingBiased"};
  template <class T>
  using Vec2 = Eigen::Matrix<T, 2, 1>;
  template <class T>
  using Mat2 = Eigen::Matrix<T, 2, 2>;
  template <class X>
  using NoDeduce = std::type_identity_t<X>;

  RangeBearing2d unbiased;  ///< the measurement (z) and W

  RangeBearingBiased2d() = default;
  RangeBearingBiased2d(const Eigen::Vector2d& z_range_bearing, const Eigen::Matrix2d& W) : unbiased(z_range_bearing, W) {}

  /// b(β) = c₀ + c₂ β² at this factor's measured bearing.
  template <class T>
  T bias(const lie::Rn<T, 2>& c) const {
    return c.coeffs()[0] + c.coeffs()[1] * T(unbiased.z[1] * unbiased.z[1]);
  }

  template <class T>
  bool evaluate(const lie::Rn<T, 2>& p, const lie::SO2<T>& o, const lie::Rn<T, 2>& ps, const lie::SO2<T>& os,
                const lie::Rn<T, 2>& c, const lie::Rn<T, 2>& l, Vec2<T>& r, NoDeduce<Mat2<T>>* J_r_p = nullptr,
                NoDeduce<Vec2<T>>* J_r_o = nullptr, NoDeduce<Mat2<T>>* J_r_ps = nullptr,
                NoDeduce<Vec2<T>>* J_r_os = nullptr, NoDeduce<Mat2<T>>* J_r_c = nullptr,
                NoDeduce<Mat2<T>>* J_r_l = nullptr) const {
    if (!unbiased.evaluate(p, o, ps, os, l, r, J_r_p, J_r_o, J_r_ps, J_r_os, J_r_l)) return false;
    const Vec2<T> w0 = unbiased.sqrt_info.col(0).template cast<T>();  // W's range column
    r += w0 * bias(c);
    if (J_r_c) {
      J_r_c->col(0) = w0;
      J_r_c->col(1) = w0 * T(unbiased.z[1] * unbiased.z[1]);
    }
    return true;
  }

  template <class T>
  Vec2<T> residual(const lie::Rn<T, 2>& p, const lie::SO2<T>& o, const lie::Rn<T, 2>& ps, const lie::SO2<T>& os,
                   const lie::Rn<T, 2>& c, const lie::Rn<T, 2>& l) const {
    Vec2<T> r;
    (void)evaluate(p, o, ps, os, c, l, r);
    return r;
  }

  bool operator()(const lie::Map<const lie::R2d>& p, const lie::Map<const lie::SO2d>& o,
                  const lie::Map<const lie::R2d>& ps, const lie::Map<const lie::SO2d>& os,
                  const lie::Map<const lie::R2d>& c, const lie::Map<const lie::R2d>& l, Residual& r,
                  Jacobian<lie::R2d>* J_p, Jacobian<lie::SO2d>* J_o, Jacobian<lie::R2d>* J_ps,
                  Jacobian<lie::SO2d>* J_os, Jacobian<lie::R2d>* J_c, Jacobian<lie::R2d>* J_l) const {
    return evaluate(lie::R2d(p), lie::SO2d(o), lie::R2d(ps), lie::SO2d(os), lie::R2d(c), lie::R2d(l), r, J_p, J_o, J_ps,
                    J_os, J_c, J_l);
  }
};

struct RangeBearingBiasedSensor {
  using StaticKeys = meta::TypeList<key::ExtrinsicP, key::ExtrinsicO, key::Intrinsics<2>>;
  using DynamicKeys = meta::TypeList<>;
};

namespace range_bearing {
struct BiasedTrackerPolicy : TrackerPolicy {
  using Factor = RangeBearingBiased2d;
  static std::optional<Factor> factor(const Observation& o) { return factorOf<Factor>(o); }
  template <class Frame, class SensorNode, class LandmarkNode>
  static void initialize(const Frame& f, const SensorNode& s, const Observation& o, LandmarkNode& l) {
    const Factor model(Eigen::Vector2d(o.range, o.bearing), Eigen::Matrix2d::Identity());
    const double range = o.range - model.bias(s.blocks.state.template get<key::Intrinsics<2>>().value());
    const Eigen::Vector2d p = landmarkFromObservation(
        f.blocks.state.template get<key::P>().value(), f.blocks.state.template get<key::O>().value(),
        s.blocks.state.template get<key::ExtrinsicP>().value(), s.blocks.state.template get<key::ExtrinsicO>().value(),
        Eigen::Vector2d(range, o.bearing));
    l.blocks.state.template get<key::P>().setValue(lie::R2d(p));
  }
};
}  // namespace range_bearing

using RangeBearingBiasedProcessor = LandmarkTracker<"range_bearing_biased", range_bearing::BiasedTrackerPolicy>;

}  // namespace wolfpack
