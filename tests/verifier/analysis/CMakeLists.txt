# COST: as one ctest entry (the sanitizer tree) the longest program there, a third of that tree's test time.
mrsc_add_test(test_verifier_analysis COST 40 SOURCES hand_values_test.cpp transient_system_test.cpp brute_force_agreement_test.cpp export_test.cpp explain_test.cpp task_flow_test.cpp task_dot_test.cpp gradient_test.cpp crosscheck_test.cpp lumping_test.cpp population_agreement_test.cpp curves_test.cpp bounds_test.cpp
  parametric_test.cpp
  LIBS mrsc_analysis mrsc_checks mrsc_test_support mrsc_parse)

# The same solvers on every example at the file's own N: heavy (the construction chains), so the
# sanitizer pass skips it (label slow).
mrsc_add_test(test_verifier_analysis_examples SOURCES examples_solvers_test.cpp LIBS mrsc_analysis mrsc_parse LABELS slow)

# mrsc query: the property parser, the checker against the brute force and hand values, the exports.
mrsc_add_test(test_verifier_properties SOURCES property_parser_test.cpp property_check_test.cpp property_export_test.cpp
  LIBS mrsc_analysis mrsc_test_properties mrsc_parse)

# The claims of Section 5.2.3 on the foraging examples (N = 10 chains and Monte Carlo): seconds in a
# release build, minutes under the sanitizers, so the sanitizer pass skips them (label slow).
mrsc_add_test(test_verifier_analysis_foraging SOURCES foraging_test.cpp LIBS mrsc_analysis mrsc_checks mrsc_synth mrsc_parse LABELS slow)
