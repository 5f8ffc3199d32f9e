# tests/api: the facade (mrsc/mrsc.hpp) against the command, and the example of docs/library.md,
# built from the same source as the page shows and run on an example model.
mrsc_add_test(test_api RUNS_BINARY SOURCES facade_test.cpp sweep_test.cpp LIBS mrsc_api mrsc_test_support nlohmann_json::nlohmann_json)

if(MRSC_BUILD_CLI_TESTS)
  add_executable(library_example library_example.cpp)
  target_link_libraries(library_example PRIVATE mrsc_api)
  add_test(NAME "api: the example of docs/library.md runs"
    COMMAND library_example ${PROJECT_SOURCE_DIR}/examples/aliasing/internal-state.yaml)
  set_tests_properties("api: the example of docs/library.md runs" PROPERTIES LABELS api
    PASS_REGULAR_EXPRESSION "N = 4  P\\(success\\) = .*fails in")
endif()
