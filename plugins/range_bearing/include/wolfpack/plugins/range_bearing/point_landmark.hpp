// wolfpack/plugins/range_bearing/point_landmark.hpp — a point in the plane, the landmark a 2D
// range-and-bearing sensor observes.
//
// What: PointLandmark2d is a landmark type (ARCHITECTURE.md §2): the keys of its state blocks
// (`Keys`: one position P, lie::R2d in Space2d, p_w_l in the world frame), its kind name, and its
// descriptor — here only `id`, the external id a detector or a simulator gives the point, used for
// data association (which landmark a new observation belongs to).
//
// Minimal use:
//   PointLandmark2d lmk{.id = 7};                                   // a descriptor
//   using Factor = RangeBearing2d;  // LandmarkBlock<PointLandmark2d, key::P> (range_bearing_factor.hpp)
//   static_assert(PointLandmark2d::kName == "PointLandmark2d");
//
// Invariants: a landmark type carries no state values (the tree stores them in its P block); `id`
// is unique among the landmarks of one map (the processor that creates them enforces it).
//
// WARNING
//  * `id` is the sensor's label, not the tree's handle: two maps may reuse an id.
//  * kNoId (−1) means "unknown": such a landmark cannot be associated by id.
#pragma once

#include <wolfpack/meta/fixed_string.hpp>
#include <wolfpack/meta/type_list.hpp>
#include <wolfpack/state/state_key.hpp>

namespace wolfpack {

struct PointLandmark2d {
  using Keys = meta::TypeList<key::P>;
  static constexpr meta::FixedString kName{"PointLandmark2d"};
  static constexpr int kNoId = -1;

  int id = kNoId;  ///< external id, for data association
};

}  // namespace wolfpack
