# cli/: the thin `mrsc` command. Each subcommand is one file.
add_executable(mrsc
  main.cpp
  CheckCommand.cpp
  SimulateCommand.cpp
  AnalyzeCommand.cpp
  CrosscheckCommand.cpp
  ExportCommand.cpp
  QueryCommand.cpp
  PropertyOutput.cpp
  ColorCommand.cpp
  SynthCommand.cpp
  ConstructionCommand.cpp
  CurvesCommand.cpp
  Graphviz.cpp
  Output.cpp
  RunControl.cpp
  SimulationArgs.cpp)
target_include_directories(mrsc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mrsc PRIVATE mrsc_synth mrsc_verifier mrsc_analysis mrsc_montecarlo mrsc_construction mrsc_parse
  CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
