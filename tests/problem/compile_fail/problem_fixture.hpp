// A minimal processor for the Problem compile-fail cases: takes a double, makes nothing.
#pragma once
#include <wolfpack/problem/problem.hpp>

namespace wolfpack::test::cf {
struct NoParams {
  using StaticKeys = meta::TypeList<>;
  using DynamicKeys = meta::TypeList<>;
};
struct Counter {
  static constexpr meta::FixedString kName{"counter"};
  using FrameKeys = meta::TypeList<key::P>;
  using Factors = meta::TypeList<>;
  using Landmarks = meta::TypeList<>;
  struct Params {};
  explicit Counter(const Params&) {}
  template <class Ctx>
  motion::Status process(Ctx&, TimeStamp, const double&) { return motion::Status::kOk; }
};
}  // namespace wolfpack::test::cf
