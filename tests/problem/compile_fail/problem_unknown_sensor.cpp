// expect: process<Name>: no sensor has this name
#include "problem/compile_fail/problem_fixture.hpp"
using namespace wolfpack;
using E = Problem<Space2d, Sensor<"a", test::cf::NoParams, test::cf::Counter>>;
void f(E& e) { static_cast<void>(e.process<"b">(TimeStamp::fromSeconds(1), 2.0)); }
