// wolfpack/state/state_key.hpp — state keys: types that name a quantity and its Lie group.
//
// What it is for
// --------------
// A key is an empty struct with a `FixedString kName` and a `template <class S, int Dim> using
// Group`: `key::P` is "P", the position, in ℝ² or ℝ³ depending on the space. Frames, sensors and
// landmarks list the keys they carry (`StateComposite<Space3d, key::P, key::O, key::V>`); factors
// list the keys they constrain; the Problem computes unions of those lists at compile time.
//
//   key             name  Group<S, 2>        Group<S, 3>        what
//   key::P          "P"   Rn<S, 2>           Rn<S, 3>           position p_w_b
//   key::O          "O"   SO2<S>             SO3<S>             orientation R_w_b
//   key::V          "V"   Rn<S, 2>           Rn<S, 3>           velocity v_w_b (world frame)
//   key::ImuBias    "B"   Rn<S, 6>           Rn<S, 6>           IMU bias: [acc bias (3); gyro bias (3)]
//   key::Intrinsics<N> "I" Rn<S, N>          Rn<S, N>           N sensor intrinsics (wheel radii, …)
//   key::ExtrinsicP "Ps"  Rn<S, 2>           Rn<S, 3>           sensor position in the body p_b_s
//   key::ExtrinsicO "Os"  SO2<S>             SO3<S>             sensor orientation in the body R_b_s
//   key::Extrinsics "E"   SE2<S>             SE3<S>             sensor pose in the body T_b_s, one block
//
// Minimal use
// -----------
//   using G = key::O::Group<double, 3>;                 // lie::SO3<double>
//   using G2 = KeyGroup<key::O, Space2d>;               // lie::SO2<double>
//   static_assert(key::ImuBias::kName == "B");
//   struct Depth { static constexpr meta::FixedString kName{"D"};       // a key of your own
//                  template <class S, int Dim> using Group = lie::Rn<S, 1>; };
//   static_assert(StateKey<Depth>);
//
// Invariants
// ----------
//   * `K::Group<S, Dim>` is a wolfpack::lie group for Dim ∈ {2, 3}; names are unique among the keys
//     of one composite (checked there).
//   * ImuBias order is fixed: acc bias (x, y, z) then gyro bias (x, y, z), in the IMU frame —
//     the order of the IMU motion model's calibration vector.
//   * Extrinsics come two ways. ExtrinsicP + ExtrinsicO are two blocks, as in WOLF, so that a sensor
//     can fix its position and estimate its orientation (or the reverse). Extrinsics is one SE2/SE3
//     block: its ⊕ couples translation and rotation (T·Exp(τ)), so it is not the same update as
//     ExtrinsicP ⊕ δp, ExtrinsicO ⊕ δθ. All are distinct from the frame's P and O.
//
// WARNING
// -------
//   * P, V and O are 2 or 3 dimensional; any other Dim is a compile error naming the key.
//   * ImuBias is 6-dimensional even in a planar space: a planar IMU model needs its own key.
//   * Keys carry no value and no frame: they are tags. The values live in StateBlock.
#pragma once

#include "wolfpack/lie/rn.hpp"
#include "wolfpack/lie/se2.hpp"
#include "wolfpack/lie/se3.hpp"
#include "wolfpack/lie/so2.hpp"
#include "wolfpack/lie/so3.hpp"
#include "wolfpack/meta/fixed_string.hpp"
#include "wolfpack/state/space.hpp"

namespace wolfpack {

namespace key::detail {
template <class S, int Dim>
struct SpaceVector {
  static_assert(Dim == 2 || Dim == 3, "wolfpack::key (P, V or ExtrinsicP)::Group<S, Dim>: Dim must be 2 or 3");
  using type = lie::Rn<S, (Dim == 2 || Dim == 3) ? Dim : 3>;
};

template <class S, int Dim>
struct Rotation {  // an error here means Dim is neither 2 nor 3 (see the static_assert)
  static_assert(Dim == 2 || Dim == 3, "wolfpack::key (O or ExtrinsicO)::Group<S, Dim>: Dim must be 2 or 3");
  using type = lie::SO3<S>;
};
template <class S>
struct Rotation<S, 2> {
  using type = lie::SO2<S>;
};

template <class S, int Dim>
struct Pose {  // an error here means Dim is neither 2 nor 3 (see the static_assert)
  static_assert(Dim == 2 || Dim == 3, "wolfpack::key::Extrinsics::Group<S, Dim>: Dim must be 2 or 3");
  using type = lie::SE3<S>;
};
template <class S>
struct Pose<S, 2> {
  using type = lie::SE2<S>;
};
}  // namespace key::detail

namespace key {

// Position of the body in the world, p_w_b.
struct P {
  static constexpr meta::FixedString kName{"P"};
  template <class S, int Dim>
  using Group = typename detail::SpaceVector<S, Dim>::type;
};

// Orientation of the body in the world, R_w_b.
struct O {
  static constexpr meta::FixedString kName{"O"};
  template <class S, int Dim>
  using Group = typename detail::Rotation<S, Dim>::type;
};

// Velocity of the body, in the world frame, v_w_b.
struct V {
  static constexpr meta::FixedString kName{"V"};
  template <class S, int Dim>
  using Group = typename detail::SpaceVector<S, Dim>::type;
};

// IMU bias [b_a; b_ω]: accelerometer bias (3) then gyroscope bias (3), IMU frame.
struct ImuBias {
  static constexpr meta::FixedString kName{"B"};
  static constexpr int kAccOffset = 0;   // segment<3>(kAccOffset) is the acc bias
  static constexpr int kGyroOffset = 3;  // segment<3>(kGyroOffset) is the gyro bias
  template <class S, int Dim>
  using Group = lie::Rn<S, 6>;
};

// N intrinsic parameters of a sensor (wheel radii and track, camera k, …); order set by the sensor.
template <int N>
struct Intrinsics {
  static_assert(N > 0, "wolfpack::key::Intrinsics<N>: N must be positive");
  static constexpr meta::FixedString kName{"I"};
  static constexpr int kSize = N;
  template <class S, int Dim>
  using Group = lie::Rn<S, N>;
};

// Position of the sensor in the body, p_b_s.
struct ExtrinsicP {
  static constexpr meta::FixedString kName{"Ps"};
  template <class S, int Dim>
  using Group = typename detail::SpaceVector<S, Dim>::type;
};

// Orientation of the sensor in the body, R_b_s.
struct ExtrinsicO {
  static constexpr meta::FixedString kName{"Os"};
  template <class S, int Dim>
  using Group = typename detail::Rotation<S, Dim>::type;
};

// Pose of the sensor in the body, T_b_s, as one SE2/SE3 block (see Invariants).
struct Extrinsics {
  static constexpr meta::FixedString kName{"E"};
  template <class S, int Dim>
  using Group = typename detail::Pose<S, Dim>::type;
};

}  // namespace key

// StateKey<K>: K has a FixedString kName and a Group<S, Dim> with the lie group sizes.
template <class K>
concept StateKey = meta::Named<K> && requires {
  typename K::template Group<double, 3>;
  K::template Group<double, 3>::kTangentDim;
  K::template Group<double, 3>::kAmbientDim;
};

// KeyGroup<K, Space>: the group of key K in a Space<S, Dim>.
template <class K, class Space>
using KeyGroup = typename K::template Group<typename Space::Scalar, Space::kDim>;

}  // namespace wolfpack
