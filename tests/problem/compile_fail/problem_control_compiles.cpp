// expect-success: the fixture of the Problem cases composes and processes (so each failure below is its own)
#include "problem/compile_fail/problem_fixture.hpp"
using namespace wolfpack;
using E = Problem<Space2d, Sensor<"a", test::cf::NoParams, test::cf::Counter>, SlidingWindow>;
void f(E& e) { static_cast<void>(e.process<"a">(TimeStamp::fromSeconds(1), 2.0)); }
