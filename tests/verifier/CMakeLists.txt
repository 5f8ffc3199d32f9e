# tests/verifier
add_subdirectory(chain)
add_subdirectory(solver)
