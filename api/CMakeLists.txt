# api/: the facade (mrsc/mrsc.hpp) above synth/ and below cli/; the command and the Python module
# call it, so that they compute and report the same (docs/library.md).
add_library(mrsc_api STATIC Facade.cpp ParameterArgs.cpp Json.cpp Synthesize.cpp Crosscheck.cpp Export.cpp Sweep.cpp SweepPicture.cpp SweepShare.cpp)
target_link_libraries(mrsc_api
  PUBLIC mrsc_headers mrsc_synth mrsc_verifier mrsc_analysis mrsc_checks mrsc_montecarlo mrsc_construction mrsc_parse
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)  # only Json.cpp; consumers of mrsc::api need no nlohmann
# The JSON of the reports is formatting (nlohmann's templates), the computing is in the layers: -O1, as
# for the command's own sources (cli/CMakeLists.txt), for compile time.
set_source_files_properties(Json.cpp PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-O1>)
