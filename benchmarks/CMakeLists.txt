find_package(benchmark REQUIRED)
# wolfpack_add_benchmark(<name> <sources...>): Google Benchmark, always optimized (no -march=native).
function(wolfpack_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE wolfpack::wolfpack benchmark::benchmark_main)
  target_compile_options(${name} PRIVATE -O3)
  wolfpack_warnings(${name})
endfunction()
wolfpack_add_benchmark(lie_bench lie_bench.cpp)
# Four TUs (motion_bench.hpp says why), registered in this order.
wolfpack_add_benchmark(motion_bench motion_bench_imu.cpp motion_bench_odom.cpp motion_bench_factor.cpp
                       motion_bench_combined.cpp)
# The IMU's benchmarks again, linking wolfpack::motion: a desktop TU's path, the model's code compiled
# in the library and called from here (motion_bench is header-only, as the firmware compiles it).
# Only the rows whose code the library holds, without flop counts (motion_bench.hpp): the others
# compiled its header-only code again, 58 of the release build's CPU seconds.
wolfpack_add_benchmark(motion_bench_linked motion_bench_imu.cpp motion_bench_factor.cpp motion_bench_combined.cpp)
target_link_libraries(motion_bench_linked PRIVATE wolfpack::motion)
target_compile_definitions(motion_bench_linked PRIVATE WOLFPACK_BENCH_LIBRARY_ROWS)
# The whole Problem: IMU + absolute pose on the Ceres back-end; it shares tests/problem/imu_pose.hpp's
# simulation and tests/support's counting allocator with the tests.
if(TARGET wolfpack::ceres AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/problem_bench.cpp)
  wolfpack_add_benchmark(problem_bench problem_bench.cpp)
  target_link_libraries(problem_bench PRIVATE wolfpack::ceres wolfpack::plugin_imu wolfpack::plugin_absolute)
  target_include_directories(problem_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()

# solver/tiny/'s IMU + fix window per fix; the flight is tests/support's.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tiny_window_bench.cpp)
  wolfpack_add_benchmark(tiny_window_bench tiny_window_bench.cpp)
  target_include_directories(tiny_window_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()

# The two back-ends, the Problem on Ceres and solver/tiny/, on the same EuRoC window (issue 11).
if(TARGET imu_gnss_estimator AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/backends_bench.cpp)
  wolfpack_add_benchmark(backends_bench backends_bench.cpp)
  target_link_libraries(backends_bench PRIVATE imu_gnss_estimator)
  target_compile_definitions(backends_bench PRIVATE WOLFPACK_DATA_DIR="${WOLFPACK_DATA_DIR}"
                             WOLFPACK_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
endif()

# Pose graphs to SE-Sync's optimum: wolfpack's solve against Ceres used directly (issue 12).
if(TARGET pose_graph_run AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/pose_graph_bench.cpp)
  wolfpack_add_benchmark(pose_graph_bench pose_graph_bench.cpp)
  target_link_libraries(pose_graph_bench PRIVATE pose_graph_run)
  target_compile_definitions(pose_graph_bench PRIVATE WOLFPACK_DATA_DIR="${WOLFPACK_DATA_DIR}")
endif()

# compile_time_bench (not part of `all`: `cmake --build build --target compile_time_bench`): the cost
# of compiling representative user TUs, measured one at a time with Ceres' hello world as yardstick.
set(_ct ${CMAKE_CURRENT_SOURCE_DIR}/compile_time)
add_library(compile_time_motion OBJECT EXCLUDE_FROM_ALL ${_ct}/motion_core.cpp)
target_link_libraries(compile_time_motion PRIVATE wolfpack::motion)
add_library(compile_time_motion_header_only OBJECT EXCLUDE_FROM_ALL ${_ct}/motion_core_header_only.cpp)
target_link_libraries(compile_time_motion_header_only PRIVATE wolfpack::wolfpack)
add_library(compile_time_tree OBJECT EXCLUDE_FROM_ALL ${_ct}/tree_only.cpp)
target_link_libraries(compile_time_tree PRIVATE wolfpack::plugin_odometry wolfpack::plugin_absolute)
set(_ct_sources ${_ct}/motion_core.cpp ${_ct}/motion_core_header_only.cpp ${_ct}/tree_only.cpp)
if(TARGET wolfpack::ceres)
  add_library(compile_time_ceres_hello OBJECT EXCLUDE_FROM_ALL ${_ct}/ceres_hello.cpp)
  target_link_libraries(compile_time_ceres_hello PRIVATE Ceres::ceres)
  list(PREPEND _ct_sources ${_ct}/ceres_hello.cpp)
endif()
if(TARGET hello_wolfpack)
  list(APPEND _ct_sources ${PROJECT_SOURCE_DIR}/examples/hello_wolfpack.cpp)
endif()
if(TARGET imu_gnss_estimator)
  list(APPEND _ct_sources ${PROJECT_SOURCE_DIR}/examples/imu_gnss/imu_gnss_estimator.cpp)
endif()
foreach(_t compile_time_motion compile_time_motion_header_only compile_time_tree compile_time_ceres_hello)
  if(TARGET ${_t})
    wolfpack_warnings(${_t})
  endif()
endforeach()
add_custom_target(compile_time_bench
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} "-DSOURCES=${_ct_sources}"
          -DOUT=${CMAKE_BINARY_DIR}/compile_time_bench.md -P ${_ct}/compile_time.cmake
  USES_TERMINAL VERBATIM)
