// wolfpack/factor/prior_factor.hpp — a state block's Gaussian prior as a factor.
//
// What: PriorFactor<G> is r = W (x ⊖ mean) with J = W · d(x ⊖ mean)/dx, W the lower square-root
// information of the prior's covariance (sqrtInformation, factor.hpp); priorFactorOf(block) makes
// it from a StateBlock's prior. The Ceres back-end turns every block prior into one, and
// marginalization linearizes the priors of the blocks it removes with the same one.
//
// Minimal use: std::optional<PriorFactor<G>> f = priorFactorOf(block);   // nullopt: no prior
//
// Invariants: a prior that setPrior accepted always yields a factor (it checks Σ the same way).
#pragma once

#include <wolfpack/factor/factor.hpp>
#include <wolfpack/lie/map.hpp>

#include <Eigen/Core>

#include <optional>

namespace wolfpack {

template <class G>
struct PriorFactor : FactorTypes<G::kTangentDim, G> {
  using Base = FactorTypes<G::kTangentDim, G>;
  G mean;
  Eigen::Matrix<double, G::kTangentDim, G::kTangentDim> sqrt_info;
  bool operator()(const lie::Map<const G>& x, typename Base::Residual& r, typename Base::template Jacobian<G>* J) const {
    typename G::Jacobian J_d_x;
    const typename G::Tangent d = x.minus(mean, J ? &J_d_x : nullptr);
    r = sqrt_info * d;
    if (J) *J = sqrt_info * J_d_x;
    return true;
  }
};

/// The block's prior as a factor; nullopt without a prior (or, never after setPrior, a Σ that is
/// not positive definite).
template <class Block>
std::optional<PriorFactor<typename Block::Group>> priorFactorOf(const Block& b) {
  if (!b.hasPrior()) return std::nullopt;
  const auto W = sqrtInformation(b.prior()->covariance);
  if (!W) return std::nullopt;
  PriorFactor<typename Block::Group> f;
  f.mean = b.prior()->mean;
  f.sqrt_info = *W;
  return f;
}

}  // namespace wolfpack
