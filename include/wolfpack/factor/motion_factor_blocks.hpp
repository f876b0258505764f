// wolfpack/factor/motion_factor_blocks.hpp — motion::MotionFactor<Model> as a factor over the
// tree's P, [V,] O and calibration blocks (factor/factor.hpp), with no solver dependency.
//
// What: MotionFactorBlocks<Model> wraps one motion::MotionFactor<Model> and splits its decoupled
// states into blocks:
//   model           blocks (in this order)                                    kResidualDim
//   Imu             p_i R3, v_i R3, q_i SO3, p_j R3, v_j R3, q_j SO3, b_i R6, b_j R6      15
//   Odom2d, Twist   p_i R2, o_i SO2, p_j R2, o_j SO2                                        3
//   Odom3d          p_i R3, q_i SO3, p_j R3, q_j SO3                                        6
//   DiffDrive       p_i R2, o_i SO2, p_j R2, o_j SO2, c R3 (r_L, r_R, b)                    3
// (the state's blocks follow its tangent order, motion/pose_types.hpp; then the calibration: none,
// one static block, or c_i and c_j when the model's calibration is dynamic). The columns of the
// factor's J_r_xi / J_r_xj map one-to-one onto the blocks, because the tangents are decoupled.
// `Blocks` places them in the tree: FrameBlock<K, 0/1> for the states, CaptureBlock<CalibKey, 0/1>
// (dynamic) or SensorBlock<CalibKey> (static) for the calibration.
//
// Minimal use:
//   motion::MotionFactor<motion::Imu<double>> f(pre.model(), pre.result());
//   MotionFactorBlocks<motion::Imu<double>> factor(f);     // a TangentFactor
//   // Ceres: solver/ceres/motion_factor_cost.hpp (MotionCostFunction<Model>)
//
// Invariants: the factor is valid() (Q_Δ positive definite); operator() returns false otherwise, so
// an invalid factor never moves the solution. Model::Scalar is double.
//
// WARNING
//  * The blocks are the decoupled P / V / O blocks of the tree, not SE(2)/SE(3) blocks.
//  * IMU biases: b_i is the bias the buffer was integrated with (plus its first-order correction)
//    and b_j only enters the random walk. With both ends free and nothing else, x_j and b_j are
//    determined but b_i is not — fix it or add more factors.
//  * DiffDrive's calibration block is static: share one c block among all the factors of a sensor.
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/lie/rn.hpp>
#include <wolfpack/lie/so2.hpp>
#include <wolfpack/lie/so3.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/pose_types.hpp>
#include <wolfpack/state/state_key.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

namespace wolfpack {


// ---------------------------------------------------------------------------------------------
// StateBlocks<State>: how a decoupled state splits into parameter blocks, and back.
//   Keys              the frame keys of the blocks, in the state's tangent order
//   Blocks            the blocks' groups, in the same order
//   kTangentOffsets   where each block's columns start in the state's tangent
//   make(views...)    the state from one lie::Map<const Gk> per block
//   store(x, blocks)  writes x into the blocks (blocks[k] points at block k's storage)
template <class State>
struct StateBlocks;  // an error here means: this motion State has no block layout yet (add one)

template <>
struct StateBlocks<motion::Pose2<double>> {
  using Keys = meta::TypeList<key::P, key::O>;
  using Blocks = meta::TypeList<lie::R2d, lie::SO2d>;
  static constexpr int kTangentOffsets[] = {0, 2};
  static motion::Pose2<double> make(const lie::Map<const lie::R2d>& p, const lie::Map<const lie::SO2d>& R) {
    return motion::Pose2<double>(p.coeffs(), R);
  }
  static void store(const motion::Pose2<double>& x, double* const* blocks) {
    lie::Map<lie::R2d>{blocks[0]} = lie::R2d(x.p);
    lie::Map<lie::SO2d>{blocks[1]} = x.R;
  }
};

template <>
struct StateBlocks<motion::Pose3<double>> {
  using Keys = meta::TypeList<key::P, key::O>;
  using Blocks = meta::TypeList<lie::R3d, lie::SO3d>;
  static constexpr int kTangentOffsets[] = {0, 3};
  static motion::Pose3<double> make(const lie::Map<const lie::R3d>& p, const lie::Map<const lie::SO3d>& R) {
    return motion::Pose3<double>(p.coeffs(), R);
  }
  static void store(const motion::Pose3<double>& x, double* const* blocks) {
    lie::Map<lie::R3d>{blocks[0]} = lie::R3d(x.p);
    lie::Map<lie::SO3d>{blocks[1]} = x.R;
  }
};

template <>
struct StateBlocks<motion::NavState<double>> {
  using Keys = meta::TypeList<key::P, key::V, key::O>;
  using Blocks = meta::TypeList<lie::R3d, lie::R3d, lie::SO3d>;
  static constexpr int kTangentOffsets[] = {0, 3, 6};
  static motion::NavState<double> make(const lie::Map<const lie::R3d>& p, const lie::Map<const lie::R3d>& v,
                                       const lie::Map<const lie::SO3d>& R) {
    return motion::NavState<double>(p.coeffs(), v.coeffs(), R);
  }
  static void store(const motion::NavState<double>& x, double* const* blocks) {
    lie::Map<lie::R3d>{blocks[0]} = lie::R3d(x.p());
    lie::Map<lie::R3d>{blocks[1]} = lie::R3d(x.v());
    lie::Map<lie::SO3d>{blocks[2]} = x.R;
  }
};

namespace detail {

/// The calibration blocks: none, one static c, or (c_i, c_j) for a dynamic calibration.
template <class Model>
using CalibBlocks =
    std::conditional_t<Model::kCalibDim == 0, meta::TypeList<>,
                       std::conditional_t<Model::kDynamicCalib, meta::TypeList<lie::Rnd<Model::kCalibDim>, lie::Rnd<Model::kCalibDim>>,
                                          meta::TypeList<lie::Rnd<Model::kCalibDim>>>>;

template <class Model>
using StateBlockList = typename StateBlocks<typename Model::State>::Blocks;

template <class Model>
using MotionBlocks = meta::Concat<StateBlockList<Model>, StateBlockList<Model>, CalibBlocks<Model>>;

template <std::size_t I>
struct FrameBlockAt {
  template <class K>
  using fn = FrameBlock<K, I>;
};
template <class Model, class Key>
using CalibPlaces =
    std::conditional_t<Model::kCalibDim == 0, meta::TypeList<>,
                       std::conditional_t<Model::kDynamicCalib, meta::TypeList<CaptureBlock<Key, 0>, CaptureBlock<Key, 1>>,
                                          meta::TypeList<SensorBlock<Key>>>>;
template <class List, template <class> class F>
struct TransformImpl;
template <class... Ks, template <class> class F>
struct TransformImpl<meta::TypeList<Ks...>, F> {
  using type = meta::TypeList<F<Ks>...>;
};
template <class Model, class CalibKey>
using MotionPlaces =
    meta::Concat<typename TransformImpl<typename StateBlocks<typename Model::State>::Keys, FrameBlockAt<0>::template fn>::type,
                 typename TransformImpl<typename StateBlocks<typename Model::State>::Keys, FrameBlockAt<1>::template fn>::type,
                 CalibPlaces<Model, CalibKey>>;

}  // namespace detail

/// The key of a motion model's calibration block: the model's own `CalibKey` (Imu: ImuBias,
/// DiffDrive: Intrinsics<3>); a model without calibration (kCalibDim 0) needs none.
template <class Model>
struct MotionCalibKey {
  static_assert(Model::kCalibDim == 0, "wolfpack::MotionCalibKey: a motion model with a calibration (kCalibDim > 0) "
                                       "declares its block's key, e.g. `using CalibKey = key::Intrinsics<3>;`");
  using type = key::Intrinsics<1>;  // never a block: MotionPlaces makes no calibration place for kCalibDim 0
};
template <class Model>
  requires requires { typename Model::CalibKey; }
struct MotionCalibKey<Model> {
  using type = typename Model::CalibKey;
};

template <class Model, class Blocks = detail::MotionBlocks<Model>>
class MotionFactorBlocks;

template <class Model, class... G>
class MotionFactorBlocks<Model, meta::TypeList<G...>> : public FactorTypes<motion::MotionFactor<Model>::kResidualDim, G...> {
  static_assert(std::is_same_v<typename Model::Scalar, double>,
                "wolfpack::MotionFactorBlocks<Model>: Model must have scalar double (factors evaluate in double)");
  using Factor = motion::MotionFactor<Model>;
  using Layout = StateBlocks<typename Model::State>;
  static constexpr std::size_t kStateBlocks = meta::Size<typename Layout::Blocks>;
  static constexpr std::size_t kCalibBlocks = meta::Size<detail::CalibBlocks<Model>>;

 public:
  using Base = FactorTypes<Factor::kResidualDim, G...>;
  using typename Base::Residual;
  using CalibKey = typename MotionCalibKey<Model>::type;
  /// Where the blocks live in the tree: frames i (0) and j (1), then the calibration (capture or sensor).
  using Blocks = detail::MotionPlaces<Model, CalibKey>;
  static constexpr meta::FixedString kName{"Motion"};
  template <class Gk>
  using Jacobian = typename Base::template Jacobian<Gk>;

  explicit MotionFactorBlocks(const Factor& factor) : factor_(factor) {}

  const Factor& factor() const { return factor_; }

  bool operator()(const lie::Map<const G>&... x, Residual& r, Jacobian<G>*... J) const {
    if (!factor_.valid()) return false;
    const auto views = std::forward_as_tuple(x...);
    const std::tuple<Jacobian<G>*...> jac{J...};
    const auto x_i = state<0>(views);
    const auto x_j = state<kStateBlocks>(views);
    typename Factor::J_res_state J_r_xi, J_r_xj;
    const bool want_i = anyOf<0>(jac), want_j = anyOf<kStateBlocks>(jac);
    constexpr std::size_t kC = 2 * kStateBlocks;  // index of the first calibration block
    if constexpr (kCalibBlocks == 0) {
      r = factor_.residual(x_i, x_j, typename Model::Calib(), want_i ? &J_r_xi : nullptr,
                           want_j ? &J_r_xj : nullptr, nullptr);
    } else if constexpr (kCalibBlocks == 1) {
      r = factor_.residual(x_i, x_j, calib<kC>(views), want_i ? &J_r_xi : nullptr, want_j ? &J_r_xj : nullptr,
                           std::get<kC>(jac));
    } else {
      r = factor_.residual(x_i, x_j, calib<kC>(views), calib<kC + 1>(views), want_i ? &J_r_xi : nullptr,
                           want_j ? &J_r_xj : nullptr, std::get<kC>(jac), std::get<kC + 1>(jac));
    }
    if (want_i) scatter<0>(J_r_xi, jac);
    if (want_j) scatter<kStateBlocks>(J_r_xj, jac);
    return true;
  }

 private:
  template <std::size_t kFirst, class Views>
  static typename Model::State state(const Views& views) {
    return [&]<std::size_t... k>(std::index_sequence<k...>) {
      return Layout::make(std::get<kFirst + k>(views)...);
    }(std::make_index_sequence<kStateBlocks>{});
  }

  template <std::size_t k, class Views>
  static typename Model::Calib calib(const Views& views) {
    return typename Model::Calib(std::get<k>(views).coeffs());
  }

  template <std::size_t kFirst, class Jacs>
  static bool anyOf(const Jacs& jac) {
    return [&]<std::size_t... k>(std::index_sequence<k...>) {
      return ((std::get<kFirst + k>(jac) != nullptr) || ...);
    }(std::make_index_sequence<kStateBlocks>{});
  }

  /// The state Jacobian's columns, block by block (tangent order = block order).
  template <std::size_t kFirst, class Jacs>
  static void scatter(const typename Factor::J_res_state& J_r_x, const Jacs& jac) {
    [&]<std::size_t... k>(std::index_sequence<k...>) {
      ((std::get<kFirst + k>(jac) ? void(*std::get<kFirst + k>(jac) = J_r_x.template middleCols<
                                             std::remove_pointer_t<std::tuple_element_t<kFirst + k, Jacs>>::ColsAtCompileTime>(
                                             Layout::kTangentOffsets[k]))
                                  : void()),
       ...);
    }(std::make_index_sequence<kStateBlocks>{});
  }

  Factor factor_;
};

template <class Model>
MotionFactorBlocks(const motion::MotionFactor<Model>&) -> MotionFactorBlocks<Model>;

}  // namespace wolfpack
