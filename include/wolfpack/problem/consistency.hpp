// wolfpack/problem/consistency.hpp — does each kind of factor agree with the others? Its whitened χ²
// per residual dimension at the current estimate: the rule for a sensor stream that is consistently
// far from the others (a frame mix-up), which no single datum shows.
//
// What: factorConsistency(tree) gives, per factor kind with factors in the tree (composition
// order), its name, count, residual dimensions, Σ‖r‖² (whitened, before the robust loss) and the
// largest ‖r‖²/dim of one factor. After a solve a consistent model has χ²/dim near 1 (a little
// below: the estimate fits the noise). **The rule**: a kind whose χ²/dim exceeds kDisagreement (9,
// residuals of 3σ RMS) disagrees with the rest of the model — fixes in another frame or unit, a
// noise model far too optimistic, a wrong calibration, a lever arm on the wrong side. Nothing is
// refused (the robust loss bounds the pull of each factor): it is reported, by Problem::health()
// and describe(Health), where the examples print it.
//
// Minimal use:
//   for (const FactorConsistency& c : factorConsistency(est.tree()))
//     if (c.disagrees()) std::cerr << c.factor << ": chi2/dim " << c.chi2PerDim() << '\n';
//
// WARNING
//  * Meaningful after a solve: before one, the estimate is the initial guess.
//  * Marginalization priors (run-time places) are not counted: their residual is a linearization
//    offset, not a measurement.
//  * Which kind is at fault is a guess: a mix-up shows in every kind that has to compromise with it
//    (after a solve the fix factors or the motion factors, whichever is weighted less).
#pragma once

#include <wolfpack/lie/map.hpp>
#include <wolfpack/meta/type_list.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace wolfpack {

struct FactorConsistency {
  static constexpr double kDisagreement = 9.0;  // χ²/dim above it: the kind disagrees (3σ RMS)
  std::string factor;      // the factor type's kName
  std::size_t count = 0;   // factors of the kind in the tree
  std::size_t dims = 0;    // their residual dimensions in all
  double chi2 = 0;         // Σ‖r‖², whitened, before the loss
  double max_per_dim = 0;  // the largest ‖r‖²/dim of one factor
  double chi2PerDim() const { return dims == 0 ? 0.0 : chi2 / static_cast<double>(dims); }
  bool disagrees() const { return chi2PerDim() > kDisagreement; }
};

namespace detail {
template <class F, class Node, class... G>
bool whitenedSquaredNorm(const Node& n, double& out, meta::TypeList<G...>) {
  typename F::Residual r = F::Residual::Zero();
  const bool ok = [&]<std::size_t... k>(std::index_sequence<k...>) {
    return n.factor(lie::Map<const G>(n.data[k])..., r, static_cast<typename F::template Jacobian<G>*>(nullptr)...);
  }(std::index_sequence_for<G...>{});
  out = r.squaredNorm();
  return ok && std::isfinite(out);
}
}  // namespace detail

template <class TreeT>
std::vector<FactorConsistency> factorConsistency(const TreeT& tree) {
  std::vector<FactorConsistency> out;
  meta::forEach<typename TreeT::FactorKinds>([&](auto kind) {
    using F = typename decltype(kind)::type;
    if constexpr (!requires { F::kRunTimePlaces; }) {
      FactorConsistency c;
      if constexpr (requires { F::kName; }) c.factor = std::string(F::kName.view());
      else c.factor = "?";
      tree.template factors<F>().forEach([&](auto, const auto& n) {
        double s = 0;
        if (!detail::whitenedSquaredNorm<F>(n, s, typename F::Groups{})) return;
        ++c.count;
        c.dims += static_cast<std::size_t>(F::kResidualDim);
        c.chi2 += s;
        c.max_per_dim = std::max(c.max_per_dim, s / F::kResidualDim);
      });
      if (c.count > 0) out.push_back(std::move(c));
    }
  });
  return out;
}

}  // namespace wolfpack
