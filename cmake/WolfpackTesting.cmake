# wolfpack_add_test(<name> SOURCES <files...> [LIBS <targets...>] [COST <seconds>] [LONG_RUNS])
# One Catch2 executable per area; every TEST_CASE becomes its own ctest entry.
# Tests that need ../shared/data read WOLFPACK_DATA_DIR and return 4 (skip) when it is missing.
# Precompiled header (tests/CMakeLists.txt): a test that links wolfpack::ceres, directly, through a
# generator expression or through another target's INTERFACE_LINK_LIBRARIES, reuses
# wolfpack_test_pch_ceres (Eigen, <ceres/ceres.h>, then Catch2: Catch2's CHECK replaces glog's, and
# glog's include guard keeps it so); every other test reuses wolfpack_test_pch (Eigen, Catch2).
include(Catch)

set(WOLFPACK_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "The recorded datasets (shared/data)")

# Whether any of the targets in ARGN links wolfpack::ceres, transitively (names inside $<...> count).
function(_wolfpack_links_ceres out_var)
  set(_todo ${ARGN})
  set(_seen "")
  while(_todo)
    list(POP_FRONT _todo _lib)
    string(REGEX REPLACE "^\\$<[A-Z_]+:(.*)>$" "\\1" _lib "${_lib}")  # $<TARGET_NAME_IF_EXISTS:x> -> x
    if(_lib MATCHES "^(wolfpack::ceres|wolfpack_ceres)$")
      set(${out_var} TRUE PARENT_SCOPE)
      return()
    endif()
    if(NOT TARGET "${_lib}" OR _lib IN_LIST _seen)
      continue()
    endif()
    list(APPEND _seen "${_lib}")
    get_target_property(_aliased "${_lib}" ALIASED_TARGET)
    if(_aliased)
      list(APPEND _todo "${_aliased}")
      continue()
    endif()
    get_target_property(_deps "${_lib}" INTERFACE_LINK_LIBRARIES)
    if(_deps)
      list(APPEND _todo ${_deps})
    endif()
  endwhile()
  set(${out_var} FALSE PARENT_SCOPE)
endfunction()

# The tests' optimization in the optimized configurations (Release, RelWithDebInfo, MinSizeRel).
# Compile time is most of a test's cost: tests/lie/laws_test.cpp takes 102 s of CPU at -O3
# (CMake's Release), 94 s at -O2 and 73 s at -O1; the code paths under test are the same at every
# level. Libraries, examples and benchmarks keep the build type's flags; the sanitizer builds set
# theirs with CMAKE_CXX_FLAGS_DEBUG (.ci/run). Empty: the build type's flags for the tests too.
set(WOLFPACK_TEST_OPTIMIZATION "-O1" CACHE STRING "Optimization of the test TUs in optimized builds (empty: the build type's)")

# The extra compile options of the test executables whose runs are long (wolfpack_add_test(…
# LONG_RUNS)), after the build type's; empty: none. The test command's sanitize tree compiles every
# test at -O0 and these at -Og: at -O0 under ASan + UBSan (clang 14) the tree's compile took 428 s of
# CPU against 919 s at -Og, and the runs of all but these three executables as long as at -Og
# (motion_tests 16 s -> 177 s, problem_memory_tests 8 -> 90 s, tiny_solver_tests 1.5 -> 18.5 s).
set(WOLFPACK_TEST_LONG_RUN_FLAGS "" CACHE STRING "Extra compile options of the tests marked LONG_RUNS (e.g. -Og in a -O0 tree)")

# wolfpack_test_flags(<target> [LONG_RUNS]): what every test TU is compiled with (also the
# precompiled headers', which must match: LONG_RUNS tests have their own pair).
function(wolfpack_test_flags target)
  if(WOLFPACK_TEST_OPTIMIZATION)
    target_compile_options(${target} PRIVATE
                           "$<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:${WOLFPACK_TEST_OPTIMIZATION}>")
  endif()
  if("LONG_RUNS" IN_LIST ARGN AND WOLFPACK_TEST_LONG_RUN_FLAGS)
    target_compile_options(${target} PRIVATE ${WOLFPACK_TEST_LONG_RUN_FLAGS})
  endif()
  wolfpack_warnings(${target})
endfunction()

# Test TUs of one executable are compiled WOLFPACK_TEST_UNITY_BATCH at a time as one unity TU: they
# instantiate the same groups, Eigen sizes and checkers, which then compile once (under both
# sanitizers tests/lie's laws + jacobians: 209 s CPU apart, 182 s as one; tests/solver's three
# files 509 s apart, 419 s as one). A helper in an anonymous namespace must therefore have a name
# of its own within its executable. 1: every file alone.
set(WOLFPACK_TEST_UNITY_BATCH "4" CACHE STRING "Test files compiled together as one unity TU (1: each alone)")

# COST <seconds>: what its tests take, so that ctest -j starts them first. A fresh tree has no
# CTestCostData.txt and starts tests in their order: the Release tree's 39 s victoria_park run came
# last and ran alone for its last half minute.
function(wolfpack_add_test name)
  cmake_parse_arguments(ARG "LONG_RUNS" "COST" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  if(WOLFPACK_TEST_UNITY_BATCH GREATER 1)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE BATCH
                                             UNITY_BUILD_BATCH_SIZE ${WOLFPACK_TEST_UNITY_BATCH})
  endif()
  target_link_libraries(${name} PRIVATE wolfpack::wolfpack wolfpack_test_support Catch2::Catch2WithMain ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE WOLFPACK_DATA_DIR="${WOLFPACK_DATA_DIR}")
  _wolfpack_links_ceres(_ceres ${ARG_LIBS})
  set(_long "")
  set(_pch_suffix "")
  if(ARG_LONG_RUNS)
    set(_long LONG_RUNS)
    if(WOLFPACK_TEST_LONG_RUN_FLAGS)
      set(_pch_suffix _long_runs)
    endif()
  endif()
  if(_ceres AND TARGET wolfpack_test_pch_ceres)
    target_precompile_headers(${name} REUSE_FROM wolfpack_test_pch_ceres${_pch_suffix})
  else()
    target_precompile_headers(${name} REUSE_FROM wolfpack_test_pch${_pch_suffix})
  endif()
  wolfpack_test_flags(${name} ${_long})
  set(_props SKIP_RETURN_CODE 4 ENVIRONMENT "WOLFPACK_DATA_DIR=${WOLFPACK_DATA_DIR}")
  if(ARG_COST)
    list(APPEND _props COST ${ARG_COST})
  endif()
  catch_discover_tests(${name} PROPERTIES ${_props})
endfunction()
