wolfpack_add_test(state_tests SOURCES
  time_stamp_test.cpp)
