# tests/cli: the mrsc command end to end, on every example file, as a user runs it.
mrsc_add_test(test_cli SOURCES cli_test.cpp examples_test.cpp query_test.cpp LIBS mrsc_test_support nlohmann_json::nlohmann_json)
