# A project that uses an installed wolfpack the way its users will: find_package + imported targets.
cmake_minimum_required(VERSION 3.21)
project(wolfpack_consumer LANGUAGES CXX)

find_package(wolfpack REQUIRED)

# It must be the installed package, not the source or build tree (the driver passes the prefix).
get_target_property(_inc wolfpack::wolfpack INTERFACE_INCLUDE_DIRECTORIES)
if(WOLFPACK_EXPECTED_PREFIX)
  foreach(_path IN ITEMS "${wolfpack_DIR}" ${_inc})
    cmake_path(IS_PREFIX WOLFPACK_EXPECTED_PREFIX "${_path}" NORMALIZE _inside)
    if(NOT _inside)
      message(FATAL_ERROR "wolfpack comes from ${_path}, not from the installed prefix ${WOLFPACK_EXPECTED_PREFIX}")
    endif()
  endforeach()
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

# The plugins the examples link are imported targets too: a project that copies an example's CMake
# (wolfpack::plugin_odometry, …) must find them. Each one is linked, and plugins.cpp composes a
# Problem from two of them.
if(NOT wolfpack_PLUGINS)
  message(FATAL_ERROR "the installed wolfpack lists no plugins (wolfpack_PLUGINS)")
endif()
foreach(_plugin IN LISTS wolfpack_PLUGINS)
  if(NOT TARGET wolfpack::plugin_${_plugin})
    message(FATAL_ERROR "wolfpack::plugin_${_plugin} is listed in wolfpack_PLUGINS but not exported")
  endif()
  target_link_libraries(consumer PRIVATE wolfpack::plugin_${_plugin})
endforeach()
target_sources(consumer PRIVATE plugins.cpp)
message(STATUS "plugins: ${wolfpack_PLUGINS}")

# wolfpack::motion is a compiled library (the motion models' double code): its archive is installed
# and links, and linking it switches the model headers to its extern instantiations.
if(NOT TARGET wolfpack::motion)
  message(FATAL_ERROR "the installed wolfpack has no wolfpack::motion")
endif()
target_sources(consumer PRIVATE motion.cpp)
target_link_libraries(consumer PRIVATE wolfpack::motion)

# wolfpack::io is a compiled library (the readers and writers of io/): its archive is installed and
# links, and linking it switches the io/ headers to declarations.
if(NOT TARGET wolfpack::io)
  message(FATAL_ERROR "the installed wolfpack has no wolfpack::io")
endif()
target_sources(consumer PRIVATE io.cpp)
target_link_libraries(consumer PRIVATE wolfpack::io)

# wolfpack::ceres is a compiled library: its archive is installed and links.
if(TARGET wolfpack::ceres)
  target_sources(consumer PRIVATE ceres.cpp)
  target_link_libraries(consumer PRIVATE wolfpack::ceres)
else()
  message(FATAL_ERROR "the installed wolfpack has no wolfpack::ceres (Ceres was found when it was built)")
endif()
