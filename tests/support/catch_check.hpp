// tests/support/catch_check.hpp — Catch2's CHECK back after glog's.
//
// glog (through <ceres/ceres.h>) defines CHECK(condition) too, and the precompiled header has
// already included catch.hpp, so the later #include <catch2/catch.hpp> is a no-op and glog's CHECK
// wins: a failing CHECK then aborts the executable instead of being reported (and passing ones are
// not counted). Include this after the Ceres-including headers of a test.
#pragma once

#include <catch2/catch.hpp>

#undef CHECK
#define CHECK(...) INTERNAL_CATCH_TEST("CHECK", Catch::ResultDisposition::ContinueOnFailure, __VA_ARGS__)
