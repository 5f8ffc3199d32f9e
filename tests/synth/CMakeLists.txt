# tests/synth: the synthesis methods of docs/synthesis.md on the aliasing examples and the construction
# tasks, checked against Fig. 4.4 by enumeration, against finite differences and a grid search.
add_library(mrsc_synth_fixtures STATIC Fixtures.cpp Grid.cpp)
target_include_directories(mrsc_synth_fixtures PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(mrsc_synth_fixtures PRIVATE MRSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(mrsc_synth_fixtures PUBLIC mrsc_synth mrsc_model mrsc_parse mrsc_analysis Catch2::Catch2)

mrsc_add_test(test_synth
  SOURCES baseline_test.cpp internal_state_test.cpp communication_test.cpp genetic_test.cpp gradient_test.cpp
  LIBS mrsc_synth mrsc_synth_fixtures mrsc_checks mrsc_analysis mrsc_parse mrsc_test_support)

# The fine grid search: about 30 000 exact gradient evaluations (1 s in Release, far more under ASan).
mrsc_add_test(test_synth_slow SOURCES gradient_grid_test.cpp LIBS mrsc_synth mrsc_synth_fixtures LABELS slow)

# The CLI tests run the mrsc binary (MRSC_BINARY), so it must be built first.
mrsc_add_test(test_synth_cli RUNS_BINARY SOURCES cli_test.cpp LIBS mrsc_test_support nlohmann_json::nlohmann_json)
mrsc_add_test(test_synth_cli_slow RUNS_BINARY SOURCES cli_slow_test.cpp LIBS mrsc_test_support nlohmann_json::nlohmann_json LABELS slow)

# The noise floor on Task 1: the choice among the candidates (each synthesized again), and the order of
# the four classes with 3 and 8 robots and default options (--noise-floor auto runs method 2 once per
# candidate floor, repeated controllers from the evaluator's memo: about 10 s in Release). End-to-end
# synthesis on the dissertation's task, so the release tree's, as the example sweep is.
mrsc_add_test(test_synth_noise_floor_slow SOURCES noise_floor_test.cpp noise_floor_slow_test.cpp LIBS mrsc_synth mrsc_synth_fixtures mrsc_analysis LABELS slow)
