cmake_minimum_required(VERSION 3.21)
project(wolfpack VERSION 0.1.0 DESCRIPTION "Compile-time composed factor-graph state estimation (WOLF re-created)" LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WOLFPACK_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(WOLFPACK_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(WOLFPACK_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(WOLFPACK_FIRMWARE_CHECKS "Cross-compile and run the Cortex-M4F checks (needs arm-none-eabi-g++, qemu-system-arm)" ${PROJECT_IS_TOP_LEVEL})
# OFF keeps, of the tests, only the integration checks (headers alone, the installed package, the
# examples' runs and tests, the firmware): .ci/setup.sh test builds those in Release and the unit
# tests once, under the sanitizers, in a second tree.
option(WOLFPACK_UNIT_TESTS "With WOLFPACK_BUILD_TESTS: build the unit tests (tests/<layer>/, plugins/*/tests/)" ON)
option(WOLFPACK_FUZZ "Build the libFuzzer harnesses in fuzz/ (needs clang)" OFF)
option(WOLFPACK_CHECK_HEADERS "Compile every public header alone (tests/headers)" ON)
# -march=native for everything this build compiles for the host (the firmware checks cross-compile
# with their own flags): the benchmarks' second column (issue 13). GCC 12 raises a false
# -Wmaybe-uninitialized inside its own avx512fintrin.h once AVX-512 is on (GCC PR 105593: the
# intrinsics' deliberately undefined merge operand), which -Werror made a failed build: that
# warning is off in such a build (the default build keeps it).
option(WOLFPACK_NATIVE "Compile for this machine's CPU (-march=native)" OFF)
if(WOLFPACK_NATIVE)
  add_compile_options(-march=native)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
# Sanitizers for the test targets: address,undefined (CI) or thread (for the multi-threaded parts, later).
set(WOLFPACK_SANITIZE "" CACHE STRING "Sanitizers for the tests: empty, address, undefined, address,undefined or thread")
set_property(CACHE WOLFPACK_SANITIZE PROPERTY STRINGS "" address undefined "address,undefined" thread)
if(NOT WOLFPACK_SANITIZE MATCHES "^(|address|undefined|address,undefined|undefined,address|thread)$")
  message(FATAL_ERROR "WOLFPACK_SANITIZE=${WOLFPACK_SANITIZE}: use address, undefined, address,undefined or thread")
endif()
# UndefinedBehaviorSanitizer's checks as a trap instruction in place of a call into its runtime with
# a source-location record per check: the same checks but vptr (it needs the runtime; wolfpack's only
# polymorphic classes are its two final Ceres adapters), 13 % less compile time under both sanitizers
# (tests/problem/threaded_test.cpp: 57.5 → 49.9 s CPU). A check that fires is a SIGILL: Catch2 names
# the test and, with ASAN_OPTIONS=handle_sigill=1 (.ci/setup.sh), AddressSanitizer prints the stack
# with file:line. OFF: UBSan's own report (what was undefined, the values).
option(WOLFPACK_UBSAN_TRAP "With WOLFPACK_SANITIZE=…undefined: trap on undefined behaviour (no UBSan runtime)" OFF)
set(WOLFPACK_SANITIZE_FLAGS "")
if(WOLFPACK_SANITIZE)
  set(WOLFPACK_SANITIZE_FLAGS -fsanitize=${WOLFPACK_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  if(WOLFPACK_UBSAN_TRAP AND WOLFPACK_SANITIZE MATCHES "undefined")
    list(APPEND WOLFPACK_SANITIZE_FLAGS -fsanitize-undefined-trap-on-error)
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# compile_commands.json: for clangd, and for benchmarks/compile_time (the compile-time benchmark).
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# WOLFPACK_TU_TIMES=<file>: every compile of this build appends "<CPU s> <peak MB> <object>" to it
# (cmake/tu_time.sh, needs /usr/bin/time); .ci/run prints the slowest translation units from it.
set(WOLFPACK_TU_TIMES "" CACHE FILEPATH "Log the CPU time and peak memory of every compile to this file")
if(WOLFPACK_TU_TIMES)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_CURRENT_SOURCE_DIR}/cmake/tu_time.sh ${WOLFPACK_TU_TIMES})
endif()

# --- wolfpack::wolfpack: meta, lie, state, motion (Eigen only; embedded-safe) ---
add_library(wolfpack INTERFACE)
add_library(wolfpack::wolfpack ALIAS wolfpack)
target_include_directories(wolfpack INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(wolfpack INTERFACE cxx_std_20)
target_link_libraries(wolfpack INTERFACE Eigen3::Eigen)

# The compiled parts of the package: static (PIC, for shared consumers), warnings as errors here, and
# instrumented like the tests that link them under WOLFPACK_SANITIZE (tests/CMakeLists.txt): their
# mutexes, threads and mirrors are what ThreadSanitizer checks, and Eigen's heap layout must match
# across the two (ASan). wolfpack_compiled_library(<target> <export name> <sources>…): wolfpack::<name>.
function(wolfpack_compiled_library target export_name)
  add_library(${target} STATIC ${ARGN})
  add_library(wolfpack::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name} POSITION_INDEPENDENT_CODE ON)
  if(PROJECT_IS_TOP_LEVEL)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  endif()
  if(WOLFPACK_SANITIZE)
    target_compile_options(${target} PRIVATE ${WOLFPACK_SANITIZE_FLAGS})
    target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
endfunction()

# --- wolfpack::motion: the IMU's and Odom2d's double-precision code, compiled once ---
# src/motion/ instantiates Imu<double>'s code and its factors, and Odom2d<double>'s step and factor
# (TUs split for speed: src/motion/README.md);
# a target that links this library gets WOLFPACK_MOTION_PRECOMPILED (INTERFACE: not these TUs), under
# which the model headers declare those instantiations extern, so no TU of its own compiles them again
# (the motion core TU: 9.2 → 2.2 s of CPU). Header-only use (the firmware, anything that links only
# wolfpack::wolfpack) instantiates them where used, as before.
wolfpack_compiled_library(wolfpack_motion motion src/motion/imu_step.cpp src/motion/imu_step_combined.cpp
                          src/motion/imu_queries.cpp src/motion/imu_factor.cpp src/motion/imu_factor_combined.cpp
                          src/motion/odom2d.cpp)
target_link_libraries(wolfpack_motion PUBLIC wolfpack)
target_compile_definitions(wolfpack_motion INTERFACE WOLFPACK_MOTION_PRECOMPILED)

# --- wolfpack::diagnostics: the tree check's and the health summary's plain code, compiled once ---
# (tree/detail/diagnostics_inline.hpp) A target that links it gets WOLFPACK_DIAGNOSTICS_PRECOMPILED
# (INTERFACE), under which tree_check.hpp and health.hpp only declare those functions: the TU that
# checks a tree and prints its health no longer compiles them (hello_wolfpack: ~2.5 s at -O2).
# wolfpack::ceres links it; header-only use defines them inline, as before.
wolfpack_compiled_library(wolfpack_diagnostics diagnostics src/problem/diagnostics.cpp)
target_link_libraries(wolfpack_diagnostics PUBLIC wolfpack)
target_compile_definitions(wolfpack_diagnostics INTERFACE WOLFPACK_DIAGNOSTICS_PRECOMPILED)

# --- wolfpack::io: the dataset readers and trajectory writers of io/, compiled once ---
# (io/detail/io_inline.hpp) A target that links it gets WOLFPACK_IO_PRECOMPILED (INTERFACE), under
# which the io/ headers only declare their readers and writers: a TU that reads a g2o file no longer
# compiles the reader (readG2o + writeG2o: 6.6 s at -O3). Header-only use defines them inline.
wolfpack_compiled_library(wolfpack_io io src/io/io.cpp)
target_link_libraries(wolfpack_io PUBLIC wolfpack)
target_compile_definitions(wolfpack_io INTERFACE WOLFPACK_IO_PRECOMPILED)

# --- wolfpack::json: params/ (nlohmann-json) ---
# A compiled library: params::Reader's walk of the document (src/params/reader.cpp) is compiled once
# here, so that a TU reading a Problem's parameters neither includes nor instantiates nlohmann-json
# (hello_wolfpack: 4.6 s of CPU and 214 MB at -O2). params/load.hpp, for code that wants the document
# itself, still includes it: the dependency stays public.
find_package(nlohmann_json 3.11 QUIET)
if(nlohmann_json_FOUND)
  wolfpack_compiled_library(wolfpack_json json src/params/reader.cpp)
  target_link_libraries(wolfpack_json PUBLIC wolfpack nlohmann_json::nlohmann_json)
  if(WOLFPACK_FUZZ)  # the reader is what params_fuzz fuzzes: instrumented and covered like the harness
    target_compile_options(wolfpack_json PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                                 -fno-sanitize-recover=all -fno-omit-frame-pointer)
  endif()
endif()

# --- wolfpack::ceres: solver/ceres/ (Ceres + SuiteSparse) ---
# A compiled library: the back-end's tree-independent half (the mirror, the solve, the solver
# thread: src/solver/ceres/engine_core.cpp) is compiled once here, not in every TU that names a
# Problem. The firmware-safe core above stays header-only.
find_package(Ceres 2.1 QUIET)
if(Ceres_FOUND)
  wolfpack_compiled_library(wolfpack_ceres ceres src/solver/ceres/engine_core.cpp)
  target_link_libraries(wolfpack_ceres PUBLIC wolfpack wolfpack_motion wolfpack_diagnostics Ceres::ceres)
endif()

# --- install + export ---
set(_wolfpack_targets wolfpack wolfpack_motion wolfpack_diagnostics wolfpack_io)
if(TARGET wolfpack_json)
  list(APPEND _wolfpack_targets wolfpack_json)
endif()
if(TARGET wolfpack_ceres)
  list(APPEND _wolfpack_targets wolfpack_ceres)
endif()
# The plugins (wolfpack::plugin_<name>, plugins/CMakeLists.txt) are exported with the core: an
# example's CMake works unchanged in a project that finds the installed package.
add_subdirectory(plugins)
get_property(_plugins GLOBAL PROPERTY WOLFPACK_PLUGINS)
foreach(_plugin IN LISTS _plugins)
  list(APPEND _wolfpack_targets wolfpack_plugin_${_plugin})
endforeach()
set(WOLFPACK_PLUGIN_NAMES "${_plugins}")  # wolfpackConfig.cmake's wolfpack_PLUGINS
install(TARGETS ${_wolfpack_targets} EXPORT wolfpackTargets)
install(DIRECTORY include/wolfpack DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(WOLFPACK_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/wolfpack)
install(EXPORT wolfpackTargets NAMESPACE wolfpack:: DESTINATION ${WOLFPACK_CMAKE_DIR})
configure_package_config_file(cmake/wolfpackConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/wolfpackConfig.cmake INSTALL_DESTINATION ${WOLFPACK_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/wolfpackConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wolfpackConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/wolfpackConfigVersion.cmake DESTINATION ${WOLFPACK_CMAKE_DIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/wolfpack)

if(NOT PROJECT_IS_TOP_LEVEL)
  return()
endif()

# Warnings as errors on the project's own targets only (never imposed on consumers).
include(cmake/WolfpackWarnings.cmake)

# Cross-builds for the Cortex-M4F (wolfpack_add_firmware_test, usable from tests/ too).
include(cmake/WolfpackFirmware.cmake)

# The recorded datasets (../shared/data, never copied here): tests, examples and benchmarks read them.
set(WOLFPACK_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "The recorded datasets (shared/data)")

if(WOLFPACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(WOLFPACK_FIRMWARE_ENABLED)
    add_subdirectory(firmware)
  endif()
endif()
if(WOLFPACK_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(WOLFPACK_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(WOLFPACK_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()
