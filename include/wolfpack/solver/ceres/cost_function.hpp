// wolfpack/solver/ceres/cost_function.hpp — a wolfpack factor (analytic tangent Jacobians) as a
// ceres::SizedCostFunction over the ambient coefficients of its blocks.
//
// What: CostFunction<Factor, G0, G1, …> is a ceres::SizedCostFunction<kResidualDim,
// G0::kAmbientDim, G1::kAmbientDim, …>. Evaluate() views parameters[k] as lie::Map<const Gk>, calls
// the factor, and converts each requested tangent Jacobian J_r_τk into the ambient one,
// J_r_xk = J_r_τk · MinusJacobian(xk) (ambient.hpp explains why Ceres then sees J_r_τk exactly).
// Sizes, block groups and the conversion are compile-time; Evaluate allocates nothing.
//
// A factor (the concept `TangentFactor`) describes its blocks and fills tangent Jacobians:
//   struct MyFactor : FactorTypes<3, lie::R2d, lie::SO2d> {   // kResidualDim, Groups (factor/factor.hpp)
//     bool operator()(const lie::Map<const lie::R2d>& p, const lie::Map<const lie::SO2d>& R,
//                     Residual& r, Jacobian<lie::R2d>* J_r_p, Jacobian<lie::SO2d>* J_r_R) const;
//   };
// i.e. one `const lie::Map<const Gk>&` per block, then `Residual&` (Eigen kResidualDim-vector), then
// one `Jacobian<Gk>*` per block (Eigen kResidualDim × Gk::kTangentDim, d r/dτk with xk ⊕ τk), each
// null when Ceres does not want it. It returns false when it cannot evaluate (Ceres then rejects
// the step).
//
// Minimal use:
//   using Cost = ceres_backend::CostFunctionOf<MyFactor>;      // = CostFunction<MyFactor, R2d, SO2d>
//   problem.AddResidualBlock(new Cost(my_factor), nullptr, p_block, R_block);
//   problem.SetManifold(R_block, new ceres_backend::LieManifold<lie::SO2d>);
//
// Invariants: the k-th parameter block stores a valid Gk (see lie::Map); a block with a manifold
// other than LieManifold<Gk> (or Euclidean for Rn) breaks the J_r_x·PlusJacobian = J_r_τ identity.
//
// WARNING
//  * The Jacobian pointers are to wolfpack's tangent Jacobians, not to Ceres's buffers: fill them
//    completely (every entry), the adapter copies them.
//  * Ceres's jacobians[k] may be null for a constant block even when others are requested: the
//    factor gets a null pointer for that block and must not compute it.
//  * CostFunction<F, G…> with a Factor that also declares Groups must list the same groups, in order.
#pragma once

#include <wolfpack/solver/ceres/ambient.hpp>

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/lie/map.hpp>
#include <wolfpack/meta/type_list.hpp>

#include <ceres/sized_cost_function.h>

#include <Eigen/Core>

#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

namespace wolfpack::ceres_backend {

/// The vocabulary of a factor over blocks of groups G... (factor/factor.hpp): derive from it.
template <int ResidualDim, class... G>
using FactorBlocks = FactorTypes<ResidualDim, G...>;
using wolfpack::TangentFactor;

namespace detail {
template <class Factor, class... G>
struct CheckTangentFactor {
  static_assert(TangentFactor<Factor, G...>,
                "wolfpack::ceres_backend::CostFunction<Factor, G...>: Factor needs `static constexpr int "
                "kResidualDim` and `bool operator()(const lie::Map<const G>&... x, Residual& r, Jacobian<G>*... "
                "J) const` with one view and one Jacobian pointer per block, in the order of G... (see "
                "FactorBlocks)");
  static constexpr bool value = true;
};

template <class Factor, class List>
inline constexpr bool kGroupsMatch = true;  // Factor declares no Groups: nothing to compare
template <class Factor, class List>
  requires requires { typename Factor::Groups; }
inline constexpr bool kGroupsMatch<Factor, List> = std::is_same_v<typename Factor::Groups, List>;

template <class Factor, class List>
struct CostFunctionOfImpl;  // an error here means Factor::Groups is not a meta::TypeList
}  // namespace detail

template <class Factor, class... G>
class CostFunction final : public ::ceres::SizedCostFunction<Factor::kResidualDim, G::kAmbientDim...> {
  static_assert(sizeof...(G) > 0, "wolfpack::ceres_backend::CostFunction<Factor, G...>: list at least one block group");
  static_assert(detail::CheckTangentFactor<Factor, G...>::value);
  static_assert(detail::kGroupsMatch<Factor, meta::TypeList<G...>>,
                "wolfpack::ceres_backend::CostFunction<Factor, G...>: G... differs from Factor::Groups; use "
                "CostFunctionOf<Factor> or list the same groups in the same order");

 public:
  using Types = FactorBlocks<Factor::kResidualDim, G...>;
  using Residual = typename Types::Residual;
  template <class Gk>
  using Jacobian = typename Types::template Jacobian<Gk>;
  static constexpr int kResidualDim = Factor::kResidualDim;
  static constexpr std::size_t kNumBlocks = sizeof...(G);

  explicit CostFunction(Factor factor) : factor_(std::move(factor)) {}

  const Factor& factor() const { return factor_; }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    return evaluate(parameters, residuals, jacobians, std::index_sequence_for<G...>{});
  }

 private:
  template <std::size_t... k>
  bool evaluate(double const* const* parameters, double* residuals, double** jacobians,
                std::index_sequence<k...>) const {
    std::tuple<Jacobian<G>...> J;  // tangent Jacobians, on the stack
    const bool want[kNumBlocks] = {(jacobians != nullptr && jacobians[k] != nullptr)...};
    Residual r;
    if (!factor_(lie::Map<const G>(parameters[k])..., r, (want[k] ? &std::get<k>(J) : nullptr)...)) return false;
    Eigen::Map<Residual>{residuals} = r;
    ((want[k] ? writeAmbientJacobian<G>(parameters[k], std::get<k>(J), jacobians[k]) : void()), ...);
    return true;
  }

  Factor factor_;
};

namespace detail {
template <class Factor, class... G>
struct CostFunctionOfImpl<Factor, meta::TypeList<G...>> {
  using type = CostFunction<Factor, G...>;
};
}  // namespace detail

/// CostFunction<Factor, G...> with G... = Factor::Groups.
template <class Factor>
using CostFunctionOf = typename detail::CostFunctionOfImpl<Factor, typename Factor::Groups>::type;

}  // namespace wolfpack::ceres_backend
