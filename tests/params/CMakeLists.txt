if(TARGET wolfpack::json)
  wolfpack_add_test(params_tests SOURCES reader_test.cpp errors_test.cpp load_test.cpp LIBS wolfpack::json)
endif()
