# verifier/solver: the linear solvers of (I − Q) x = b: one interface, one file pair per backend, one factory.
# SuiteSparse and Eigen stay private: no header of this library includes them.
add_library(mrsc_solver STATIC
  SolveResult.cpp
  SolverOptions.cpp
  SystemChecks.cpp
  SystemBlock.cpp
  Components.cpp
  SolveSteps.cpp
  DenseBlock.cpp
  ComponentSweep.cpp
  Umfpack.cpp
  SlipLu.cpp
  TopologicalSolver.cpp
  LuSolver.cpp
  IterativeSolver.cpp
  RationalSolver.cpp
  RationalDoubleSolver.cpp
  SolverFactory.cpp
  ImcReach.cpp
  ImcReward.cpp)
target_link_libraries(mrsc_solver PUBLIC mrsc_headers mrsc_model mrsc_gmp PRIVATE Eigen3::Eigen mrsc_suitesparse)
