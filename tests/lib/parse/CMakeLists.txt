mrsc_add_test(test_lib_parse SOURCES reader_test.cpp reader_errors_test.cpp scale_test.cpp LIBS mrsc_parse mrsc_test_support)
