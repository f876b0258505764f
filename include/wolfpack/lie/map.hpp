// wolfpack/lie/map.hpp — lie::Map<G> and lie::Map<const G>: a group element viewed in raw storage.
//
// What: a view over kAmbientDim scalars owned by someone else (a solver's parameter block, a state
// block, a buffer of poses) that has every operation of G. Operations return G values; a Map<G> can
// be assigned from a G (writing the storage) and converts to a G (copying it).
//
// Minimal use:
//   double block[4] = {0, 0, 0, 1};                  // SO3: quaternion x y z w
//   lie::Map<lie::SO3d> R(block);
//   R += tau;                                         // block now holds R ⊕ τ
//   lie::Map<const lie::SO3d> R0(block);              // read-only view
//   Eigen::Vector3d d = R0.minus(lie::SO3d::identity());
//
// Invariants: the storage must hold a valid element (unit quaternion, unit complex number …) in the
// layout of G::coeffs(); the Map never normalizes it. The storage needs no alignment.
//
// WARNING:
//   * A Map does not own its storage: the pointer must outlive the Map.
//   * Copying a Map copies the view (like Eigen::Map); assigning a Map to a Map copies the values.
//   * `coeffs()` of a Map is an Eigen::Map, not a `const Coeffs&`.
#pragma once

#include <wolfpack/lie/detail/lie_group_base.hpp>

#include <Eigen/Core>

#include <type_traits>

namespace wolfpack::lie {

template <class G>
class Map : public detail::Traits<std::remove_const_t<G>>::template Base<Map<G>> {
  using Plain = std::remove_const_t<G>;
  static constexpr bool kConst = std::is_const_v<G>;

 public:
  using Scalar = typename detail::Traits<Plain>::Scalar;
  using Coeffs = Eigen::Matrix<Scalar, detail::Traits<Plain>::kAmbientDim, 1>;
  using Storage = Eigen::Map<std::conditional_t<kConst, const Coeffs, Coeffs>>;
  using Pointer = std::conditional_t<kConst, const Scalar*, Scalar*>;

  explicit Map(Pointer data) : coeffs_(data) {}
  Map(const Map&) = default;  // a second view of the same storage

  // The `if constexpr` below repeats the requires-clause because clang 14 instantiates a constrained
  // member's body in an explicit instantiation of Map<const G> (tests/lie/instantiation_test.cpp).

  /// Writes `g` into the storage.
  Map& operator=(const Plain& g) requires(!kConst) {
    if constexpr (!kConst) coeffs_ = g.coeffs();
    return *this;
  }
  /// Copies the values (not the pointer), as Eigen::Map does.
  Map& operator=(const Map& other) requires(!kConst) {
    if constexpr (!kConst) coeffs_ = other.coeffs();
    return *this;
  }

  /// A copy of the element.
  operator Plain() const { return Plain(Coeffs(coeffs_), detail::kUnchecked); }

  const Storage& coeffs() const { return coeffs_; }
  const Scalar* data() const { return coeffs_.data(); }
  Pointer data() { return coeffs_.data(); }  // const Scalar* for a Map<const G>

 private:
  Storage coeffs_;
};

}  // namespace wolfpack::lie
