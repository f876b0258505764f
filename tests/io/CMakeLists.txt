wolfpack_add_test(io_tests SOURCES euroc_reader_test.cpp tum_test.cpp position_fixes_test.cpp g2o_test.cpp mrclam_test.cpp victoria_park_test.cpp player_test.cpp doc_snippets_test.cpp)
