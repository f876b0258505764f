// tests/solver/solver_test_common.hpp — parameter-block storage for a list of groups, as Ceres sees it.
//
// BlockSet<TypeList<G...>>: one contiguous array holding every block's coefficients, the pointers
// Ceres gets (parameters[k]), the projection π of a raw ambient vector onto the product manifold
// (each block through its normalizing constructor), and one LieManifold per non-Euclidean block.
#pragma once

#include <wolfpack/lie/lie.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/solver/ceres/ambient.hpp>
#include <wolfpack/solver/ceres/manifold.hpp>

#include <ceres/manifold.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <tuple>
#include <utility>
#include <vector>

namespace wolfpack::test {

template <class List>
struct BlockSet;

template <class... G>
struct BlockSet<meta::TypeList<G...>> {
  static constexpr std::size_t kNumBlocks = sizeof...(G);
  static constexpr int kTotalAmbient = (G::kAmbientDim + ...);
  static constexpr int kTotalTangent = (G::kTangentDim + ...);
  static constexpr std::array<int, kNumBlocks> kAmbientDims{G::kAmbientDim...};
  static constexpr std::array<int, kNumBlocks> kOffsets = [] {
    std::array<int, kNumBlocks> o{};
    int a = 0;
    for (std::size_t k = 0; k < kNumBlocks; ++k) {
      o[k] = a;
      a += kAmbientDims[k];
    }
    return o;
  }();
  using Ambient = Eigen::Matrix<double, kTotalAmbient, 1>;

  Ambient values = Ambient::Zero();
  std::tuple<ceres_backend::LieManifold<G>...> lie_manifolds;

  double* block(std::size_t k) { return values.data() + kOffsets[k]; }
  const double* block(std::size_t k) const { return values.data() + kOffsets[k]; }
  /// parameters[k] for Ceres (valid while this BlockSet lives and is not moved).
  std::array<double*, kNumBlocks> pointers() {
    std::array<double*, kNumBlocks> p{};
    for (std::size_t k = 0; k < kNumBlocks; ++k) p[k] = block(k);
    return p;
  }

  /// π(y): each block's coefficients through its group's normalizing constructor.
  static Ambient project(const Ambient& y) {
    Ambient out;
    std::size_t k = 0;
    ((out.template segment<G::kAmbientDim>(kOffsets[k]) =
          G(typename G::Coeffs(y.template segment<G::kAmbientDim>(kOffsets[k]))).coeffs(),
      ++k),
     ...);
    return out;
  }

  /// One manifold per block: LieManifold<G> for groups, nullptr (Euclidean) for Rn.
  std::vector<const ceres::Manifold*> manifolds() const {
    return [&]<std::size_t... k>(std::index_sequence<k...>) {
      return std::vector<const ceres::Manifold*>{
          (ceres_backend::detail::IsRn<G>::value ? nullptr
                                                 : static_cast<const ceres::Manifold*>(&std::get<k>(lie_manifolds)))...};
    }(std::index_sequence_for<G...>{});
  }
};

}  // namespace wolfpack::test
