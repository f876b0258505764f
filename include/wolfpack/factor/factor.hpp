// wolfpack/factor/factor.hpp — what a factor type is: its residual size, the places of its state
// blocks, and the signature the solver calls.
//
// What: a factor is a small copyable value (its measurement, its square-root information, options)
// with
//   * `kResidualDim` and `using Blocks = meta::TypeList<Place...>`: where each state block lives
//     (FrameBlock<Key, I>, CaptureBlock<Key, I>, SensorBlock<Key>, LandmarkBlock<Landmark, Key>; I is
//     the index of the frame among the frames the factor links, in time order);
//   * `using Groups`: the lie group of each block (derived from the keys and the Space);
//   * `bool operator()(const lie::Map<const G>&... x, Residual& r, Jacobian<G>*... J) const`: the
//     whitened residual and its tangent Jacobians dr/dτ (x ⊕ τ), each pointer null when not wanted.
// FactorOn<Space, R, Places...> declares all of that except operator(): derive from it.
//
// Minimal use:
//   struct AbsolutePosition : FactorOn<Space2d, 2, FrameBlock<key::P>> {
//     Eigen::Vector2d z; Eigen::Matrix2d sqrt_info;
//     bool operator()(const lie::Map<const lie::R2d>& p, Residual& r, Jacobian<lie::R2d>* J) const {
//       r = sqrt_info * (p.coeffs() - z);
//       if (J) *J = sqrt_info;
//       return true;
//     }
//   };
//
// Invariants: Groups has one entry per Blocks entry, in the same order; the Jacobians are tangent
// (the Ceres adapter in solver/ceres/ converts them to the ambient parameters).
#pragma once

#include <wolfpack/lie/map.hpp>
#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/motion/detail/fixed_size.hpp>
#include <wolfpack/state/state_key.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <type_traits>

namespace wolfpack {

// --- where a factor's state blocks live ---------------------------------------------------------

template <class Key, std::size_t I = 0>
struct FrameBlock {
  using KeyType = Key;
  static constexpr std::size_t kFrame = I;
};
template <class Key, std::size_t I = 0>
struct CaptureBlock {
  using KeyType = Key;
  static constexpr std::size_t kFrame = I;
};
template <class Key>
struct SensorBlock {
  using KeyType = Key;
};
template <class Landmark, class Key>
struct LandmarkBlock {
  using LandmarkType = Landmark;
  using KeyType = Key;
};

// --- the residual and Jacobian types of a factor over groups G... --------------------------------

template <int ResidualDim, class... G>
struct FactorTypes {
  static_assert(ResidualDim > 0, "wolfpack::FactorTypes<ResidualDim, G...>: ResidualDim must be > 0");
  static_assert((std::is_same_v<typename G::Scalar, double> && ...),
                "wolfpack::FactorTypes<ResidualDim, G...>: factors evaluate in double (every G::Scalar must be double)");
  static constexpr int kResidualDim = ResidualDim;
  using Groups = meta::TypeList<G...>;
  using Residual = Eigen::Matrix<double, kResidualDim, 1>;
  template <class Gk>
  using Jacobian = Eigen::Matrix<double, kResidualDim, Gk::kTangentDim>;
};

/// The concept a solver adapter calls: factor(Map<const G>..., Residual&, Jacobian<G>*...) → bool.
template <class Factor, class... G>
concept TangentFactor = requires { Factor::kResidualDim; } &&
                        std::is_invocable_r_v<bool, const Factor&, const lie::Map<const G>&...,
                                              typename FactorTypes<Factor::kResidualDim, G...>::Residual&,
                                              typename FactorTypes<Factor::kResidualDim, G...>::template Jacobian<G>*...>;

/// The declarations of a factor over blocks at Places... in Space: derive from it.
template <class Space, int ResidualDim, class... Places>
struct FactorOn : FactorTypes<ResidualDim, KeyGroup<typename Places::KeyType, Space>...> {
  using SpaceType = Space;
  using Blocks = meta::TypeList<Places...>;
};

namespace detail {
template <class Place>
struct PlaceFrameCount : std::integral_constant<std::size_t, 0> {};
template <class K, std::size_t I>
struct PlaceFrameCount<FrameBlock<K, I>> : std::integral_constant<std::size_t, I + 1> {};
template <class K, std::size_t I>
struct PlaceFrameCount<CaptureBlock<K, I>> : std::integral_constant<std::size_t, I + 1> {};
template <class List>
struct FrameCountImpl;
template <class... Ps>
struct FrameCountImpl<meta::TypeList<Ps...>> {
  static constexpr std::size_t value = [] {
    std::size_t n = 0;
    ((n = PlaceFrameCount<Ps>::value > n ? PlaceFrameCount<Ps>::value : n), ...);
    return n;
  }();
};
}  // namespace detail

namespace detail {
template <class Place, std::size_t I>
inline constexpr bool kIsFrameBlockAt = false;
template <class K, std::size_t I>
inline constexpr bool kIsFrameBlockAt<FrameBlock<K, I>, I> = true;
template <class Place, std::size_t I>
inline constexpr bool kIsCaptureBlockAt = false;
template <class K, std::size_t I>
inline constexpr bool kIsCaptureBlockAt<CaptureBlock<K, I>, I> = true;
template <class List, std::size_t I, bool kCapture>
struct FirstPlaceAt;
template <class... Ps, std::size_t I, bool kCapture>
struct FirstPlaceAt<meta::TypeList<Ps...>, I, kCapture> {
  static constexpr std::size_t value = [] {
    constexpr bool hit[] = {(kCapture ? kIsCaptureBlockAt<Ps, I> : kIsFrameBlockAt<Ps, I>)..., false};
    std::size_t k = 0;
    while (k < sizeof...(Ps) && !hit[k]) ++k;
    return k;
  }();
};
}  // namespace detail

/// The index of a factor's first FrameBlock<K, I> (CaptureBlock<K, I>) place: the place whose owner
/// is its I-th frame (the capture at it); the number of places when it has none.
template <class Factor, std::size_t I>
inline constexpr std::size_t kFirstFramePlaceAt = detail::FirstPlaceAt<typename Factor::Blocks, I, false>::value;
template <class Factor, std::size_t I>
inline constexpr std::size_t kFirstCapturePlaceAt = detail::FirstPlaceAt<typename Factor::Blocks, I, true>::value;
/// Whether a factor has a block of the capture at its I-th frame (a CaptureBlock<K, I> place).
template <class Factor, std::size_t I>
inline constexpr bool kHasCaptureBlockAt = kFirstCapturePlaceAt<Factor, I> < meta::Size<typename Factor::Blocks>;

namespace detail {
template <class Place>
struct FrameKeyOfPlace {
  using type = meta::TypeList<>;
};
template <class K, std::size_t I>
struct FrameKeyOfPlace<FrameBlock<K, I>> {
  using type = meta::TypeList<K>;
};
template <class List>
struct FrameKeysImpl;
template <class... Ps>
struct FrameKeysImpl<meta::TypeList<Ps...>> {
  using type = meta::Unique<meta::Concat<meta::TypeList<>, typename FrameKeyOfPlace<Ps>::type...>>;
};
}  // namespace detail

/// The frame keys a factor uses (its FrameBlock places' keys, each once, in order).
template <class Factor>
using FactorFrameKeys = typename detail::FrameKeysImpl<typename Factor::Blocks>::type;

/// W with Wᵀ W = Σ⁻¹ (W = L⁻¹, lower triangular, Σ = L Lᵀ): a factor's square-root information,
/// the one helper every factor and plugin uses; empty when Σ is not finite, not symmetric
/// (|Σ − Σᵀ| > 1e-9·max|Σ|) or not positive definite — such a Σ is never silently used.
template <int N>
std::optional<Eigen::Matrix<double, N, N>> sqrtInformation(const Eigen::Matrix<double, N, N>& cov) {
  if (!cov.allFinite()) return std::nullopt;
  if ((cov - cov.transpose()).cwiseAbs().maxCoeff() > 1e-9 * cov.cwiseAbs().maxCoeff()) return std::nullopt;
  Eigen::Matrix<double, N, N> W;
  if (!motion::detail::lowerSqrtInformation(cov, W)) return std::nullopt;
  return W;
}

/// How many frames a factor links (1 + the largest frame index of its places; 0 if none).
template <class Factor>
inline constexpr std::size_t kFactorFrames = detail::FrameCountImpl<typename Factor::Blocks>::value;

}  // namespace wolfpack
