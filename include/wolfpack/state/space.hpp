// wolfpack/state/space.hpp — Space<Scalar, Dim>: the scalar and the dimension of the world.
//
// What it is for: a Problem, a frame's StateComposite and every state key are parametrized by the
// space they live in — planar (2) or spatial (3) — and the scalar (double on a PC, float on the
// firmware). `Space` bundles the two so that one type argument carries both:
//
//   using Frame = StateComposite<Space3d, key::P, key::O, key::V>;   // R3, SO3, R3
//
// Invariants: Dim is 2 or 3; Scalar is a floating-point type (or an autodiff scalar).
//
// WARNING: keys take (Scalar, Dim) separately (`K::Group<S, Dim>`), so that a factor templated on
// a Jet scalar can name the group of a key without a Space.
#pragma once

namespace wolfpack {

template <class S, int Dim>
struct Space {
  static_assert(Dim == 2 || Dim == 3, "wolfpack::Space<S, Dim>: Dim must be 2 (planar) or 3 (spatial)");
  using Scalar = S;
  static constexpr int kDim = Dim;
};

using Space2d = Space<double, 2>;
using Space3d = Space<double, 3>;
using Space2f = Space<float, 2>;
using Space3f = Space<float, 3>;

}  // namespace wolfpack
