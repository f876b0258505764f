// tests/solver/catch_after_ceres.hpp — Catch2's CHECK back after glog's (obsolete; kept while included).
//
// glog (through <ceres/ceres.h>) defines CHECK(condition) too. A test that links wolfpack::ceres now
// gets the Ceres precompiled header (tests/CMakeLists.txt: Eigen, <ceres/ceres.h>, then catch.hpp),
// so Catch2's CHECK is already the one in force and glog's include guard keeps it; this header is then
// a no-op. It stays only while tests still include it (tests/problem/problem_test.cpp); new tests
// need not, and it can go with its last include.
#pragma once

#include <catch2/catch.hpp>
#include <glog/logging.h>

#undef CHECK
#define CHECK(...) INTERNAL_CATCH_TEST("CHECK", Catch::ResultDisposition::ContinueOnFailure, __VA_ARGS__)
