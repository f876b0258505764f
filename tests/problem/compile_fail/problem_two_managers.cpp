// expect: give at most one tree manager
#include "problem/compile_fail/problem_fixture.hpp"
using namespace wolfpack;
using E = Problem<Space2d, Sensor<"a", test::cf::NoParams, test::cf::Counter>, KeepAll, SlidingWindow>;
static_assert(sizeof(E) > 0);
