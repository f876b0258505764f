find_package(Catch2 2.13 REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/WolfpackTesting.cmake)

# One precompiled header shared by every test executable (Eigen + Catch2 dominate compile time).
add_library(wolfpack_test_pch OBJECT pch_anchor.cpp)
target_link_libraries(wolfpack_test_pch PRIVATE wolfpack::wolfpack Catch2::Catch2)
target_precompile_headers(wolfpack_test_pch PRIVATE <Eigen/Core> <Eigen/Geometry> <catch2/catch.hpp>)
wolfpack_warnings(wolfpack_test_pch)

foreach(area meta lie state params motion)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
