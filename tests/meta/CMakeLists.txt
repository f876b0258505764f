wolfpack_add_test(meta_tests SOURCES
  type_list_static.cpp
  type_list_test.cpp
  fixed_string_test.cpp
  doc_snippets_test.cpp)
