# verifier/analysis: solving the compiled chain (mrsc analyze, crosscheck, export, query).
add_library(mrsc_analysis STATIC
  TransientSystem.cpp
  ChainSolution.cpp
  Analysis.cpp
  Export.cpp
  SelfLoop.cpp
  PrismMomentExport.cpp
  Explain.cpp
  TaskFlow.cpp
  TaskDot.cpp
  Gradient.cpp
  Crosscheck.cpp
  Curves.cpp
  MeanField.cpp
  PropertyParser.cpp
  MomentChain.cpp
  PropertyCheck.cpp
  Bounds.cpp
  Parametric.cpp
  ParametricExport.cpp)
target_link_libraries(mrsc_analysis PUBLIC mrsc_chain mrsc_solver mrsc_montecarlo PRIVATE Eigen3::Eigen)
