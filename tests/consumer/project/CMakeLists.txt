# A project that uses an installed wolfpack the way its users will: find_package + imported targets.
cmake_minimum_required(VERSION 3.21)
project(wolfpack_consumer LANGUAGES CXX)

find_package(wolfpack REQUIRED)

# It must be the installed package, not the source or build tree.
get_target_property(_inc wolfpack::wolfpack INTERFACE_INCLUDE_DIRECTORIES)
if(WOLFPACK_EXPECTED_PREFIX AND NOT wolfpack_DIR MATCHES "^${WOLFPACK_EXPECTED_PREFIX}/")
  message(FATAL_ERROR "found wolfpack at ${wolfpack_DIR}, not in the installed prefix ${WOLFPACK_EXPECTED_PREFIX}")
endif()
if(WOLFPACK_SOURCE_TREE AND _inc MATCHES "^${WOLFPACK_SOURCE_TREE}")
  message(FATAL_ERROR "wolfpack::wolfpack points into the source tree: ${_inc}")
endif()
message(STATUS "wolfpack ${wolfpack_VERSION} from ${wolfpack_DIR}; headers in ${_inc}")

# Every installed header, included together by one TU: the install carries every file a header
# needs. The JSON layer's headers only when the package provides wolfpack::json.
file(GLOB_RECURSE _headers "${_inc}/wolfpack/*.hpp")
set(_core "")
set(_json "")
foreach(_h IN LISTS _headers)
  file(RELATIVE_PATH _rel "${_inc}" "${_h}")
  if(_rel MATCHES "^wolfpack/params/")
    string(APPEND _json "#include <${_rel}>\n")
  elseif(NOT _rel MATCHES "^wolfpack/solver/ceres/")
    string(APPEND _core "#include <${_rel}>\n")
  endif()
endforeach()
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/all_core_headers.cpp" CONTENT "${_core}")

add_executable(consumer main.cpp "${CMAKE_CURRENT_BINARY_DIR}/all_core_headers.cpp")
target_link_libraries(consumer PRIVATE wolfpack::wolfpack)
target_compile_definitions(consumer PRIVATE WOLFPACK_CONSUMER_VERSION="${wolfpack_VERSION}")
if(TARGET wolfpack::json AND _json)
  file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/all_json_headers.cpp" CONTENT "${_json}")
  target_sources(consumer PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/all_json_headers.cpp")
  target_link_libraries(consumer PRIVATE wolfpack::json)
endif()
