# verifier/: chain compilation, linear solvers, analysis, design checks. Depends on lib/ only.
add_subdirectory(solver)
add_subdirectory(chain)
add_subdirectory(analysis)
add_subdirectory(checks)
add_library(mrsc_verifier INTERFACE)
target_link_libraries(mrsc_verifier INTERFACE mrsc_analysis mrsc_chain mrsc_solver mrsc_checks)
