# tests/verifier: mirrors verifier/.
add_subdirectory(chain)
add_subdirectory(solver)
add_subdirectory(analysis)
add_subdirectory(checks)
