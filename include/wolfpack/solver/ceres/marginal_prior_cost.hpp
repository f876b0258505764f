// wolfpack/solver/ceres/marginal_prior_cost.hpp — the marginalization prior (factor/marginal_prior.hpp)
// as a Ceres cost function: its sizes are known only at run time.
//
// What: MarginalPriorCost holds the prior and, per block, M(x) = d(π(y) ⊖ x)/dy of its group
// (ambient.hpp), so that J_r_x = J_r_τ · M(x) is the ambient Jacobian Ceres asks for, as
// CostFunction<F, G...> does for the compile-time factors.
//
// Minimal use: the back-end makes one per MarginalPrior of the tree (backend.hpp, translate()).
#pragma once

#include <wolfpack/factor/marginal_prior.hpp>
#include <wolfpack/solver/ceres/ambient.hpp>

#include <ceres/cost_function.h>

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace wolfpack::ceres_backend {

class MarginalPriorCost final : public ::ceres::CostFunction {
 public:
  /// Writes M(x) (tangent × ambient, row-major) of one block's group.
  using MinusJacobianFn = void (*)(const double* x, double* M);

  template <class G>
  static void minusJacobianOf(const double* x, double* M) {
    Eigen::Map<Eigen::Matrix<double, G::kTangentDim, G::kAmbientDim, Eigen::RowMajor>>{M} = minusJacobian<G>(x);
  }

  MarginalPriorCost(MarginalPrior prior, std::vector<MinusJacobianFn> minus_jacobians)
      : prior_(std::move(prior)), minus_jacobians_(std::move(minus_jacobians)) {
    set_num_residuals(prior_.residualSize());
    for (const auto& b : prior_.blocks) mutable_parameter_block_sizes()->push_back(b.ambient);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    std::vector<Eigen::MatrixXd> J_tau(jacobians ? prior_.blocks.size() : 0);
    if (!prior_.evaluate(parameters, residuals, jacobians ? J_tau.data() : nullptr)) return false;
    if (!jacobians) return true;
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    for (std::size_t k = 0; k < prior_.blocks.size(); ++k) {
      if (!jacobians[k]) continue;
      const auto& b = prior_.blocks[k];
      RowMajor M(b.tangent, b.ambient);
      minus_jacobians_[k](parameters[k], M.data());
      Eigen::Map<RowMajor>(jacobians[k], prior_.residualSize(), b.ambient) = J_tau[k].lazyProduct(M);
    }
    return true;
  }

  const MarginalPrior& prior() const { return prior_; }

 private:
  MarginalPrior prior_;
  std::vector<MinusJacobianFn> minus_jacobians_;
};

}  // namespace wolfpack::ceres_backend
