wolfpack_add_test(problem_tests SOURCES composition_test.cpp join_queue_test.cpp)

# The profiler: its own executable, since its test counts heap allocations (counting_allocator.hpp).
wolfpack_add_test(problem_profiler_tests SOURCES profiler_test.cpp)

# Compile-fail tests: each misuse must be refused with its message (the messages are API too).
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(_cf_flags -std=c++20 -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_SOURCE_DIR}/tests)
get_property(_cf_plugins GLOBAL PROPERTY WOLFPACK_PLUGINS)
foreach(_plugin IN LISTS _cf_plugins)  # the cases may compose real plugins
  list(APPEND _cf_flags -I${PROJECT_SOURCE_DIR}/plugins/${_plugin}/include)
endforeach()
foreach(_dir ${_eigen_inc})
  list(APPEND _cf_flags -isystem ${_dir})
endforeach()
file(GLOB _cf_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp)
foreach(_case ${_cf_cases})
  get_filename_component(_name ${_case} NAME_WE)
  add_test(NAME "problem: compile-fail ${_name}"
           COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} "-DFLAGS=${_cf_flags}" -DSOURCE=${_case}
                   -P ${PROJECT_SOURCE_DIR}/cmake/run_compile_fail.cmake)
  set_tests_properties("problem: compile-fail ${_name}" PROPERTIES LABELS compile-fail)
endforeach()

# The whole Problem with the test plugins and the Ceres back-end, and its parameters from JSON
# (problem_json.hpp) read into the hello world's Problem type and run, with the README's and the
# problem headers' snippets (problem_json_test.cpp). One executable, one unity TU: they instantiate
# the same hello-world Problem (under both sanitizers 104 + 62 s of CPU apart, 141 s together).
if(TARGET wolfpack::ceres)
  set(_solve_sources problem_test.cpp imu_bias_test.cpp faults_test.cpp)
  set(_solve_libs wolfpack::ceres wolfpack::plugin_odometry wolfpack::plugin_range_bearing wolfpack::plugin_absolute
                  wolfpack::plugin_imu)
  if(TARGET wolfpack::json)
    list(APPEND _solve_sources problem_json_test.cpp)
    list(APPEND _solve_libs wolfpack::json)
  endif()
  wolfpack_add_test(problem_solve_tests SOURCES ${_solve_sources} LIBS ${_solve_libs})
endif()

# The threaded back-end, alone in its executable so CI's ThreadSanitizer build compiles only it.
if(TARGET wolfpack::ceres)
  wolfpack_add_test(problem_thread_tests SOURCES threaded_test.cpp
                    LIBS wolfpack::ceres wolfpack::plugin_odometry wolfpack::plugin_range_bearing wolfpack::plugin_absolute)
endif()

# Heap traffic of the whole Problem: its own executable, since the counting allocator
# (tests/support/counting_allocator.hpp) replaces the global operator new.
if(TARGET wolfpack::ceres)
  wolfpack_add_test(problem_memory_tests SOURCES memory_test.cpp
                    LIBS wolfpack::ceres wolfpack::plugin_odometry wolfpack::plugin_absolute wolfpack::plugin_imu LONG_RUNS)
endif()
