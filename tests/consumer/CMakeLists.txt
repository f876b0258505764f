# The installed package works for a consumer: install this build tree into a fresh prefix, then
# configure, build and run tests/consumer/project against it alone (CMAKE_PREFIX_PATH = the prefix,
# the source tree nowhere on its paths). See run_consumer_test.cmake.
add_test(NAME consumer_installed_package COMMAND "${CMAKE_COMMAND}"
  "-DBUILD_TREE=${PROJECT_BINARY_DIR}"
  "-DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project"
  "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer"
  "-DCXX=${CMAKE_CXX_COMPILER}"
  -P "${CMAKE_CURRENT_SOURCE_DIR}/run_consumer_test.cmake")
set_tests_properties(consumer_installed_package PROPERTIES LABELS "install" TIMEOUT 600)
