// expect: a part is neither a Sensor<"name", SensorPolicy, Processors...>, a tree manager
#include "problem/compile_fail/problem_fixture.hpp"
using namespace wolfpack;
using E = Problem<Space2d, Sensor<"a", test::cf::NoParams, test::cf::Counter>, int>;
E* e = nullptr;
static_assert(sizeof(E) > 0);
