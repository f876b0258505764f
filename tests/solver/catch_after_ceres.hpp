// tests/solver/catch_after_ceres.hpp — include LAST in a test that includes Ceres headers.
//
// Ceres's manifold.h, sized_cost_function.h, problem.h … include glog, whose CHECK(cond) replaces
// Catch2's CHECK without a warning (system header): a failing check then aborts the whole test
// executable instead of being reported. This restores Catch2's CHECK after glog has been seen
// (glog's include guard keeps later includes from redefining it again).
#pragma once

#include <catch2/catch.hpp>
#include <glog/logging.h>

#undef CHECK
#define CHECK(...) INTERNAL_CATCH_TEST("CHECK", Catch::ResultDisposition::ContinueOnFailure, __VA_ARGS__)
