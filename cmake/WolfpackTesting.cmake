# wolfpack_add_test(<name> SOURCES <files...> [LIBS <targets...>])
# One Catch2 executable per area; every TEST_CASE becomes its own ctest entry.
# Tests that need ../shared/data read WOLFPACK_DATA_DIR and return 4 (skip) when it is missing.
include(Catch)

set(WOLFPACK_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "The recorded datasets (shared/data)")

function(wolfpack_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE wolfpack::wolfpack Catch2::Catch2WithMain ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE WOLFPACK_DATA_DIR="${WOLFPACK_DATA_DIR}")
  target_precompile_headers(${name} REUSE_FROM wolfpack_test_pch)
  wolfpack_warnings(${name})
  catch_discover_tests(${name} PROPERTIES SKIP_RETURN_CODE 4 ENVIRONMENT "WOLFPACK_DATA_DIR=${WOLFPACK_DATA_DIR}")
endfunction()
