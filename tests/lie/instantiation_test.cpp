// Every class template explicitly instantiated (Sophus' trick): every member compiles, for double
// and float, values and Maps. Also the printing header.
#include <wolfpack/lie/lie.hpp>
#include <wolfpack/lie/lie_io.hpp>

#include <catch2/catch.hpp>

#include <sstream>

namespace lie = wolfpack::lie;

template class wolfpack::lie::SO2<double>;
template class wolfpack::lie::Map<wolfpack::lie::SO2<double>>;
template class wolfpack::lie::Map<const wolfpack::lie::SO2<double>>;
template class wolfpack::lie::SO2<float>;
template class wolfpack::lie::Map<wolfpack::lie::SO2<float>>;
template class wolfpack::lie::Map<const wolfpack::lie::SO2<float>>;
template class wolfpack::lie::SE2<double>;
template class wolfpack::lie::Map<wolfpack::lie::SE2<double>>;
template class wolfpack::lie::Map<const wolfpack::lie::SE2<double>>;
template class wolfpack::lie::SE2<float>;
template class wolfpack::lie::Map<wolfpack::lie::SE2<float>>;
template class wolfpack::lie::Map<const wolfpack::lie::SE2<float>>;
template class wolfpack::lie::SO3<double>;
template class wolfpack::lie::Map<wolfpack::lie::SO3<double>>;
template class wolfpack::lie::Map<const wolfpack::lie::SO3<double>>;
template class wolfpack::lie::SO3<float>;
template class wolfpack::lie::Map<wolfpack::lie::SO3<float>>;
template class wolfpack::lie::Map<const wolfpack::lie::SO3<float>>;
template class wolfpack::lie::SE3<double>;
template class wolfpack::lie::Map<wolfpack::lie::SE3<double>>;
template class wolfpack::lie::Map<const wolfpack::lie::SE3<double>>;
template class wolfpack::lie::SE3<float>;
template class wolfpack::lie::Map<wolfpack::lie::SE3<float>>;
template class wolfpack::lie::Map<const wolfpack::lie::SE3<float>>;
template class wolfpack::lie::SE23<double>;
template class wolfpack::lie::Map<wolfpack::lie::SE23<double>>;
template class wolfpack::lie::Map<const wolfpack::lie::SE23<double>>;
template class wolfpack::lie::SE23<float>;
template class wolfpack::lie::Map<wolfpack::lie::SE23<float>>;
template class wolfpack::lie::Map<const wolfpack::lie::SE23<float>>;
template class wolfpack::lie::Rn<double, 1>;
template class wolfpack::lie::Map<wolfpack::lie::Rn<double, 1>>;
template class wolfpack::lie::Map<const wolfpack::lie::Rn<double, 1>>;
template class wolfpack::lie::Rn<double, 3>;
template class wolfpack::lie::Map<wolfpack::lie::Rn<double, 3>>;
template class wolfpack::lie::Map<const wolfpack::lie::Rn<double, 3>>;
template class wolfpack::lie::Rn<float, 6>;
template class wolfpack::lie::Map<wolfpack::lie::Rn<float, 6>>;
template class wolfpack::lie::Map<const wolfpack::lie::Rn<float, 6>>;
template class wolfpack::lie::Bundle<wolfpack::lie::R3d, wolfpack::lie::SO3d, wolfpack::lie::R3d>;
template class wolfpack::lie::Map<wolfpack::lie::Bundle<wolfpack::lie::R3d, wolfpack::lie::SO3d, wolfpack::lie::R3d>>;
template class wolfpack::lie::Map<const wolfpack::lie::Bundle<wolfpack::lie::R3d, wolfpack::lie::SO3d, wolfpack::lie::R3d>>;
template class wolfpack::lie::Bundle<wolfpack::lie::SE2f, wolfpack::lie::SO2f>;
template class wolfpack::lie::Map<wolfpack::lie::Bundle<wolfpack::lie::SE2f, wolfpack::lie::SO2f>>;
template class wolfpack::lie::Map<const wolfpack::lie::Bundle<wolfpack::lie::SE2f, wolfpack::lie::SO2f>>;
using BundleD = wolfpack::lie::Bundle<wolfpack::lie::R3d, wolfpack::lie::SO3d, wolfpack::lie::R3d>;

static_assert(lie::SO3d::kTangentDim == 3 && lie::SO3d::kAmbientDim == 4 && lie::SO3d::kDim == 3);
static_assert(lie::SE3d::kTangentDim == 6 && lie::SE3d::kAmbientDim == 7 && lie::SE3d::kDim == 3);
static_assert(lie::SE2d::kTangentDim == 3 && lie::SE2d::kAmbientDim == 4 && lie::SE2d::kDim == 2);
static_assert(lie::SO2d::kTangentDim == 1 && lie::SO2d::kAmbientDim == 2 && lie::SO2d::kDim == 2);
static_assert(lie::SE23d::kTangentDim == 9 && lie::SE23d::kAmbientDim == 10 && lie::SE23d::kDim == 3);
static_assert(lie::R3d::kTangentDim == 3 && lie::R3d::kAmbientDim == 3 && lie::R3d::kDim == 3);
static_assert(BundleD::kTangentDim == 9 && BundleD::kAmbientDim == 10);
static_assert(std::is_same_v<decltype(lie::SE3d().cast<float>()), lie::SE3f>);
static_assert(std::is_same_v<decltype(BundleD().cast<float>()), lie::Bundle<lie::R3f, lie::SO3f, lie::R3f>>);
static_assert(std::is_same_v<lie::Map<const lie::SO3d>::Group, lie::SO3d>);
static_assert(sizeof(lie::SE3d) == 7 * sizeof(double), "a value is its coefficients, nothing more");

TEST_CASE("lie: operator<< prints every group in its natural parameters", "[lie][io]") {
  std::ostringstream os;
  os << lie::SO2d(0.5) << " | " << lie::SE2d(1, 2, 0.5) << " | " << lie::SO3d() << " | "
     << lie::SE3d(Eigen::Vector3d(1, 2, 3), lie::SO3d()) << " | " << lie::R3d(Eigen::Vector3d(4, 5, 6)) << " | "
     << lie::Bundle<lie::R2d, lie::SO2d>();
  CHECK(os.str() ==
        "SO2(θ: 0.5) | SE2(x: 1, y: 2, θ: 0.5) | SO3(q_xyzw: 0 0 0 1) | SE3(p: 1 2 3, q_xyzw: 0 0 0 1) | "
        "R3(4 5 6) | Bundle(R2(0 0), SO2(θ: 0))");
  std::ostringstream os2;
  const double block[10] = {1, 2, 3, 4, 5, 6, 0, 0, 0, 1};
  os2 << lie::Map<const lie::SE23d>(block);
  CHECK(os2.str() == "SE23(p: 1 2 3, v: 4 5 6, q_xyzw: 0 0 0 1)");
}
