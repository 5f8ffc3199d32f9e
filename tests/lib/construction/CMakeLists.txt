# Tests of the construction front end (lib/construction, docs/construction.md): geometry, layout
# reading and its errors, the generated O and P, the transcribed examples, the --show picture; and the
# command itself.
mrsc_add_test(test_lib_construction
  SOURCES sites_test.cpp layout_test.cpp model_builder_test.cpp examples_test.cpp show_svg_test.cpp
  LIBS mrsc_construction mrsc_parse)
# These run the mrsc binary (construction, check, analyze), so they are built after it; a separate
# executable keeps the library tests buildable on their own.
mrsc_add_test(test_construction_command RUNS_BINARY SOURCES command_test.cpp exact_test.cpp
  LIBS mrsc_construction mrsc_parse mrsc_test_support nlohmann_json::nlohmann_json)
