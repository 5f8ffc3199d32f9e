# tests/verifier/solver: every backend against the others, against dense LU and against exact fractions.
# One executable; ctest lists one entry per test case. Whole suite: a few seconds (release).
# Boost.Graph's strong_components is the independent reference for the SCC search (header-only).
if(TARGET Boost::headers)
  set(MRSC_TEST_BOOST Boost::headers)
else()
  set(MRSC_TEST_BOOST Boost::boost)
endif()
mrsc_add_test(test_solver
  SOURCES
    RandomSystems.cpp
    ComponentsTest.cpp
    BackendsAgreeTest.cpp
    RationalSolverTest.cpp
    SolverEdgeCasesTest.cpp
    ComponentSweepTest.cpp
    ImcReachTest.cpp
  LIBS mrsc_solver Eigen3::Eigen ${MRSC_TEST_BOOST})
