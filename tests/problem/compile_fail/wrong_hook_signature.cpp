// expect: keyframeCreated must be `template <class Ctx> void keyframeCreated(Ctx& ctx, tree::NodeRef frame, TimeStamp t, Duration other_tolerance)`
// expect: nothing else
#include "problem/compile_fail/problem_fixture.hpp"
using namespace wolfpack;
// A hook without its last parameter: it would never be called.
struct AlmostAHook : test::cf::Counter {
  using Counter::Counter;
  template <class Ctx>
  void keyframeCreated(Ctx&, tree::NodeRef, TimeStamp) {}
};
using E = Problem<Space2d, Sensor<"a", test::cf::NoParams, AlmostAHook>, SlidingWindow>;
E e;
