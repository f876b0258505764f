#include <catch2/catch.hpp>

#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "wolfpack/lie/rn.hpp"
#include "wolfpack/lie/so2.hpp"
#include "wolfpack/lie/so3.hpp"
#include "wolfpack/state/state_composite.hpp"

using namespace wolfpack;
namespace lie = wolfpack::lie;

using Frame3 = StateComposite<Space3d, key::P, key::O, key::V>;
using Frame2 = StateComposite<Space2d, key::P, key::O>;
using Imu = StateComposite<Space3f, key::ImuBias>;
using Nothing = StateComposite<Space3d>;

template class wolfpack::StateComposite<Space3d, key::P, key::O, key::V>;
template class wolfpack::StateComposite<Space2d, key::P, key::O>;

static_assert(Frame3::kSize == 3 && Frame3::kTangentDim == 9 && Frame3::kAmbientDim == 10);
static_assert(Frame2::kTangentDim == 3 && Frame2::kAmbientDim == 4);
static_assert(Imu::kTangentDim == 6 && std::is_same_v<Imu::Scalar, float>);
static_assert(Nothing::kTangentDim == 0);
static_assert(Frame3::kTangentOffset<key::P> == 0 && Frame3::kTangentOffset<key::O> == 3 &&
              Frame3::kTangentOffset<key::V> == 6);
static_assert(Frame2::kTangentOffset<key::O> == 2);
static_assert(Frame3::kHasKey<key::V> && !Frame2::kHasKey<key::V>);
static_assert(std::is_same_v<Frame3::GroupOf<key::O>, lie::SO3d>);
static_assert(std::is_same_v<Frame2::BlockOf<key::O>, StateBlock<lie::SO2d>>);
static_assert(std::is_same_v<decltype(std::declval<Frame3&>().get<"O">()), StateBlock<lie::SO3d>&>);
static_assert(!std::is_move_constructible_v<Frame3>);

TEST_CASE("StateComposite: blocks by key and by name, constructed from values", "[state][composite]") {
  const lie::SO3d R = lie::SO3d::exp(Eigen::Vector3d(0.1, 0.2, 0.3));
  Frame3 x(lie::R3d(Eigen::Vector3d(1, 2, 3)), R, lie::R3d(Eigen::Vector3d(4, 5, 6)));
  CHECK(x.get<key::P>().coeffs() == Eigen::Vector3d(1, 2, 3));
  CHECK(x.get<key::O>().value().isApprox(R, 1e-15));
  CHECK(x.get<key::V>().coeffs() == Eigen::Vector3d(4, 5, 6));
  CHECK(&x.get<"V">() == &x.get<key::V>());
  CHECK(&std::as_const(x).get<key::O>() == &x.get<key::O>());

  x.get<"V">().fix();
  CHECK(x.get<key::V>().fixed());
  CHECK_FALSE(x.get<key::P>().fixed());

  const Frame2 y;  // identity blocks
  CHECK(y.get<key::P>().coeffs() == Eigen::Vector2d::Zero());
  CHECK(y.get<key::O>().coeffs() == Eigen::Vector2d(1, 0));
}

TEST_CASE("StateComposite: plus and minus in tangent-concatenated key order", "[state][composite]") {
  const lie::SO3d R = lie::SO3d::exp(Eigen::Vector3d(0.1, 0.2, 0.3));
  Frame3 x(lie::R3d(Eigen::Vector3d(1, 2, 3)), R, lie::R3d(Eigen::Vector3d(4, 5, 6)));
  const Frame3 x0(lie::R3d(Eigen::Vector3d(1, 2, 3)), R, lie::R3d(Eigen::Vector3d(4, 5, 6)));

  Frame3::Tangent tau;
  tau << 0.1, 0.2, 0.3,  // δp
      0.01, -0.02, 0.03,  // δθ
      -1, 0, 1;           // δv
  x.plus(tau);
  CHECK(x.get<key::P>().coeffs() == Eigen::Vector3d(1.1, 2.2, 3.3));
  CHECK(x.get<key::O>().value().isApprox(R.plus(Eigen::Vector3d(0.01, -0.02, 0.03)), 1e-15));
  CHECK(x.get<key::V>().coeffs() == Eigen::Vector3d(3, 5, 7));
  CHECK((x.minus(x0) - tau).norm() < 1e-14);
  CHECK(x0.minus(x0).isZero());
}

TEST_CASE("StateComposite: forEachBlock visits every block in key order with its key", "[state][composite]") {
  Frame3 x;
  std::vector<std::string> names;
  std::vector<int> dims;
  std::vector<const double*> addresses;
  x.forEachBlock([&](auto key, auto& block) {
    using K = typename decltype(key)::type;
    names.emplace_back(K::kName.view());
    dims.push_back(block.kTangentDim);
    addresses.push_back(block.data());
  });
  CHECK(names == std::vector<std::string>{"P", "O", "V"});
  CHECK(dims == std::vector<int>{3, 3, 3});
  CHECK(addresses == std::vector<const double*>{x.get<key::P>().data(), x.get<key::O>().data(), x.get<key::V>().data()});
  int count = 0;
  std::as_const(x).forEachBlock([&](auto, const auto&) { ++count; });
  CHECK(count == 3);
}

TEST_CASE("StateComposite: float scalar and an empty composite", "[state][composite]") {
  Imu b(lie::Rn<float, 6>((Eigen::Matrix<float, 6, 1>() << 0.1f, 0.2f, 0.3f, 0.01f, 0.02f, 0.03f).finished()));
  CHECK(b.get<key::ImuBias>().coeffs().segment<3>(key::ImuBias::kGyroOffset) == Eigen::Vector3f(0.01f, 0.02f, 0.03f));
  Nothing n;
  n.plus(Nothing::Tangent());
  CHECK(n.minus(n).size() == 0);
}
