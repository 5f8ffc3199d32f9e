# verifier/chain: the exact round kernel and the compiled absorbing chain (docs/exact-analysis.md).
add_library(mrsc_chain STATIC
  ActTypes.cpp
  RobotOutcomes.cpp
  ApplyStage.cpp
  RoundKernel.cpp
  IStateLumping.cpp
  MemoryBudget.cpp
  ChainBuilder.cpp
  Interval.cpp
  RatFun.cpp)
target_link_libraries(mrsc_chain PUBLIC mrsc_model mrsc_world PRIVATE mrsc_util)
# GiNaC only for RatFun.cpp (analyze --parametric): its headers are seen by no other file.
target_link_libraries(mrsc_chain PRIVATE PkgConfig::GINAC)
