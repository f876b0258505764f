# Each example teaches one thing; the README's main command runs the current main example.
foreach(example lie_tour)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${example}.cpp)
    add_executable(${example} ${example}.cpp)
    target_link_libraries(${example} PRIVATE wolfpack::wolfpack)
    wolfpack_warnings(${example})
  endif()
endforeach()

# WOLF's hello world: a Problem composed from three plugins, parameters from hello_wolfpack.json.
if(TARGET wolfpack::ceres AND TARGET wolfpack::json)
  add_executable(hello_wolfpack hello_wolfpack.cpp)
  target_link_libraries(hello_wolfpack PRIVATE wolfpack::ceres wolfpack::json wolfpack::plugin_odometry
                                               wolfpack::plugin_range_bearing wolfpack::plugin_absolute)
  target_compile_definitions(hello_wolfpack PRIVATE WOLFPACK_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  wolfpack_warnings(hello_wolfpack)
  if(WOLFPACK_BUILD_TESTS)
    add_test(NAME "examples: hello_wolfpack runs and solves" COMMAND hello_wolfpack)
    set_tests_properties("examples: hello_wolfpack runs and solves" PROPERTIES
      PASS_REGULAR_EXPRESSION "after solving.*landmark 2: position error 0\\.0[0-4]")
    # A map landmark of the JSON's own (id 3, as in docs/json.md): the report read past the truth table.
    add_test(NAME "examples: hello_wolfpack with a map landmark it does not simulate"
             COMMAND hello_wolfpack ${CMAKE_CURRENT_SOURCE_DIR}/hello_wolfpack_map.json)
    set_tests_properties("examples: hello_wolfpack with a map landmark it does not simulate" PROPERTIES
      PASS_REGULAR_EXPRESSION "after solving.*landmark 3: at \\(4\\.0000, 2\\.0000\\) m, not one of the simulated")
  endif()
endif()

# The paper's GNSS + IMU application (README's main command): examples/imu_gnss/.
# Its Estimator is instantiated in one TU, imu_gnss_estimator.cpp, which the program and the tests
# link: each of them compiles only the declarations of imu_gnss.hpp. imu_gnss_tiny.cpp runs the same
# inputs through the fixed-capacity back-end (solver/tiny/).
if(TARGET wolfpack::ceres AND TARGET wolfpack::json)
  add_library(imu_gnss_estimator STATIC imu_gnss/imu_gnss_estimator.cpp imu_gnss/imu_gnss_eigen.cpp imu_gnss/imu_gnss_tiny.cpp)
  target_link_libraries(imu_gnss_estimator PUBLIC wolfpack::ceres wolfpack::json wolfpack::io wolfpack::plugin_imu
                                                   wolfpack::plugin_gnss)
  wolfpack_warnings(imu_gnss_estimator)
  add_executable(imu_gnss imu_gnss/imu_gnss.cpp)
  target_link_libraries(imu_gnss PRIVATE imu_gnss_estimator)
  target_compile_definitions(imu_gnss PRIVATE WOLFPACK_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  wolfpack_warnings(imu_gnss)
  # The soak (issue 14): hours of 1 kHz IMU + 10 Hz fixes, memory and solve times every minute.
  add_executable(imu_gnss_soak imu_gnss/imu_gnss_soak.cpp)
  target_link_libraries(imu_gnss_soak PRIVATE imu_gnss_estimator)
  target_compile_definitions(imu_gnss_soak PRIVATE WOLFPACK_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  wolfpack_warnings(imu_gnss_soak)
endif()
if(TARGET imu_gnss AND WOLFPACK_BUILD_TESTS)
  find_package(Catch2 2.13 REQUIRED)  # its imported targets are per directory
  wolfpack_add_test(example_imu_gnss_tests SOURCES imu_gnss/imu_gnss_test.cpp imu_gnss/rover_test.cpp
                    LIBS imu_gnss_estimator wolfpack::ceres)
  target_compile_definitions(example_imu_gnss_tests PRIVATE WOLFPACK_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_test(NAME "examples: imu_gnss runs its simulated default" COMMAND imu_gnss --quiet)
  add_test(NAME "examples: imu_gnss_soak, 2 min of 1 kHz IMU + 10 Hz fixes: memory flat, every solve succeeds"
           COMMAND imu_gnss_soak --seconds 120)
  # Inputs that ran to exit 0 without a word, or hung (issue 14): each must name what is wrong.
  set(_bad ${CMAKE_CURRENT_SOURCE_DIR}/imu_gnss/testdata)
  add_test(NAME "examples: imu_gnss refuses fixes that all lie outside the IMU's span"
           COMMAND imu_gnss --quiet --fixes ${_bad}/fixes_outside_imu.csv)
  add_test(NAME "examples: imu_gnss refuses a fix file with no fix" COMMAND imu_gnss --quiet --fixes ${_bad}/fixes_empty.csv)
  add_test(NAME "examples: imu_gnss refuses a fix rate whose period rounds to 0 ns" COMMAND imu_gnss --quiet --rate 1e10)
  # An outage at 1e300 s overflowed int64 stamps (undefined); saturated, it lies after the data.
  add_test(NAME "examples: imu_gnss with an outage at 1e300 s runs as without one" COMMAND imu_gnss --quiet --outage 1e300,1)
  set_tests_properties("examples: imu_gnss with an outage at 1e300 s runs as without one" PROPERTIES
    PASS_REGULAR_EXPRESSION "leaving the window: +RMSE 0\\.0[0-9]")
  set_tests_properties("examples: imu_gnss refuses fixes that all lie outside the IMU's span" PROPERTIES
    PASS_REGULAR_EXPRESSION "none of the 2 fixes lies in the IMU's span")
  set_tests_properties("examples: imu_gnss refuses a fix file with no fix" PROPERTIES
    PASS_REGULAR_EXPRESSION "fixes_empty.csv: no fix in the file")
  set_tests_properties("examples: imu_gnss refuses a fix rate whose period rounds to 0 ns" PROPERTIES
    PASS_REGULAR_EXPRESSION "period of at least 1 ns" TIMEOUT 60)
  set_tests_properties("examples: imu_gnss runs its simulated default" PROPERTIES
    PASS_REGULAR_EXPRESSION "leaving the window: +RMSE 0\\.0[0-9]")
endif()

# wolfpack_add_application(<name> ESTIMATOR <lib> LIBS <libs>…): examples/<name>/ as the applications
# are laid out — <lib>.cpp the one TU that instantiates its estimator (a static library, so the program
# and the tests compile only its declarations), <name>.cpp the program, <name>_test.cpp its tests
# (example_<name>_tests). The program and the tests read ../shared/data through WOLFPACK_DATA_DIR.
function(wolfpack_add_application name)
  cmake_parse_arguments(ARG "" "ESTIMATOR;TEST_COST" "LIBS" ${ARGN})
  add_library(${ARG_ESTIMATOR} STATIC ${name}/${ARG_ESTIMATOR}.cpp)
  target_link_libraries(${ARG_ESTIMATOR} PUBLIC ${ARG_LIBS})
  target_compile_definitions(${ARG_ESTIMATOR} PRIVATE WOLFPACK_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  wolfpack_warnings(${ARG_ESTIMATOR})
  add_executable(${name} ${name}/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_ESTIMATOR})
  target_compile_definitions(${name} PRIVATE WOLFPACK_DATA_DIR="${WOLFPACK_DATA_DIR}")
  wolfpack_warnings(${name})
  if(WOLFPACK_BUILD_TESTS)
    find_package(Catch2 2.13 REQUIRED)
    wolfpack_add_test(example_${name}_tests SOURCES ${name}/${name}_test.cpp LIBS ${ARG_ESTIMATOR} wolfpack::ceres
                      COST ${ARG_TEST_COST})
  endif()
endfunction()

# The paper's applications on real data and in simulation (issue 12). Each README holds its numbers.
if(TARGET wolfpack::ceres AND TARGET wolfpack::json)
  # g2o pose graphs to SE-Sync's certified optimum: the 2D and 3D solves in one TU.
  wolfpack_add_application(pose_graph ESTIMATOR pose_graph_run
                           LIBS wolfpack::ceres wolfpack::io wolfpack::plugin_relative_pose wolfpack::plugin_odometry)
  target_sources(pose_graph_run PRIVATE pose_graph/pose_graph_online.cpp)  # the online replay, its own TU
  # MRCLAM Dataset 6: planar landmark SLAM, the range bias self-calibrated.
  wolfpack_add_application(mrclam ESTIMATOR mrclam_estimator
                           LIBS wolfpack::ceres wolfpack::json wolfpack::io wolfpack::plugin_odometry
                                wolfpack::plugin_range_bearing)
  # A differential drive calibrated while it runs (the paper's Sec. V-B), simulated.
  wolfpack_add_application(diff_drive ESTIMATOR diff_drive_estimator
                           LIBS wolfpack::ceres wolfpack::json wolfpack::plugin_odometry wolfpack::plugin_gnss)
  # Victoria Park end to end online.
  wolfpack_add_application(victoria_park ESTIMATOR victoria_park_estimator TEST_COST 40
                           LIBS wolfpack::ceres wolfpack::json wolfpack::io wolfpack::plugin_odometry
                                wolfpack::plugin_range_bearing)
  if(WOLFPACK_BUILD_TESTS)
    add_test(NAME "examples: pose_graph solves the five benchmark sets" COMMAND pose_graph)
    set_tests_properties("examples: pose_graph solves the five benchmark sets" PROPERTIES
      PASS_REGULAR_EXPRESSION "sphere2500.g2o +3 +2500 +4949")
    add_test(NAME "examples: mrclam runs the five robots online" COMMAND mrclam)
    set_tests_properties("examples: mrclam runs the five robots online" PROPERTIES PASS_REGULAR_EXPRESSION "\n5 +[0-9]+ +0\\.[0-9]")
    add_test(NAME "examples: mrclam writes a robot's trajectory as TUM"
             COMMAND mrclam --robot 2 --seconds 60 --trajectory ${CMAKE_CURRENT_BINARY_DIR}/mrclam_robot)
    set_tests_properties("examples: mrclam writes a robot's trajectory as TUM" PROPERTIES
      PASS_REGULAR_EXPRESSION "[0-9]+ keyframe poses written to .*mrclam_robot2\\.tum")
    add_test(NAME "examples: diff_drive calibrates its wheels while it runs" COMMAND diff_drive)
    set_tests_properties("examples: diff_drive calibrates its wheels while it runs" PROPERTIES
      PASS_REGULAR_EXPRESSION "error +[-+]0\\.[0-2][0-9][0-9] % [-+]0\\.[0-2][0-9][0-9] % [-+]0\\.[0-2][0-9][0-9] %")
  endif()
endif()
