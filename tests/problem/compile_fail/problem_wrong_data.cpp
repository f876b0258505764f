// expect: a processor of this sensor has no `Status process(Ctx&, TimeStamp, const Data&...)` for these data types
#include "problem/compile_fail/problem_fixture.hpp"
#include <string>
using namespace wolfpack;
using E = Problem<Space2d, Sensor<"a", test::cf::NoParams, test::cf::Counter>>;
void f(E& e) { static_cast<void>(e.process<"a">(TimeStamp::fromSeconds(1), std::string("not a double"))); }
