# tests/support: test-only code that checks the engines independently: the brute-force exact
# evaluator of docs/semantics.md, the random model generator and a small in-code model builder.
add_library(mrsc_test_support STATIC
  AliasingModels.cpp
  BruteForce.cpp
  LargeModels.cpp
  ModelBuilder.cpp
  RandomModel.cpp
  RandomPopulation.cpp
  RationalSystems.cpp
  RunMrsc.cpp)
target_include_directories(mrsc_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(mrsc_test_support PUBLIC mrsc_model mrsc_world mrsc_gmp mrsc_parse Threads::Threads)
target_compile_definitions(mrsc_test_support PRIVATE
  MRSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MRSC_BINARY="$<TARGET_FILE:mrsc>")

mrsc_add_test(test_support
  SOURCES BruteForceTest.cpp RandomModelTest.cpp ReaderRoundTripTest.cpp
  LIBS mrsc_test_support)

# The brute-force evaluator of properties. It reads the property syntax tree of verifier/analysis
# (the parser is shared, as the model reader is) and none of the engine's chains or checkers.
add_library(mrsc_test_properties STATIC BruteForceProperties.cpp)
target_link_libraries(mrsc_test_properties PUBLIC mrsc_test_support mrsc_analysis)
