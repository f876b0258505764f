// tests/lie/lie_test_common.hpp — the group list and the sample points shared by the lie tests.
#pragma once

#include "support/jacobian_check.hpp"

#include <wolfpack/lie/lie.hpp>

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace wolfpack::test {

namespace lie = wolfpack::lie;

/// Every group, plus a Bundle mixing a vector, a 3D rotation and a planar pose.
using TestBundle = lie::Bundle<lie::R3d, lie::SO3d, lie::SE2d>;
using AllGroups = std::tuple<lie::SO2d, lie::SE2d, lie::SO3d, lie::SE3d, lie::SE23d, lie::R3d, TestBundle>;

/// G with the scalar of V (a group, a vector or a scalar): how generic lambdas name the group.
template <class G, class V>
using GroupLike = typename lie::detail::Traits<G>::template Rebind<ScalarOf<PlainOf<V>>>;

template <class G>
inline constexpr bool kActs = requires(const G& g, const typename G::Point& p) { g.act(p); };
template <class G>
inline constexpr bool kHasHat = requires(const typename G::Tangent& t) { G::hat(t); };

/// Where the rotation angles sit in G's tangent: calls f(offset, size) for each rotation part.
template <class G>
struct RotationParts {
  template <class F>
  static void forEach(F&&) {}  // Rn: none
};
template <>
struct RotationParts<lie::SO2d> {
  template <class F>
  static void forEach(F&& f) { f(0, 1); }
};
template <>
struct RotationParts<lie::SE2d> {
  template <class F>
  static void forEach(F&& f) { f(2, 1); }
};
template <>
struct RotationParts<lie::SO3d> {
  template <class F>
  static void forEach(F&& f) { f(0, 3); }
};
template <>
struct RotationParts<lie::SE3d> {
  template <class F>
  static void forEach(F&& f) { f(3, 3); }
};
template <>
struct RotationParts<lie::SE23d> {
  template <class F>
  static void forEach(F&& f) { f(6, 3); }
};
template <class... G>
struct RotationParts<lie::Bundle<G...>> {
  template <class F>
  static void forEach(F&& f) {
    using Tr = lie::detail::Traits<lie::Bundle<G...>>;
    std::size_t i = 0;
    ((RotationParts<G>::forEach([&](int o, int n) { f(int(Tr::kTangentOffsets[i]) + o, n); }), ++i), ...);
  }
};

template <class T>
struct Sample {
  std::string name;
  T value;
};

inline std::mt19937& rng() {
  static std::mt19937 gen(20240521u);
  return gen;
}

template <class V>
V randomVector(double scale = 1.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  V v;
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = scale * u(rng());
  return v;
}

/// τ with every rotation part of norm `angle` (translations random).
template <class G>
typename G::Tangent tangentWithAngle(double angle) {
  typename G::Tangent t = randomVector<typename G::Tangent>();
  RotationParts<G>::forEach([&](int o, int n) {
    double norm2 = 0;
    for (int i = o; i < o + n; ++i) norm2 += t[i] * t[i];
    for (int i = o; i < o + n; ++i) t[i] *= angle / std::sqrt(norm2);
  });
  return t;
}

/// Tangent samples: the identity, near-identity (1e-9, 1e-4), random (rotation angles < π), and
/// rotation angles of norm `large`.
template <class G>
std::vector<Sample<typename G::Tangent>> tangentSamples(double large = M_PI - 1e-3) {
  using T = typename G::Tangent;
  return {{"identity", T::Zero()},
          {"tiny (1e-9)", randomVector<T>(1e-9)},
          {"near identity (1e-4)", randomVector<T>(1e-4)},
          {"random", randomVector<T>()},
          {"random (1.5)", randomVector<T>(1.5)},
          {"large angle", tangentWithAngle<G>(large)}};
}

}  // namespace wolfpack::test
