# cli/: the thin `mrsc` command. Each subcommand is one file; check, analyze, simulate, crosscheck, export and synth call the facade (api/).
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
  SimulationArgs.cpp
  SimulationReport.cpp
  SimulationPart.cpp
  MergeCommand.cpp
  SweepCommand.cpp
  Distributed.cpp)
target_include_directories(mrsc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The command's own sources parse options and format output; the work is in the libraries, which keep
# -O3. -O1 here costs nothing at run time and saves a third of their compile time, most of it CLI11's
# and nlohmann/json's templates (measured on AnalyzeCommand.cpp: 17.9 s -> 10.9 s).
target_compile_options(mrsc PRIVATE $<$<CONFIG:Release>:-O1>)
# A unity build (sources compiled together in a few batches): each source alone cost 12-17 CPU-s, most
# of it parsing CLI11 (header-only) and nlohmann/json again, which a batch parses once (docs/testing.md).
# Helpers shared by several commands live in Output.hpp; file-local ones must have distinct names.
set_target_properties(mrsc PROPERTIES UNITY_BUILD ${MRSC_UNITY_CLI} UNITY_BUILD_BATCH_SIZE 8)
target_link_libraries(mrsc PRIVATE mrsc_api mrsc_synth mrsc_verifier mrsc_analysis mrsc_montecarlo mrsc_construction mrsc_parse
  CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)

# MRSC_MPI (cmake/Dependencies.cmake): the MPI layer is cli/Mpi.cpp, else the one-process cli/NoMpi.cpp.
# Only the C API is used; the skip macros keep the deprecated C++ bindings out of the build.
if(MRSC_MPI)
  target_sources(mrsc PRIVATE Mpi.cpp)
  target_link_libraries(mrsc PRIVATE MPI::MPI_CXX)
  target_compile_definitions(mrsc PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
else()
  target_sources(mrsc PRIVATE NoMpi.cpp)
endif()
