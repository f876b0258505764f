# ctest driver (tests/consumer/CMakeLists.txt):
#   cmake -DBUILD_TREE=… -DPROJECT_DIR=… -DWORK_DIR=… -DCXX=… -P run_consumer_test.cmake
# cmake --install BUILD_TREE into WORK_DIR/prefix (emptied first), then configure/build/run the
# consumer project in WORK_DIR/build with only that prefix to find wolfpack in.
cmake_minimum_required(VERSION 3.21)

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
  message("--- ${what}\n${_out}")
  if(NOT _rc STREQUAL "0")
    message(FATAL_ERROR "consumer test: ${what} failed (${_rc})")
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(_prefix "${WORK_DIR}/prefix")
step("install the build tree into ${_prefix}" "${CMAKE_COMMAND}" --install "${BUILD_TREE}" --prefix "${_prefix}")
step("configure the consumer" "${CMAKE_COMMAND}" -S "${PROJECT_DIR}" -B "${WORK_DIR}/build"
  "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_PREFIX_PATH=${_prefix}" -DCMAKE_BUILD_TYPE=Release
  "-DWOLFPACK_EXPECTED_PREFIX=${_prefix}")
step("build the consumer" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build" -j1)
step("run the consumer" "${WORK_DIR}/build/consumer")
