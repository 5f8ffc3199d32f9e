# verifier/checks: the design checks of `mrsc check` and the communication graph colouring of
# `mrsc color` (docs/checks.md). Boost.Graph is header-only here (Boost::headers).
add_library(mrsc_checks STATIC
  Finding.cpp
  Text.cpp
  Observability.cpp
  ControllerReach.cpp
  Aliasing.cpp
  DeadEnds.cpp
  ControllerChecks.cpp
  PopulationChecks.cpp
  CommunicationSets.cpp
  InterferenceGraph.cpp
  GreedyColoring.cpp
  ExactColoring.cpp)
target_link_libraries(mrsc_checks PUBLIC mrsc_model mrsc_analysis PRIVATE mrsc_parse ${MRSC_BOOST_HEADERS})
