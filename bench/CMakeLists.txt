# bench/: Google Benchmark programs; docs/performance.md quotes their output with the commands.
# Not in the default build (19 CPU-s that make test does not need): `make bench` builds them (the target
# mrsc_bench, `cmake --build build --target mrsc_bench`) and runs them.
add_executable(mrsc-bench-mc EXCLUDE_FROM_ALL bench_montecarlo.cpp)
target_link_libraries(mrsc-bench-mc PRIVATE mrsc_montecarlo mrsc_parse benchmark::benchmark)
target_compile_definitions(mrsc-bench-mc PRIVATE MRSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The solver benchmark also solves one real chain (Task 1), hence the analysis and the reader.
add_executable(mrsc-bench-solver EXCLUDE_FROM_ALL bench_solver.cpp)
target_link_libraries(mrsc-bench-solver PRIVATE mrsc_solver mrsc_analysis mrsc_parse benchmark::benchmark)
target_compile_definitions(mrsc-bench-solver PRIVATE MRSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(mrsc-bench-chain EXCLUDE_FROM_ALL bench_chain.cpp)
target_link_libraries(mrsc-bench-chain PRIVATE mrsc_analysis mrsc_parse benchmark::benchmark)
target_compile_definitions(mrsc-bench-chain PRIVATE MRSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(mrsc-bench-foraging EXCLUDE_FROM_ALL bench_foraging.cpp)
target_link_libraries(mrsc-bench-foraging PRIVATE mrsc_analysis mrsc_montecarlo mrsc_parse benchmark::benchmark)
target_compile_definitions(mrsc-bench-foraging PRIVATE MRSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(mrsc-bench-bounds EXCLUDE_FROM_ALL bench_bounds.cpp)
target_link_libraries(mrsc-bench-bounds PRIVATE mrsc_api benchmark::benchmark)
target_compile_definitions(mrsc-bench-bounds PRIVATE MRSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")


# analyze --parametric on Task 1 + Table 5.1 at 2 robots (issue 11's <= 5 s target).
add_executable(mrsc-bench-parametric EXCLUDE_FROM_ALL bench_parametric.cpp)
target_link_libraries(mrsc-bench-parametric PRIVATE mrsc_analysis mrsc_parse benchmark::benchmark)
target_compile_definitions(mrsc-bench-parametric PRIVATE MRSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_custom_target(mrsc_bench)
add_dependencies(mrsc_bench mrsc-bench-mc mrsc-bench-solver mrsc-bench-chain mrsc-bench-foraging mrsc-bench-bounds mrsc-bench-parametric)
