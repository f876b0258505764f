// wolfpack/factor/marginal_prior.hpp — the Gaussian prior that marginalization leaves behind: a
// factor whose blocks are known only at run time.
//
// What: when a keyframe leaves a window, the information its factors held about the blocks that stay
// (its Markov blanket: the next keyframe, calibrations, landmarks) is kept as one linear residual
//   r(x) = r̄ + J (x ⊖ x̄),   x = (x_1 … x_n) the blanket's blocks, x̄ their values when marginalized,
// in square-root form (Jᵀ J = the Schur complement H*, Jᵀ r̄ = its gradient g*; problem/
// marginalization.hpp computes them). ⊖ is each block's group minus, so the prior is right on any
// group; J stays the one computed at x̄ (first-estimate Jacobians on the blanket), and the tangent
// Jacobian of block k is J_k · J_⊖(x_k), exact for the residual as written.
// Each block carries its sizes, x̄ and the minus of its group as a function pointer (set from the
// typed block that it was made from), so the factor is one type for every composition.
//
// Minimal use: problem/marginalization.hpp makes them, Tree::addMarginalPrior places them, the Ceres
// back-end evaluates them through evaluate().
//
// Invariants: J has Σ tangent sizes columns and as many rows as r̄ (the rank of H*, ≤ the columns).
#pragma once

#include <wolfpack/lie/map.hpp>
#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/meta/type_list.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace wolfpack {

struct MarginalPrior {
  static constexpr meta::FixedString kName{"MarginalPrior"};
  using Blocks = meta::TypeList<>;  // no compile-time places: Tree::addMarginalPrior takes them
  static constexpr bool kRunTimePlaces = true;

  /// τ = x ⊖ x̄ and, when J is not null, dτ/dδ at x (row-major, tangent × tangent).
  using MinusFn = void (*)(const double* x, const double* x_bar, double* tau, double* J);
  struct Block {
    int tangent = 0, ambient = 0;
    Eigen::VectorXd x_bar;  // ambient coefficients at marginalization
    MinusFn minus = nullptr;
  };

  std::vector<Block> blocks;
  Eigen::MatrixXd J;     // rank × Σ tangent
  Eigen::VectorXd r_bar; // rank

  int residualSize() const { return static_cast<int>(r_bar.size()); }

  /// r at the blocks' current values x[k]; J_tau[k] (rank × tangent_k, column-major), when not null,
  /// receives dr/dδ_k.
  bool evaluate(const double* const* x, double* r, Eigen::MatrixXd* J_tau) const {
    Eigen::Map<Eigen::VectorXd> res(r, residualSize());
    res = r_bar;
    int col = 0;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const Block& b = blocks[k];
      Eigen::VectorXd tau(b.tangent);
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J_minus(b.tangent, b.tangent);
      b.minus(x[k], b.x_bar.data(), tau.data(), J_tau ? J_minus.data() : nullptr);
      res += J.middleCols(col, b.tangent).lazyProduct(tau);  // lazyProduct: no GEMM/GEMV kernels to compile
      if (J_tau) J_tau[k] = J.middleCols(col, b.tangent).lazyProduct(J_minus);
      col += b.tangent;
    }
    return res.allFinite();
  }

  /// The minus of group G, for Block::minus.
  template <class G>
  static void minusOf(const double* x, const double* x_bar, double* tau, double* J) {
    const G a{lie::Map<const G>(x)}, b{lie::Map<const G>(x_bar)};
    typename G::Jacobian J_a;
    Eigen::Map<typename G::Tangent>{tau} = a.minus(b, J ? &J_a : nullptr);
    if (J) Eigen::Map<Eigen::Matrix<double, G::kTangentDim, G::kTangentDim, Eigen::RowMajor>>{J} = J_a;
  }
};

}  // namespace wolfpack
