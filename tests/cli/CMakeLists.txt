# tests/cli: the mrsc command end to end, as a user runs it. The sweep over every example file is the
# expensive part: it is labelled slow, so the sanitizer run (make test, ctest -LE slow) leaves it to the
# release build.
mrsc_add_test(test_cli SOURCES cli_test.cpp long_runs_test.cpp query_test.cpp picture_test.cpp LIBS mrsc_test_support nlohmann_json::nlohmann_json)
mrsc_add_test(test_cli_examples SOURCES examples_test.cpp LIBS mrsc_test_support nlohmann_json::nlohmann_json LABELS slow)
mrsc_add_test(test_cli_slow SOURCES scale_test.cpp LIBS mrsc_test_support nlohmann_json::nlohmann_json LABELS slow)

# Split runs: --shard and mrsc merge always; with MRSC_MPI, mpirun -np 2 --oversubscribe as well.
set(MRSC_DISTRIBUTED_TESTS shard_merge_test.cpp)
if(MRSC_MPI)
  list(APPEND MRSC_DISTRIBUTED_TESTS mpi_test.cpp)
endif()
mrsc_add_test(test_cli_distributed SOURCES ${MRSC_DISTRIBUTED_TESTS} LIBS mrsc_test_support nlohmann_json::nlohmann_json)
if(MRSC_MPI)
  target_compile_definitions(test_cli_distributed PRIVATE MRSC_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
