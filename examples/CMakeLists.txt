# Each example teaches one thing; the README's main command runs the current main example.
foreach(example lie_tour)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${example}.cpp)
    add_executable(${example} ${example}.cpp)
    target_link_libraries(${example} PRIVATE wolfpack::wolfpack)
    wolfpack_warnings(${example})
  endif()
endforeach()
