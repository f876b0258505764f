// The generic motion factor for every model: zero at ground truth, first-order correct off it, and
// every Jacobian (states at both ends, calibration at both ends) against numeric and autodiff.
#include "motion/model_fixtures.hpp"
#include "motion/motion_factor_check.hpp"

#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#include <catch2/catch.hpp>

using namespace wolfpack;
using namespace wolfpack::test;

TEMPLATE_LIST_TEST_CASE("motion: factor zero at ground truth, Jacobians exact", "[motion][factor]", AllModels) {
  using Fx = typename TestType::Fx;
  using Model = typename TestType::template Model<double>;
  using Factor = motion::MotionFactor<Model>;
  const Model model = Fx::template model<double>();
  motion::Preintegrator<TestType::template Model, double, 256> pre(model);
  pre.reset(TimeStamp::fromSeconds(2.0), Fx::calib());
  Rng rng(17);
  for (int k = 1; k <= 150; ++k)
    REQUIRE(pre.integrate(TimeStamp::fromSeconds(2.0 + k * Fx::dt), Fx::data(rng)) == motion::Status::kOk);
  const Factor factor(model, pre.result());
  REQUIRE(factor.valid());

  const auto x_i = Model::State::identity().plus(uniform<typename Model::State::Tangent>(rng, -1, 1));
  const auto c_i = Fx::calib();
  const auto x_j = pre.state(x_i);  // ground truth: x_j = x_i ⊞ Δ̄, calibration unchanged
  CHECK(factor.residual(x_i, x_j, c_i, c_i).norm() < 1e-8);

  // Off the truth: a small step τ in x_j moves the residual by J τ, and not by nothing.
  typename Factor::J_res_state J_xi, J_xj;
  typename Factor::J_res_calib J_ci, J_cj;
  const auto tau = uniform<typename Model::State::Tangent>(rng, -1e-4, 1e-4);
  const auto r_off = factor.residual(x_i, x_j.plus(tau), c_i, c_i);
  (void)factor.residual(x_i, x_j, c_i, c_i, &J_xi, &J_xj, &J_ci, &J_cj);
  CHECK(r_off.norm() > 1e-3 * (J_xj * tau).norm());
  CHECK((r_off - J_xj * tau).norm() < 1e-3 * (J_xj * tau).norm());

  // Jacobians away from the truth, where the error is not zero.
  const auto x_j_off = x_j.plus(uniform<typename Model::State::Tangent>(rng, -0.05, 0.05));
  typename Model::Calib c_j = c_i;
  if constexpr (Model::kCalibDim > 0) c_j += Model::Calib::Constant(0.003);
  const auto c_i_off = typename Model::Calib(c_i - 0.5 * (c_j - c_i));
  // The factor on another scalar, for autodiff: the same motion and model, cast.
  checkMotionFactorJacobians(factor, [&](auto tag) {
    using T = typename decltype(tag)::type;
    return factor.cast(Fx::template model<T>());
  }, x_i, x_j_off, c_i_off, c_j);
}

TEST_CASE("motion: factor refuses a singular covariance", "[motion][factor]") {
  // An empty buffer has Q_Δ = 0: no information, so the factor is not valid.
  motion::Preintegrator<motion::Odom2d, double, 8> pre;
  pre.reset(TimeStamp::fromSeconds(1.0));
  const motion::MotionFactor<motion::Odom2d<double>> f(pre.model(), pre.result());
  CHECK_FALSE(f.valid());
}
