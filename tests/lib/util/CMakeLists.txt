mrsc_add_test(test_lib_util SOURCES worker_pool_test.cpp LIBS mrsc_util)
