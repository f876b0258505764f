#include <catch2/catch.hpp>

#include <type_traits>

#include "wolfpack/lie/rn.hpp"
#include "wolfpack/lie/se2.hpp"
#include "wolfpack/lie/se3.hpp"
#include "wolfpack/lie/so2.hpp"
#include "wolfpack/lie/so3.hpp"
#include "wolfpack/meta/fixed_string.hpp"
#include "wolfpack/state/state_key.hpp"

namespace {
using namespace wolfpack;
namespace lie = wolfpack::lie;

// Groups per space dimension.
static_assert(std::is_same_v<key::P::Group<double, 2>, lie::Rn<double, 2>>);
static_assert(std::is_same_v<key::P::Group<float, 3>, lie::Rn<float, 3>>);
static_assert(std::is_same_v<key::O::Group<double, 2>, lie::SO2<double>>);
static_assert(std::is_same_v<key::O::Group<double, 3>, lie::SO3<double>>);
static_assert(std::is_same_v<key::V::Group<double, 3>, lie::Rn<double, 3>>);
static_assert(std::is_same_v<key::ImuBias::Group<double, 3>, lie::Rn<double, 6>>);
static_assert(std::is_same_v<key::ImuBias::Group<double, 2>, lie::Rn<double, 6>>);
static_assert(std::is_same_v<key::Intrinsics<4>::Group<double, 2>, lie::Rn<double, 4>>);
static_assert(std::is_same_v<key::ExtrinsicP::Group<double, 3>, lie::Rn<double, 3>>);
static_assert(std::is_same_v<key::ExtrinsicO::Group<double, 2>, lie::SO2<double>>);
static_assert(std::is_same_v<key::Extrinsics::Group<double, 2>, lie::SE2<double>>);
static_assert(std::is_same_v<key::Extrinsics::Group<double, 3>, lie::SE3<double>>);
static_assert(std::is_same_v<KeyGroup<key::O, Space3f>, lie::SO3<float>>);
static_assert(std::is_same_v<KeyGroup<key::P, Space2d>, lie::Rn<double, 2>>);

// ImuBias layout: acc then gyro.
static_assert(key::ImuBias::kAccOffset == 0 && key::ImuBias::kGyroOffset == 3);

// Names.
static_assert(key::P::kName == "P" && key::O::kName == "O" && key::V::kName == "V");
static_assert(key::ImuBias::kName == "B" && key::Intrinsics<2>::kName == "I");
static_assert(meta::NamesUnique<meta::TypeList<key::P, key::O, key::V, key::ImuBias, key::Intrinsics<3>,
                                               key::ExtrinsicP, key::ExtrinsicO, key::Extrinsics>>);

// The concept, on the library's keys and on one of your own.
struct Depth {
  static constexpr meta::FixedString kName{"D"};
  template <class S, int Dim>
  using Group = lie::Rn<S, 1>;
};
struct NotAKey {
  static constexpr meta::FixedString kName{"X"};
};
static_assert(StateKey<key::P> && StateKey<key::O> && StateKey<key::ImuBias> && StateKey<key::Intrinsics<5>>);
static_assert(StateKey<Depth>);
static_assert(!StateKey<NotAKey> && !StateKey<int>);
}  // namespace

TEST_CASE("state keys: names and tangent sizes per space", "[state][key]") {
  CHECK(key::P::kName.view() == "P");
  CHECK(key::ExtrinsicO::kName.view() == "Os");
  CHECK(KeyGroup<key::O, Space2d>::kTangentDim == 1);
  CHECK(KeyGroup<key::O, Space3d>::kTangentDim == 3);
  CHECK(KeyGroup<key::O, Space3d>::kAmbientDim == 4);
  CHECK(KeyGroup<key::ImuBias, Space3d>::kTangentDim == 6);
  CHECK(KeyGroup<key::Extrinsics, Space3d>::kTangentDim == 6);
  CHECK(KeyGroup<key::Extrinsics, Space2d>::kTangentDim == 3);
}
