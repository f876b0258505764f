// tests/support/instances.hpp — the motion and lie types (double) that most unit-test TUs use,
// instantiated once in wolfpack_test_support (support/instances.cpp) and declared `extern template`
// here, in the unit tests' precompiled headers: a test TU then compiles only what is its own (under
// both sanitizers tests/solver's unity TU: 142 s of CPU → 103 s, one compile at a time, 2026-12-24).
// The tests run the same code, compiled once with the same flags; inlining it into the test is what
// is given up. A type listed here must be instantiable whole (every non-template member compiles).
#pragma once

#include <wolfpack/lie/lie.hpp>
#include <wolfpack/motion/models/diffdrive.hpp>
#include <wolfpack/motion/models/imu.hpp>
#include <wolfpack/motion/models/odom2d.hpp>
#include <wolfpack/motion/models/odom3d.hpp>
#include <wolfpack/motion/models/reported_covariance.hpp>
#include <wolfpack/motion/motion_factor.hpp>
#include <wolfpack/motion/pose_types.hpp>
#include <wolfpack/motion/preintegrator.hpp>

#ifndef WOLFPACK_TEST_INSTANCE
#define WOLFPACK_TEST_INSTANCE extern template  // support/instances.cpp defines it as `template`
#endif

// One line per model: the model, its factor, and its pre-integrator at the capacities the tests use
// (the motion processor's default 1024, the model fixtures' 256).
#define WOLFPACK_TEST_MOTION_MODEL(Model)                                                 \
  WOLFPACK_TEST_INSTANCE class wolfpack::motion::Model<double>;                           \
  WOLFPACK_TEST_INSTANCE class wolfpack::motion::MotionFactor<wolfpack::motion::Model<double>>; \
  WOLFPACK_TEST_INSTANCE class wolfpack::motion::Preintegrator<wolfpack::motion::Model, double, 1024>; \
  WOLFPACK_TEST_INSTANCE class wolfpack::motion::Preintegrator<wolfpack::motion::Model, double, 256>;
WOLFPACK_TEST_MOTION_MODEL(Imu)
WOLFPACK_TEST_MOTION_MODEL(Odom2d)
WOLFPACK_TEST_MOTION_MODEL(Odom2dTwist)
WOLFPACK_TEST_MOTION_MODEL(Odom3d)
WOLFPACK_TEST_MOTION_MODEL(DiffDrive)
#undef WOLFPACK_TEST_MOTION_MODEL
WOLFPACK_TEST_INSTANCE class wolfpack::motion::ReportedCovariance<wolfpack::motion::Odom2d<double>>;
WOLFPACK_TEST_INSTANCE class wolfpack::motion::ReportedCovariance<wolfpack::motion::Odom3d<double>>;
WOLFPACK_TEST_INSTANCE class wolfpack::motion::Preintegrator<wolfpack::motion::Odom2dWithCovariance, double, 1024>;
WOLFPACK_TEST_INSTANCE class wolfpack::motion::Preintegrator<wolfpack::motion::Odom3dWithCovariance, double, 1024>;

// The groups, each with its CRTP bases (an explicit instantiation covers one class, not its bases).
#define WOLFPACK_TEST_GROUP(Group, Base)                                                   \
  WOLFPACK_TEST_INSTANCE class wolfpack::lie::detail::LieGroupBase<wolfpack::lie::Group<double>>; \
  WOLFPACK_TEST_INSTANCE class wolfpack::lie::detail::Base<wolfpack::lie::Group<double>>;  \
  WOLFPACK_TEST_INSTANCE class wolfpack::lie::Group<double>;
WOLFPACK_TEST_GROUP(SO2, SO2Base)
WOLFPACK_TEST_GROUP(SO3, SO3Base)
WOLFPACK_TEST_GROUP(SE2, SE2Base)
WOLFPACK_TEST_GROUP(SE3, SE3Base)
WOLFPACK_TEST_GROUP(SE23, SE23Base)
#undef WOLFPACK_TEST_GROUP
