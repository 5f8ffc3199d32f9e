# tests/verifier/solver: every backend against the others, against dense LU and against exact fractions.
# One executable; ctest lists one entry per test case. Whole suite: about a second (release).
mrsc_add_test(test_solver
  SOURCES
    RandomSystems.cpp
    ComponentsTest.cpp
    BackendsAgreeTest.cpp
    RationalSolverTest.cpp
    SolverEdgeCasesTest.cpp
  LIBS mrsc_solver Eigen3::Eigen)
