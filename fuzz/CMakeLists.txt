# fuzz/: libFuzzer harnesses (WOLFPACK_FUZZ=ON, with Debian's clang as the C++ compiler), under
# AddressSanitizer + UndefinedBehaviorSanitizer. Each harness also runs as a ctest over its
# regressions/ folder (every input a fuzzer ever found, kept so the defect cannot come back);
# fuzzing itself is .ci/fuzz.sh (a bounded time per harness from seeds/ and ../shared/data).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "WOLFPACK_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

function(wolfpack_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE ${_fuzz_flags})
  target_compile_definitions(${name} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)  # as the sanitized tests (tests/CMakeLists.txt)
  target_link_options(${name} PRIVATE ${_fuzz_flags})
  wolfpack_warnings(${name})
  string(REGEX REPLACE "_fuzz$" "" _area ${name})
  add_test(NAME "fuzz: ${_area} regressions" COMMAND ${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${_area})
  set_tests_properties("fuzz: ${_area} regressions" PROPERTIES LABELS fuzz)
endfunction()

wolfpack_add_fuzzer(io_fuzz LIBS wolfpack::wolfpack)
if(TARGET wolfpack::ceres AND TARGET wolfpack::json)
  wolfpack_add_fuzzer(params_fuzz LIBS wolfpack::ceres wolfpack::json wolfpack::plugin_odometry
                      wolfpack::plugin_range_bearing wolfpack::plugin_absolute wolfpack::plugin_imu wolfpack::plugin_gnss)
endif()
