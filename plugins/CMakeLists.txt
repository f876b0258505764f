# Plugins: one folder per sensor modality, each self-contained (ARCHITECTURE.md §2):
#   plugins/<name>/include/wolfpack/plugins/<name>/*.hpp   its sensor, processor, factor, landmark types
#   plugins/<name>/tests/*.cpp                            its tests (one Catch2 executable: plugin_<name>_tests)
#   plugins/<name>/README.md                               what it provides; the plugins it depends on
#   plugins/<name>/tests/depends.txt (optional)            other plugins its tests compose with, one name a
#                                                         line (e.g. `odometry`): tests/CMakeLists.txt links
#                                                         wolfpack::plugin_<each> into plugin_<name>_tests
# A new modality is a new folder: nothing in the core (include/wolfpack/) or in this file changes.
# Target: wolfpack::plugin_<name> (INTERFACE: its include folder + wolfpack::wolfpack), installed and
# exported with the core (top-level CMakeLists.txt).
file(GLOB _plugin_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _plugin_dirs)
foreach(_dir IN LISTS _plugin_dirs)
  if(NOT IS_DIRECTORY ${_dir} OR NOT EXISTS ${_dir}/include)
    continue()
  endif()
  get_filename_component(_name ${_dir} NAME)
  add_library(wolfpack_plugin_${_name} INTERFACE)
  add_library(wolfpack::plugin_${_name} ALIAS wolfpack_plugin_${_name})
  set_target_properties(wolfpack_plugin_${_name} PROPERTIES EXPORT_NAME plugin_${_name})
  target_include_directories(wolfpack_plugin_${_name} INTERFACE
    $<BUILD_INTERFACE:${_dir}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(wolfpack_plugin_${_name} INTERFACE wolfpack::wolfpack)
  install(DIRECTORY ${_dir}/include/wolfpack DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY WOLFPACK_PLUGINS ${_name})
endforeach()
# Tests are added from tests/CMakeLists.txt (after the shared precompiled header exists).
