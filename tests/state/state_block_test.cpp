#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "wolfpack/lie/rn.hpp"
#include "wolfpack/lie/so2.hpp"
#include "wolfpack/lie/so3.hpp"
#include "wolfpack/state/state_block.hpp"

using wolfpack::PriorStatus;
using wolfpack::StateBlock;
namespace lie = wolfpack::lie;

// Every member of the class template compiles for each group (explicit instantiation).
template class wolfpack::StateBlock<lie::SO3d>;
template class wolfpack::StateBlock<lie::SO2d>;
template class wolfpack::StateBlock<lie::R3d>;
template class wolfpack::StateBlock<lie::Rn<float, 6>>;

static_assert(StateBlock<lie::SO3d>::kTangentDim == 3 && StateBlock<lie::SO3d>::kAmbientDim == 4);
static_assert(StateBlock<lie::SO2d>::kTangentDim == 1 && StateBlock<lie::SO2d>::kAmbientDim == 2);
static_assert(StateBlock<lie::R3d>::kTangentDim == 3 && StateBlock<lie::R3d>::kAmbientDim == 3);
// Address stability is enforced: no copy, no move.
static_assert(!std::is_copy_constructible_v<StateBlock<lie::SO3d>>);
static_assert(!std::is_move_constructible_v<StateBlock<lie::SO3d>>);
static_assert(!std::is_copy_assignable_v<StateBlock<lie::SO3d>>);
static_assert(!std::is_move_assignable_v<StateBlock<lie::SO3d>>);
static_assert(wolfpack::LieGroupType<lie::SO3d> && !wolfpack::LieGroupType<Eigen::Vector3d>);

TEST_CASE("StateBlock: default is the identity, estimated, without prior", "[state][block]") {
  const StateBlock<lie::SO3d> R;
  CHECK(R.value().isApprox(lie::SO3d::identity(), 1e-15));
  CHECK(R.coeffs() == Eigen::Vector4d(0, 0, 0, 1));
  CHECK_FALSE(R.fixed());
  CHECK_FALSE(R.hasPrior());
  const StateBlock<lie::R3d> p;
  CHECK(p.coeffs() == Eigen::Vector3d::Zero());
}

TEST_CASE("StateBlock: plus is the group's right plus, in place", "[state][block]") {
  const lie::SO3d R0 = lie::SO3d::exp(Eigen::Vector3d(0.1, -0.2, 0.3));
  StateBlock<lie::SO3d> R(R0);
  const Eigen::Vector3d tau(0.01, 0.02, -0.03);
  R.plus(tau);
  CHECK(R.value().isApprox(R0.compose(lie::SO3d::exp(tau)), 1e-14));  // X·Exp(τ), not Exp(τ)·X
  CHECK_FALSE(R.value().isApprox(lie::SO3d::exp(tau).compose(R0), 1e-6));
  CHECK((R.minus(R0) - tau).norm() < 1e-14);
  CHECK(std::abs(R.coeffs().norm() - 1.0) < 1e-14);

  StateBlock<lie::R3d> p(lie::R3d(Eigen::Vector3d(1, 2, 3)));
  p.plus(Eigen::Vector3d(0.5, 0, -1));
  CHECK(p.coeffs() == Eigen::Vector3d(1.5, 2, 2));

  StateBlock<lie::SO2d> th(lie::SO2d(0.5));
  th.plus(Eigen::Matrix<double, 1, 1>(0.25));
  CHECK(std::abs(th.value().log()(0) - 0.75) < 1e-14);
}

TEST_CASE("StateBlock: minus between blocks", "[state][block]") {
  const StateBlock<lie::SO3d> a(lie::SO3d::exp(Eigen::Vector3d(0, 0, 0.4)));
  const StateBlock<lie::SO3d> b(lie::SO3d::exp(Eigen::Vector3d(0, 0, 0.1)));
  CHECK((a.minus(b) - Eigen::Vector3d(0, 0, 0.3)).norm() < 1e-14);  // a ⊖ b = Log(b⁻¹·a)
}

TEST_CASE("StateBlock: data() is stable and is the storage of value() and map()", "[state][block]") {
  StateBlock<lie::SO3d> R;
  const double* const address = R.data();
  R.plus(Eigen::Vector3d(0.3, 0, 0));
  R.setValue(lie::SO3d::exp(Eigen::Vector3d(0, 0.2, 0)));
  R.fix();
  REQUIRE(R.setPrior(lie::SO3d::identity(), Eigen::Matrix3d::Identity()) == PriorStatus::kOk);
  CHECK(R.data() == address);
  CHECK(R.map().data() == address);
  CHECK(std::as_const(R).map().data() == address);

  // A solver writing the parameter block in place is seen by value().
  const lie::SO3d target = lie::SO3d::exp(Eigen::Vector3d(-0.1, 0.1, 0.5));
  Eigen::Map<Eigen::Vector4d>(R.data()) = target.coeffs();
  CHECK(R.value().isApprox(target, 1e-15));

  // Writing through the map is seen too.
  R.map() = lie::SO3d::identity();
  CHECK(R.coeffs() == Eigen::Vector4d(0, 0, 0, 1));
  R.map() += Eigen::Vector3d(0, 0, 0.2);
  CHECK((R.value().log() - Eigen::Vector3d(0, 0, 0.2)).norm() < 1e-14);
}

TEST_CASE("StateBlock: the fixed flag", "[state][block]") {
  StateBlock<lie::R3d> p;
  CHECK_FALSE(p.fixed());
  p.fix();
  CHECK(p.fixed());
  p.unfix();
  CHECK_FALSE(p.fixed());
  p.setFixed(true);
  CHECK(p.fixed());
  p.plus(Eigen::Vector3d(1, 0, 0));  // the flag is for the solver, not a write lock
  CHECK(p.coeffs() == Eigen::Vector3d(1, 0, 0));
  CHECK(p.fixed());
}

TEST_CASE("StateBlock: a prior is checked before it is kept", "[state][block]") {
  StateBlock<lie::SO3d> R;
  const lie::SO3d mean = lie::SO3d::exp(Eigen::Vector3d(0.1, 0, 0));
  Eigen::Matrix3d cov = Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal();
  cov(0, 1) = cov(1, 0) = 0.005;

  REQUIRE(R.setPrior(mean, cov) == PriorStatus::kOk);
  REQUIRE(R.hasPrior());
  CHECK(R.prior()->mean.isApprox(mean, 1e-15));
  CHECK(R.prior()->covariance == cov);

  Eigen::Matrix3d asymmetric = cov;
  asymmetric(0, 2) = 0.001;
  CHECK(R.setPrior(mean, asymmetric) == PriorStatus::kNotSymmetric);
  Eigen::Matrix3d indefinite = cov;
  indefinite(2, 2) = -0.03;
  CHECK(R.setPrior(mean, indefinite) == PriorStatus::kNotPositiveDefinite);
  CHECK(R.setPrior(mean, Eigen::Matrix3d::Zero()) == PriorStatus::kNotPositiveDefinite);
  Eigen::Matrix3d with_nan = cov;
  with_nan(1, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(R.setPrior(mean, with_nan) == PriorStatus::kNotFinite);
  // Refused priors leave the previous one in place.
  REQUIRE(R.hasPrior());
  CHECK(R.prior()->covariance == cov);

  R.clearPrior();
  CHECK_FALSE(R.hasPrior());
}
