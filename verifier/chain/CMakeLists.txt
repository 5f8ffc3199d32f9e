# verifier/chain: the exact round kernel and the compiled absorbing chain (docs/exact-analysis.md).
add_library(mrsc_chain STATIC
  ActTypes.cpp
  RobotOutcomes.cpp
  ApplyStage.cpp
  RoundKernel.cpp
  IStateLumping.cpp
  MemoryBudget.cpp
  ChainBuilder.cpp
  Interval.cpp)
target_link_libraries(mrsc_chain PUBLIC mrsc_model mrsc_world)
