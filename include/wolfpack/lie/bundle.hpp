// wolfpack/lie/bundle.hpp — Bundle<G...>: the direct product of groups, as one group.
//
// What: lie::Bundle<G1, G2, …> stores the coefficients of its elements one after the other and acts
// element-wise: compose, inverse, exp, log, ⊕/⊖, between, adjoint and every Jacobian are
// block-diagonal, blocks in template order. Tangent = concatenation of the element tangents. It is
// how a composite state (IMU: Bundle<R3d, SO3d, R3d>, i.e. p, q, v) becomes a single manifold.
//
// Minimal use:
//   using State = wolfpack::lie::Bundle<wolfpack::lie::R3d, wolfpack::lie::SO3d>;
//   State x{wolfpack::lie::R3d(p), wolfpack::lie::SO3d(q)};         // braces: a variable, not a function
//   State y = x.plus(delta);                            // delta: 6-vector (δp, δθ)
//   Eigen::Vector3d p_y = y.element<0>().translation(); // element<I>() is a Map view
//
// Invariants: every element satisfies its own invariant; the elements share the scalar type.
// kDim is 0: a bundle does not act on points (no act(), hat(), vee()).
//
// WARNING:
//   * A Bundle of SE3 is not SE3 × nothing: Bundle<R3d, SO3d> (translation and rotation perturbed
//     independently) and SE3d are different manifolds with different Jacobians.
//   * element<I>() returns a view into the bundle: it dies with the bundle.
#pragma once

#include <wolfpack/lie/detail/lie_group_base.hpp>
#include <wolfpack/lie/map.hpp>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

namespace wolfpack::lie {

template <class... G>
class Bundle;

namespace detail {

template <class D>
class BundleBase;

/// f(std::integral_constant<std::size_t, I>{}) for I = 0 … N−1.
template <std::size_t N, class F>
inline void forEachIndex(F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) { (f(std::integral_constant<std::size_t, I>{}), ...); }
  (std::make_index_sequence<N>{});
}

template <class... G>
struct Traits<Bundle<G...>> {
  static_assert(sizeof...(G) > 0, "wolfpack::lie::Bundle<G...>: needs at least one group");
  using Scalar = typename std::tuple_element_t<0, std::tuple<G...>>::Scalar;
  static_assert((std::is_same_v<typename G::Scalar, Scalar> && ...),
                "wolfpack::lie::Bundle<G...>: all groups must have the same Scalar; cast them first");
  using Group = Bundle<G...>;
  static constexpr std::size_t kSize = sizeof...(G);
  static constexpr int kDim = 0;
  static constexpr int kTangentDim = (G::kTangentDim + ...);
  static constexpr int kAmbientDim = (G::kAmbientDim + ...);
  template <std::size_t I>
  using Element = std::tuple_element_t<I, std::tuple<G...>>;
  static constexpr std::array<int, kSize> kTangentOffsets = [] {
    std::array<int, kSize> o{};
    int acc = 0;
    std::size_t i = 0;
    ((o[i++] = acc, acc += G::kTangentDim), ...);
    return o;
  }();
  static constexpr std::array<int, kSize> kAmbientOffsets = [] {
    std::array<int, kSize> o{};
    int acc = 0;
    std::size_t i = 0;
    ((o[i++] = acc, acc += G::kAmbientDim), ...);
    return o;
  }();
  template <class D>
  using Base = BundleBase<D>;
  template <class T>
  using Rebind = Bundle<typename Traits<G>::template Rebind<T>...>;
};

template <class Derived>
class BundleBase : public LieGroupBase<Derived> {
  using Base = LieGroupBase<Derived>;
  using Tr = Traits<typename Traits<Derived>::Group>;
  template <class>
  friend class LieGroupBase;

 public:
  using typename Base::Coeffs;
  using typename Base::Group;
  using typename Base::Jacobian;
  using typename Base::Scalar;
  using typename Base::Tangent;
  static constexpr std::size_t kSize = Tr::kSize;
  template <std::size_t I>
  using Element = typename Tr::template Element<I>;

  /// A read-only view of element I.
  template <std::size_t I>
  Map<const Element<I>> element() const {
    return Map<const Element<I>>(coeffs().data() + Tr::kAmbientOffsets[I]);
  }
  /// A writable view of element I.
  template <std::size_t I>
  Map<Element<I>> element() requires kIsMutable<Derived> {
    return Map<Element<I>>(this->derived().data() + Tr::kAmbientOffsets[I]);
  }

  static Group identity() {
    Coeffs c;
    forEachIndex<kSize>([&](auto i) {
      using E = Element<i>;
      c.template segment<E::kAmbientDim>(Tr::kAmbientOffsets[i]) = E::identity().coeffs();
    });
    return Group(c, kUnchecked);
  }

  /// Element-wise Exp;  J_out_tau = blockdiag(Jr_i).
  static Group exp(const Tangent& tau, Jacobian* J_out_tau = nullptr) {
    Coeffs c;
    if (J_out_tau) J_out_tau->setZero();
    forEachIndex<kSize>([&](auto i) {
      using E = Element<i>;
      constexpr int t = Tr::kTangentOffsets[i];
      typename E::Jacobian J;
      const E e = E::exp(tau.template segment<E::kTangentDim>(t), J_out_tau ? &J : nullptr);
      c.template segment<E::kAmbientDim>(Tr::kAmbientOffsets[i]) = e.coeffs();
      if (J_out_tau) J_out_tau->template block<E::kTangentDim, E::kTangentDim>(t, t) = J;
    });
    return Group(c, kUnchecked);
  }

  /// Element-wise Log;  J_tau_self = blockdiag(Jr_i⁻¹).
  Tangent log(Jacobian* J_tau_self = nullptr) const {
    Tangent tau;
    if (J_tau_self) J_tau_self->setZero();
    forEachIndex<kSize>([&](auto i) {
      using E = Element<i>;
      constexpr int t = Tr::kTangentOffsets[i];
      typename E::Jacobian J;
      tau.template segment<E::kTangentDim>(t) = element<i>().log(J_tau_self ? &J : nullptr);
      if (J_tau_self) J_tau_self->template block<E::kTangentDim, E::kTangentDim>(t, t) = J;
    });
    return tau;
  }

  Jacobian adjoint() const {
    return blockDiagonal([&](auto i) { return element<i>().adjoint(); });
  }
  static Jacobian rjac(const Tangent& tau) {
    return blockDiagonal([&](auto i) { return Element<i>::rjac(segmentOf<i>(tau)); });
  }
  static Jacobian rjacInv(const Tangent& tau) {
    return blockDiagonal([&](auto i) { return Element<i>::rjacInv(segmentOf<i>(tau)); });
  }
  static Jacobian ljac(const Tangent& tau) {
    return blockDiagonal([&](auto i) { return Element<i>::ljac(segmentOf<i>(tau)); });
  }
  static Jacobian ljacInv(const Tangent& tau) {
    return blockDiagonal([&](auto i) { return Element<i>::ljacInv(segmentOf<i>(tau)); });
  }

  const auto& coeffs() const { return this->derived().coeffs(); }

 protected:
  template <std::size_t I>
  static typename Element<I>::Tangent segmentOf(const Tangent& tau) {
    return tau.template segment<Element<I>::kTangentDim>(Tr::kTangentOffsets[I]);
  }
  /// blockdiag(f(0), f(1), …), f(i) returning element i's tangent-sized matrix.
  template <class F>
  static Jacobian blockDiagonal(F&& f) {
    Jacobian J = Jacobian::Zero();
    forEachIndex<kSize>([&](auto i) {
      constexpr int n = Element<i>::kTangentDim, t = Tr::kTangentOffsets[i];
      J.template block<n, n>(t, t) = f(i);
    });
    return J;
  }

  Group composeImpl(const Group& other) const {
    Coeffs c;
    forEachIndex<kSize>([&](auto i) {
      using E = Element<i>;
      c.template segment<E::kAmbientDim>(Tr::kAmbientOffsets[i]) =
          element<i>().compose(E(other.template element<i>())).coeffs();
    });
    return Group(c, kUnchecked);
  }
  Group invertImpl() const {
    Coeffs c;
    forEachIndex<kSize>([&](auto i) {
      using E = Element<i>;
      c.template segment<E::kAmbientDim>(Tr::kAmbientOffsets[i]) = element<i>().inverse().coeffs();
    });
    return Group(c, kUnchecked);
  }
};

}  // namespace detail

template <class... G>
class Bundle : public detail::BundleBase<Bundle<G...>> {
  using Base = detail::BundleBase<Bundle<G...>>;

 public:
  using typename Base::Coeffs;
  using typename Base::Scalar;

  /// The identity.
  Bundle() : Bundle(Base::identity()) {}
  /// From the elements.
  explicit Bundle(const G&... elements) {
    std::size_t i = 0;
    ((coeffs_.template segment<G::kAmbientDim>(detail::Traits<Bundle>::kAmbientOffsets[i++]) = elements.coeffs()), ...);
  }
  /// From the concatenated coefficients; every element is normalized by its own constructor.
  explicit Bundle(const Coeffs& c) {
    detail::forEachIndex<sizeof...(G)>([&](auto i) {
      using E = typename Base::template Element<i>;
      constexpr int a = detail::Traits<Bundle>::kAmbientOffsets[i];
      coeffs_.template segment<E::kAmbientDim>(a) =
          E(typename E::Coeffs(c.template segment<E::kAmbientDim>(a))).coeffs();
    });
  }
  Bundle(const Coeffs& c, detail::Unchecked) : coeffs_(c) {}

  const Coeffs& coeffs() const { return coeffs_; }
  Scalar* data() { return coeffs_.data(); }

 private:
  Coeffs coeffs_;
};

}  // namespace wolfpack::lie
