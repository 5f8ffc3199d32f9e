# synth/: the controller synthesis methods of Section 4.2 (docs/synthesis.md), one file per method,
# scored by the exact chain (verifier/analysis) or Monte Carlo (lib/montecarlo).
add_library(mrsc_synth STATIC
  Structure.cpp
  ControllerDraft.cpp
  Evaluator.cpp
  Objective.cpp
  DActNoISNoComm.cpp
  DActISNoComm.cpp
  DActNoISComm.cpp
  PActGenetic.cpp
  PActGradient.cpp
  Synthesize.cpp)
# Debian 12's libnlopt-cxx-dev ships two CMake configs: nlopt (target NLopt::nlopt, found first by
# find_package(NLopt)) and nlopt_cxx (NLopt::nlopt_cxx). nlopt.hpp only calls the C API, so either works.
if(TARGET NLopt::nlopt_cxx)
  set(MRSC_NLOPT NLopt::nlopt_cxx)
else()
  set(MRSC_NLOPT NLopt::nlopt)
endif()
target_link_libraries(mrsc_synth
  PUBLIC mrsc_model mrsc_analysis mrsc_montecarlo
  PRIVATE mrsc_checks mrsc_parse ${MRSC_NLOPT})
