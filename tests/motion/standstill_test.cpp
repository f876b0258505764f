// Standstill: every motion model, fed a segment of samples that do not move, still gives an
// invertible delta covariance, so the motion processor creates the motion factor and the chain of
// keyframes stays connected (a singular one is refused as invalid: issue 14's MRCLAM cut).
#include "motion/model_fixtures.hpp"

#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

using namespace wolfpack;
using namespace wolfpack::test;

TEMPLATE_LIST_TEST_CASE("motion: a standstill keeps every model's motion factor valid", "[motion][standstill]",
                        AllModels) {
  using Fx = typename TestType::Fx;
  using Model = typename TestType::template Model<double>;
  const Model model = Fx::template model<double>();
  typename TestType::template Pre<> pre(model);
  const TimeStamp t0 = TimeStamp::fromSeconds(10.0);
  pre.reset(t0, Fx::calib());
  const auto u = Fx::standstill();
  for (int k = 1; k <= 70; ++k) {
    REQUIRE(pre.integrate(t0 + Duration::fromSeconds(k * Fx::dt), u) == motion::Status::kOk);
  }
  const motion::PreintegratedMotion<Model> m = pre.result();
  const Eigen::SelfAdjointEigenSolver<typename motion::ModelTypes<Model>::DeltaCov> eig(m.covariance);
  INFO(Fx::kName << ": eigenvalues of Q_Δ " << eig.eigenvalues().transpose());
  CHECK(eig.eigenvalues().minCoeff() > 0);
  const motion::MotionFactor<Model> f(model, m);
  CHECK(f.valid());
}

TEST_CASE("motion: the planar covariance floor is min_var_rate per second on each axis, and only that") {
  motion::TwistNoise<double> noise;
  noise.min_var_rate = 2e-6;
  const motion::Odom2dTwist<double> model(noise);
  motion::Preintegrator<motion::Odom2dTwist, double, 64> pre(model);
  const TimeStamp t0 = TimeStamp::fromSeconds(1.0);
  pre.reset(t0);
  for (int k = 1; k <= 50; ++k) REQUIRE(pre.integrate(t0 + Duration::fromSeconds(0.01 * k), Eigen::Vector2d::Zero()) == motion::Status::kOk);
  // At standstill J_δ_v = [1 0; 0 0; 0 1]·dt: the sample noise reaches x and θ, never y.
  const Eigen::Matrix3d Q = pre.covariance();
  CHECK(Q(1, 1) == Approx(2e-6 * 0.5).epsilon(1e-12));
  CHECK(Q(0, 0) == Approx(0.05 * 0.05 * 0.5 + 2e-6 * 0.5).epsilon(1e-9));
  CHECK(Q(2, 2) == Approx(0.05 * 0.05 * 0.5 + 2e-6 * 0.5).epsilon(1e-9));
}
