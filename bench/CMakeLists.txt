# bench/: Google Benchmark programs (docs/performance.md quotes them).

# Monte Carlo throughput in robot-rounds per second (docs/performance.md, "Monte Carlo").
add_executable(mrsc-bench-mc bench_montecarlo.cpp)
target_link_libraries(mrsc-bench-mc PRIVATE mrsc_montecarlo mrsc_parse benchmark::benchmark)
target_compile_definitions(mrsc-bench-mc PRIVATE MRSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
