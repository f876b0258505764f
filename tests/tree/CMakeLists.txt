wolfpack_add_test(tree_tests SOURCES pool_test.cpp tree_test.cpp tree_dot_test.cpp doc_snippets_test.cpp)
