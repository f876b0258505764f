wolfpack_add_test(state_tests SOURCES
  time_stamp_test.cpp
  state_key_test.cpp
  state_block_test.cpp
  state_composite_test.cpp
  doc_snippets_test.cpp)
