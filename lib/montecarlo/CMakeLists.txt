# lib/montecarlo: the Monte Carlo engine (Fig. 4.2) over docs/semantics.md, and its intervals.
# Boost.Math (headers) gives the normal and beta quantiles; Threads runs trials in parallel.
add_library(mrsc_montecarlo STATIC
  Alias.cpp
  ActTables.cpp
  CompiledModel.cpp
  RoundFold.cpp
  Trial.cpp
  Interval.cpp
  Simulate.cpp
  TrialCounts.cpp
  SimulateCurves.cpp)
target_link_libraries(mrsc_montecarlo PUBLIC mrsc_model mrsc_world PRIVATE mrsc_util Threads::Threads ${MRSC_BOOST_HEADERS})
