// wolfpack/problem/problem_params.hpp — the run-time parameters of a Problem type, as plain structs.
//
// What: ProblemParams<Composition, Manager, Backend> holds, for the structure the type fixes:
//   first_frame     its prior mode (factor: a prior on each given block · fix · initial guess only)
//                   and, per frame key, a BlockInit (value, sigma);
//   sensors         per sensor, a BlockInit per static parameter (value, fixed or estimated, prior)
//                   and per dynamic parameter (the first capture's value, fixed, prior);
//   processors      each processor's own Params, in the Problem's processor order;
//   manager/backend the tree manager's and back-end's Params;
//   map             the initial landmarks (kind name, id, BlockInit per key).
// JSON fills them through problem_json.hpp; code may fill them directly.
//
// BlockInit::value is either the group's ambient coefficients (docs/conventions.md: SO2 (cos, sin),
// SO3 quaternion x y z w) or, when its size is the tangent size, a tangent vector τ giving Exp(τ)
// (an angle for SO2, a rotation vector for SO3).
//
// Invariants: a BlockInit changes only what it names: no value keeps the block's value, no sigma
// sets no prior. applyTo() refuses a value of the wrong size or a non-positive sigma (false).
#pragma once

#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/state/state_block.hpp>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace wolfpack {

/// How the first keyframe's given values are used.
enum class PriorMode : std::uint8_t {
  kFactor,        // a prior (value, sigma) on each given block: it reaches the solver as a residual
  kFix,           // the given blocks are fixed at the value
  kInitialGuess,  // the value is only where the solver starts
};

/// What the parameters say about one state block.
struct BlockInit {
  std::optional<Eigen::VectorXd> value;  // ambient coefficients, or a tangent vector (see above)
  std::optional<Eigen::VectorXd> sigma;  // prior standard deviations, tangent size: sets a prior
  bool fixed = false;

  template <class G>
  static std::optional<G> toGroup(const Eigen::VectorXd& v) {
    if (v.size() == G::kAmbientDim) {
      typename G::Coeffs c = v;
      if constexpr (G::kAmbientDim != G::kTangentDim) c /= c.norm();  // a unit quaternion / (cos, sin)
      return G(c);
    }
    if (v.size() == G::kTangentDim) return G::exp(typename G::Tangent(v));
    return std::nullopt;
  }

  /// Applies value, fixed flag and prior to `block`; false (block unchanged) on a size mismatch.
  template <class G>
  bool applyTo(StateBlock<G>& block) const {
    std::optional<G> x;
    if (value) {
      x = toGroup<G>(*value);
      if (!x) return false;
    }
    if (sigma && (sigma->size() != G::kTangentDim || (sigma->array() <= 0).any())) return false;
    if (x) block.setValue(*x);
    block.setFixed(fixed);
    if (sigma) {
      const Eigen::Matrix<double, G::kTangentDim, 1> s2 = sigma->array().square();
      if (block.setPrior(block.value(), s2.asDiagonal().toDenseMatrix()) != PriorStatus::kOk) return false;
    }
    return true;
  }
};

template <class C>
struct FirstFrame {
  PriorMode mode = PriorMode::kFactor;
  std::array<BlockInit, meta::Size<typename C::FrameKeys>> blocks{};
};

template <class SensorEntry>
struct SensorParams {
  std::array<BlockInit, meta::Size<typename SensorEntry::Policy::StaticKeys>> static_params{};
  std::array<BlockInit, meta::Size<typename SensorEntry::Policy::DynamicKeys>> dynamic_params{};
};

struct InitialLandmark {
  std::string kind;               // the landmark type's kName
  int id = 0;                     // its external id (data association)
  std::vector<BlockInit> blocks;  // one per key of the landmark type, in its key order
};

namespace detail {
template <class List>
struct SensorParamsTuple;
template <class... S>
struct SensorParamsTuple<meta::TypeList<S...>> {
  using type = std::tuple<SensorParams<S>...>;
};
template <class List>
struct ProcessorParamsTuple;
template <class... P>
struct ProcessorParamsTuple<meta::TypeList<P...>> {
  using type = std::tuple<typename P::Params...>;
};
}  // namespace detail

template <class C, class Manager, class Backend>
struct ProblemParams {
  FirstFrame<C> first_frame{};
  typename detail::SensorParamsTuple<typename C::Sensors>::type sensors{};
  typename detail::ProcessorParamsTuple<typename C::Processors>::type processors{};
  typename Manager::Params manager{};
  typename Backend::Params backend{};
  std::vector<InitialLandmark> map;
  bool prune_empty_parents = false;
};

/// The same parameters for a Problem that differs only in its back-end: every field but `backend`,
/// which is given (one composition tried on two back-ends reads one file). A field added to
/// ProblemParams and not copied here is a -Wmissing-field-initializers error.
template <class NewBackend, class C, class Manager, class Backend>
ProblemParams<C, Manager, NewBackend> withBackend(const ProblemParams<C, Manager, Backend>& p,
                                                  typename NewBackend::Params backend) {
  return {p.first_frame, p.sensors, p.processors, p.manager, std::move(backend), p.map, p.prune_empty_parents};
}

}  // namespace wolfpack
