// wolfpack/state/state_composite.hpp — StateComposite<Space, Keys...>: a fixed set of state blocks
// addressed by key at compile time.
//
// What it is for
// --------------
// A frame carries P, O (and V, B … when a processor needs them); a sensor carries its extrinsics and
// intrinsics; a landmark its P (and O). Each is a StateComposite: one StateBlock per key, in the
// order of the keys, with compile-time access by key type or by name, and ⊕/⊖ over the whole set in
// the concatenated tangent order — the order factors and the solver's covariance blocks use.
//
// Minimal use
// -----------
//   using Frame = StateComposite<Space3d, key::P, key::O, key::V>;    // tangent: [δp(3) δθ(3) δv(3)]
//   Frame x{lie::R3d(p), lie::SO3d(q), lie::R3d(v)};
//   x.get<key::O>().plus(dtheta);                      // one block
//   x.get<"V">().fix();                                // by name
//   Frame::Tangent d = x.minus(y);                     // x ⊖ y, 9-vector
//   x.plus(d);                                         // every block, its segment of d
//   static_assert(Frame::kTangentOffset<key::V> == 6);
//   x.forEachBlock([&](auto /*key*/, auto& block) { solver.add(block.data(), block.kAmbientDim); });
//
// Invariants
// ----------
//   * Keys are distinct types with distinct names (checked at compile time).
//   * The tangent of the composite is the concatenation of the blocks' tangents in key order;
//     `kTangentOffset<K>` is where K's segment starts.
//   * Blocks are stored inline (a std::tuple): like StateBlock, a composite is neither copyable nor
//     movable, and every block's `data()` is stable for the composite's life.
//   * Embedded-safe: no allocation, no exceptions.
//
// WARNING
// -------
//   * `plus` / `minus` act on every block, fixed or not (see StateBlock): a solver skips fixed ones.
//   * `get<K>()` of a key that is not in the composite is a compile error; use `kHasKey<K>` to ask.
//   * The composite's `minus` is block-wise (P ⊖ P, O ⊖ O, …), not the ⊖ of SE3 or of a Bundle.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include "wolfpack/meta/fixed_string.hpp"
#include "wolfpack/meta/type_list.hpp"
#include "wolfpack/state/state_block.hpp"
#include "wolfpack/state/state_key.hpp"

namespace wolfpack {

namespace detail {
template <class K, class List>
constexpr std::size_t indexOfKeyOrZero() {
  if constexpr (meta::Contains<K, List>) {
    return meta::IndexOf<K, List>;
  } else {
    return 0;
  }
}
template <meta::FixedString Name, class List>
constexpr std::size_t indexOfNameOrZero() {
  if constexpr (meta::ContainsName<Name, List>) {
    return meta::IndexOfName<Name, List>;
  } else {
    return 0;
  }
}
}  // namespace detail

template <class Space, class... Keys>
class StateComposite {
  static_assert((StateKey<Keys> && ...),
                "wolfpack::StateComposite<Space, Keys...>: every key needs a FixedString kName and a "
                "template <class S, int Dim> using Group (see state/state_key.hpp)");

 public:
  using KeyList = meta::TypeList<Keys...>;
  using Scalar = typename Space::Scalar;
  static constexpr int kDim = Space::kDim;
  template <class K>
  using GroupOf = KeyGroup<K, Space>;
  template <class K>
  using BlockOf = StateBlock<GroupOf<K>>;

  static_assert(meta::IsUnique<KeyList>, "wolfpack::StateComposite<Space, Keys...>: a key appears twice");
  static_assert(meta::NamesUnique<KeyList>,
                "wolfpack::StateComposite<Space, Keys...>: two keys have the same kName");

  static constexpr std::size_t kSize = sizeof...(Keys);
  static constexpr int kTangentDim = (0 + ... + GroupOf<Keys>::kTangentDim);
  static constexpr int kAmbientDim = (0 + ... + GroupOf<Keys>::kAmbientDim);
  using Tangent = Eigen::Matrix<Scalar, kTangentDim, 1>;

 private:
  static constexpr std::array<int, kSize + 1> kOffsets = [] {
    std::array<int, kSize + 1> offsets{};
    const int dims[] = {GroupOf<Keys>::kTangentDim..., 0};
    for (std::size_t i = 0; i < kSize; ++i) offsets[i + 1] = offsets[i] + dims[i];
    return offsets;
  }();

 public:
  template <class K>
  static constexpr bool kHasKey = meta::Contains<K, KeyList>;

  // Where K's segment starts in Tangent.
  template <class K>
  static constexpr int kTangentOffset = [] {
    static_assert(kHasKey<K>, "wolfpack::StateComposite<Space, Keys...>::kTangentOffset<K>: K is not a key of this composite");
    return kOffsets[detail::indexOfKeyOrZero<K, KeyList>()];
  }();

  // Every block at the identity, estimated, without prior.
  StateComposite() = default;
  // Every block from its value, in key order.
  explicit StateComposite(const GroupOf<Keys>&... values)
    requires(sizeof...(Keys) > 0)
      : blocks_(values...) {}

  StateComposite(const StateComposite&) = delete;
  StateComposite& operator=(const StateComposite&) = delete;
  StateComposite(StateComposite&&) = delete;
  StateComposite& operator=(StateComposite&&) = delete;
  ~StateComposite() = default;

  // --- access ---------------------------------------------------------------------------------
  template <class K>
  [[nodiscard]] BlockOf<K>& get() noexcept {
    static_assert(kHasKey<K>, "wolfpack::StateComposite<Space, Keys...>::get<K>(): K is not a key of this composite");
    return std::get<detail::indexOfKeyOrZero<K, KeyList>()>(blocks_);
  }
  template <class K>
  [[nodiscard]] const BlockOf<K>& get() const noexcept {
    static_assert(kHasKey<K>, "wolfpack::StateComposite<Space, Keys...>::get<K>(): K is not a key of this composite");
    return std::get<detail::indexOfKeyOrZero<K, KeyList>()>(blocks_);
  }
  template <meta::FixedString Name>
  [[nodiscard]] auto& get() noexcept {
    static_assert(meta::ContainsName<Name, KeyList>,
                  "wolfpack::StateComposite<Space, Keys...>::get<Name>(): no key of this composite has that name");
    return std::get<detail::indexOfNameOrZero<Name, KeyList>()>(blocks_);
  }
  template <meta::FixedString Name>
  [[nodiscard]] const auto& get() const noexcept {
    static_assert(meta::ContainsName<Name, KeyList>,
                  "wolfpack::StateComposite<Space, Keys...>::get<Name>(): no key of this composite has that name");
    return std::get<detail::indexOfNameOrZero<Name, KeyList>()>(blocks_);
  }

  // f(std::type_identity<K>{}, block) for every key K, in key order.
  template <class F>
  void forEachBlock(F&& f) {
    forEachImpl(f, std::index_sequence_for<Keys...>{});
  }
  template <class F>
  void forEachBlock(F&& f) const {
    forEachImpl(f, std::index_sequence_for<Keys...>{});
  }

  // --- ⊕ / ⊖ over all blocks, tangent-concatenated in key order --------------------------------
  void plus(const Tangent& tau) { plusImpl(tau, std::index_sequence_for<Keys...>{}); }
  [[nodiscard]] Tangent minus(const StateComposite& other) const {
    return minusImpl(other, std::index_sequence_for<Keys...>{});
  }

 private:
  template <class F, std::size_t... Is>
  void forEachImpl([[maybe_unused]] F& f, std::index_sequence<Is...>) {
    (static_cast<void>(f(std::type_identity<Keys>{}, std::get<Is>(blocks_))), ...);
  }
  template <class F, std::size_t... Is>
  void forEachImpl([[maybe_unused]] F& f, std::index_sequence<Is...>) const {
    (static_cast<void>(f(std::type_identity<Keys>{}, std::get<Is>(blocks_))), ...);
  }
  template <std::size_t... Is>
  void plusImpl([[maybe_unused]] const Tangent& tau, std::index_sequence<Is...>) {
    (std::get<Is>(blocks_).plus(tau.template segment<GroupOf<Keys>::kTangentDim>(kOffsets[Is])), ...);
  }
  template <std::size_t... Is>
  Tangent minusImpl([[maybe_unused]] const StateComposite& other, std::index_sequence<Is...>) const {
    Tangent d;
    ((d.template segment<GroupOf<Keys>::kTangentDim>(kOffsets[Is]) = std::get<Is>(blocks_).minus(std::get<Is>(other.blocks_))),
     ...);
    return d;
  }

  std::tuple<BlockOf<Keys>...> blocks_;
};

}  // namespace wolfpack
