find_package(Catch2 2.13 REQUIRED)

# WOLFPACK_SANITIZE (top-level CMakeLists.txt) instruments every target of the test tree.
if(WOLFPACK_SANITIZE)
  add_compile_options(${WOLFPACK_SANITIZE_FLAGS})
  add_link_options(-fsanitize=${WOLFPACK_SANITIZE})
  # Under ASan, Eigen stops trusting malloc's 16-byte alignment and pads its heap blocks itself
  # (handmade_aligned_malloc), while the uninstrumented libceres frees and allocates plain malloc
  # blocks: a matrix made in libceres and freed here (GradientChecker's results) is then freed at
  # the wrong address. libceres already relies on (ASan's) malloc being 16-byte aligned in this very
  # process, so the tests do the same and share its Eigen ABI.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
include(${PROJECT_SOURCE_DIR}/cmake/WolfpackTesting.cmake)

# Two precompiled headers, each shared by the test executables of its kind (wolfpack_add_test picks
# one): Eigen + Catch2, which dominate compile time, and for tests that link wolfpack::ceres the same
# with <ceres/ceres.h> too. Its order is the point: glog (through Ceres) defines CHECK(condition), and
# in a test that saw catch.hpp first (the plain header) glog's CHECK silently replaced Catch2's
# (system headers: no warning) — a failing CHECK aborted the executable, a passing one was not
# counted. Included after Ceres, catch.hpp's #define wins, and glog's include guard keeps any later
# <ceres/...> or <glog/logging.h> from defining CHECK again. CHECK is the only macro the two share.
# The test helpers' non-template parts (Catch2's Eigen printer, the Jacobian report), compiled once;
# support/eigen_string.hpp is in both precompiled headers, so every test prints Eigen values through it.
add_library(wolfpack_test_support STATIC support/test_support.cpp)
# wolfpack::motion and wolfpack::io for every test: their WOLFPACK_*_PRECOMPILED must match the
# precompiled headers.
target_link_libraries(wolfpack_test_support PUBLIC wolfpack::wolfpack wolfpack::motion wolfpack::io Catch2::Catch2)
target_include_directories(wolfpack_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
wolfpack_test_flags(wolfpack_test_support)

# With WOLFPACK_TEST_LONG_RUN_FLAGS a second pair (<name>_long_runs) is compiled with them, for the
# LONG_RUNS tests: a precompiled header is only valid under the options it was built with.
set(_pch_variants plain)
if(WOLFPACK_TEST_LONG_RUN_FLAGS)
  list(APPEND _pch_variants long_runs)
endif()
foreach(_variant IN LISTS _pch_variants)
  if(_variant STREQUAL "long_runs")
    set(_s _long_runs)
    set(_long LONG_RUNS)
  else()
    set(_s "")
    set(_long "")
  endif()
  add_library(wolfpack_test_pch${_s} OBJECT pch_anchor.cpp)
  target_link_libraries(wolfpack_test_pch${_s} PRIVATE wolfpack::motion wolfpack::io Catch2::Catch2)
  target_precompile_headers(wolfpack_test_pch${_s} PRIVATE <Eigen/Core> <Eigen/Geometry> <catch2/catch.hpp>
                                                         "${CMAKE_CURRENT_SOURCE_DIR}/support/eigen_string.hpp")
  wolfpack_test_flags(wolfpack_test_pch${_s} ${_long})
  if(TARGET wolfpack::ceres)
    # Linked like its users, so the definitions Ceres brings (GLOG_*) match and the .gch stays valid.
    add_library(wolfpack_test_pch_ceres${_s} OBJECT pch_anchor.cpp)
    target_link_libraries(wolfpack_test_pch_ceres${_s} PRIVATE wolfpack::ceres wolfpack::io Catch2::Catch2)
    target_precompile_headers(wolfpack_test_pch_ceres${_s} PRIVATE <Eigen/Core> <Eigen/Geometry> <ceres/ceres.h>
                                                                  <catch2/catch.hpp>
                                                                  "${CMAKE_CURRENT_SOURCE_DIR}/support/eigen_string.hpp")
    wolfpack_test_flags(wolfpack_test_pch_ceres${_s} ${_long})
  endif()
endforeach()

# The unit tests (WOLFPACK_UNIT_TESTS, top-level CMakeLists.txt): the layers', then each plugin's.
# The slowest to compile first (CI's slowest-TU list), so that no large TU starts last on its own.
if(WOLFPACK_UNIT_TESTS)
  foreach(area solver lie motion problem tree state io params meta)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
      add_subdirectory(${area})
    endif()
  endforeach()

  # The documentation's code is test code: every header's "Minimal use" block and every README cpp
  # block is, word for word, a `// doc-snippet:` region of a unit test (compiled and run there), or
  # its file is listed in docs/uncovered_snippets.txt (cmake/check_doc_snippets.cmake). The checker is
  # tried on a drifted copy too: it must name the snippet that no longer matches.
  add_test(NAME "docs: every documented snippet is a compiled test, word for word"
           COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_doc_snippets.cmake)
  add_test(NAME "docs: the snippet check names a snippet that drifted from its header"
           COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/docs/drifted -P ${PROJECT_SOURCE_DIR}/cmake/check_doc_snippets.cmake)
  set_tests_properties("docs: the snippet check names a snippet that drifted from its header" PROPERTIES
                       PASS_REGULAR_EXPRESSION "tests/drift_test.cpp:4: this snippet is not one of")

  # Each plugin's own tests (plugins/CMakeLists.txt): plugins/<name>/tests/*.cpp → plugin_<name>_tests.
  get_property(_plugins GLOBAL PROPERTY WOLFPACK_PLUGINS)
  foreach(_plugin IN LISTS _plugins)
    file(GLOB _plugin_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/plugins/${_plugin}/tests/*.cpp)
    if(_plugin_tests)
      # Other plugins the tests compose with (plugins/<name>/tests/depends.txt, one name a line).
      set(_plugin_deps)
      if(EXISTS ${PROJECT_SOURCE_DIR}/plugins/${_plugin}/tests/depends.txt)
        file(STRINGS ${PROJECT_SOURCE_DIR}/plugins/${_plugin}/tests/depends.txt _names REGEX "^[a-z0-9_]+$")
        list(TRANSFORM _names PREPEND wolfpack::plugin_ OUTPUT_VARIABLE _plugin_deps)
      endif()
      # The shared checker's autodiff half (ceres::Jet) and the JSON readers: the core's optional targets.
      wolfpack_add_test(plugin_${_plugin}_tests SOURCES ${_plugin_tests}
                        LIBS wolfpack::plugin_${_plugin} ${_plugin_deps} $<TARGET_NAME_IF_EXISTS:wolfpack::ceres>
                             $<TARGET_NAME_IF_EXISTS:wolfpack::json>)
    endif()
  endforeach()
endif()

# Infrastructure checks: every public header compiles alone; the installed package works for a consumer.
if(WOLFPACK_CHECK_HEADERS)
  add_subdirectory(headers)
endif()
add_subdirectory(consumer)
