# tests/verifier/checks: the design checks and the communication graph colouring (docs/checks.md).
# COST: as one ctest entry (the sanitizer tree) the second longest program there.
mrsc_add_test(test_verifier_checks COST 30
  SOURCES observability_test.cpp controller_checks_test.cpp soundness_test.cpp coloring_test.cpp
          communication_sets_test.cpp
  LIBS mrsc_checks mrsc_analysis mrsc_test_support mrsc_parse)
# The CLI tests run the mrsc binary (MRSC_BINARY), so it must be built first.
mrsc_add_test(test_checks_cli RUNS_BINARY SOURCES cli_test.cpp LIBS mrsc_test_support nlohmann_json::nlohmann_json)
