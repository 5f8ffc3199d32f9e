# The inputs the fuzz targets of fuzz/ once crashed on (tests/fuzz-regressions/<target>/), replayed
# through the same target functions in the normal gcc build (and the ASan pass of make test).
mrsc_add_test(test_fuzz_regressions SOURCES regressions_test.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/model_reader.cpp ${PROJECT_SOURCE_DIR}/fuzz/rule_text.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/layout_reader.cpp ${PROJECT_SOURCE_DIR}/fuzz/property_parser.cpp
  LIBS mrsc_parse mrsc_construction mrsc_analysis)
target_include_directories(test_fuzz_regressions PRIVATE ${PROJECT_SOURCE_DIR}/fuzz ${PROJECT_SOURCE_DIR})
