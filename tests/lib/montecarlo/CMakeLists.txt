# tests/lib/montecarlo: the Monte Carlo engine (lib/montecarlo) and the `mrsc simulate` command.
mrsc_add_test(test_lib_montecarlo
  SOURCES interval_test.cpp trial_test.cpp round_rules_test.cpp simulate_test.cpp distribution_test.cpp
  LIBS mrsc_montecarlo mrsc_test_support)
# Random models against the exact brute force: the heaviest case here.
mrsc_add_test(test_lib_montecarlo_brute_force
  SOURCES brute_force_agreement_test.cpp
  LIBS mrsc_montecarlo mrsc_test_support)
# Runs the built `mrsc` binary (MRSC_BINARY) on examples/aliasing.
mrsc_add_test(test_cli_simulate RUNS_BINARY
  SOURCES simulate_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)
