# tests/cli: the mrsc command end to end, as a user runs it. The sweep over every example file is the
# expensive part: it is labelled slow, so the sanitizer run (make test, ctest -LE slow) leaves it to the
# release build.
mrsc_add_test(test_cli RUNS_BINARY SOURCES cli_test.cpp long_runs_test.cpp query_test.cpp picture_test.cpp param_test.cpp
  parametric_cli_test.cpp LIBS mrsc_test_support mrsc_model nlohmann_json::nlohmann_json)
mrsc_add_test(test_cli_examples RUNS_BINARY SOURCES examples_test.cpp LIBS mrsc_test_support nlohmann_json::nlohmann_json LABELS slow)
mrsc_add_test(test_cli_slow RUNS_BINARY SOURCES scale_test.cpp LIBS mrsc_test_support nlohmann_json::nlohmann_json LABELS slow)

# Split runs: --shard and mrsc merge always; with MRSC_MPI, mpirun -np 2 --oversubscribe as well.
set(MRSC_DISTRIBUTED_TESTS shard_merge_test.cpp)
if(MRSC_MPI)
  list(APPEND MRSC_DISTRIBUTED_TESTS mpi_test.cpp)
endif()
mrsc_add_test(test_cli_distributed RUNS_BINARY SOURCES ${MRSC_DISTRIBUTED_TESTS} LIBS mrsc_test_support nlohmann_json::nlohmann_json)
if(MRSC_MPI AND TARGET test_cli_distributed)
  target_compile_definitions(test_cli_distributed PRIVATE MRSC_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
