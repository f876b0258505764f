// tests/support/pool_capacity.hpp — the slots a tree's pools hold (live + free), per node kind:
// what its memory footprint is made of, for the tests and benchmarks that check it stays flat.
#pragma once

#include <wolfpack/meta/type_list.hpp>

#include <cstddef>
#include <utility>

namespace wolfpack::test {

struct PoolCapacity {
  std::size_t frames = 0, captures = 0, features = 0, factors = 0;  // summed over sensors / factor kinds
  friend bool operator==(const PoolCapacity&, const PoolCapacity&) = default;
  std::size_t total() const { return frames + captures + features + factors; }
};

template <class TreeT>
PoolCapacity poolCapacity(const TreeT& tree) {
  PoolCapacity c;
  c.frames = tree.framePool().capacity();
  c.features = tree.featurePool().capacity();
  [&]<std::size_t... S>(std::index_sequence<S...>) {
    ((c.captures += tree.template captures<S>().capacity()), ...);
  }(std::make_index_sequence<TreeT::kNumSensors>{});
  meta::forEach<typename TreeT::FactorKinds>(
      [&](auto t) { c.factors += tree.template factors<typename decltype(t)::type>().capacity(); });
  return c;
}

}  // namespace wolfpack::test
