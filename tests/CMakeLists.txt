# tests/: Catch2 v2, mirroring the layers. One object holds CATCH_CONFIG_MAIN and nothing else.
# In a Release tree the test sources themselves are compiled with -O1: what they run fast is the
# libraries' code (and tests/support's brute force), which keeps -O3; the assertion macros' code gains
# nothing from -O3 but costs 40% more compile time (measured on task_dot_test.cpp: 10.2 s -> 6.0 s).
set(MRSC_TEST_OPTIMIZE $<$<CONFIG:Release>:-O1>)
add_library(mrsc_catch_main STATIC catch_main.cpp)
target_link_libraries(mrsc_catch_main PUBLIC Catch2::Catch2)
target_compile_options(mrsc_catch_main PRIVATE ${MRSC_TEST_OPTIMIZE})
# Catch2's own runner needs no sanitizer: compiled plainly it is 3x faster to build (37 s of the
# sanitizer tree), and the mrsc code it calls is instrumented where it is compiled.
if(MRSC_SANITIZE)
  set_target_properties(mrsc_catch_main PROPERTIES COMPILE_OPTIONS "")
endif()

# One precompiled header for every test source: Catch2 v2's single header and the standard headers
# most tests include. Parsing them again in each of about 140 test sources (75 in the sanitizer tree)
# cost about a second each (measured: ComponentSweepTest.cpp 5.6 s -> 4.6 s,
# population_world_test.cpp 4.0 s -> 2.9 s). Built once in this target, with the tests' own flags,
# and reused by every test program; mrsc_catch_main keeps its textual include (CATCH_CONFIG_MAIN must
# come before the header). A test source still includes what it uses. The target is an (empty)
# executable because gcc refuses a header compiled with a library's -fPIC in a -fPIE program.
add_executable(mrsc_test_pch test_pch.cpp)
target_link_libraries(mrsc_test_pch PRIVATE Catch2::Catch2)
target_compile_options(mrsc_test_pch PRIVATE ${MRSC_TEST_OPTIMIZE})
target_precompile_headers(mrsc_test_pch PRIVATE
  <catch2/catch.hpp> <algorithm> <array> <chrono> <cmath> <functional> <map> <memory> <numeric>
  <optional> <random> <sstream> <string> <unordered_map> <vector>)

# mrsc_add_test(NAME [RUNS_BINARY] [COST C] SOURCES... LIBS ...): one executable, one ctest entry per
# TEST_CASE, or one for the whole program with -DMRSC_TEST_PER_CASE=OFF (the sanitizer tree of make test,
# where most cases take less than the start of an instrumented process; no test relies on a process of
# its own: the signal test restores the handlers, scratch files are per process and per name).
# RUNS_BINARY: the tests run the built mrsc command (MRSC_BINARY), which is then built first.
# COST: in the one-entry-per-program mode, the program's share of the run, so that ctest starts the long
# programs first in a fresh tree (it has no timings yet).
# The sanitizer tree of make test builds neither the tests labelled slow (-DMRSC_BUILD_SLOW_TESTS=OFF;
# ctest -LE slow would skip them) nor those that run the binary (-DMRSC_BUILD_CLI_TESTS=OFF): it is
# for the unit tests and the fuzz corpus, the end-to-end runs are the release tree's.
function(mrsc_add_test name)
  cmake_parse_arguments(T "RUNS_BINARY" "COST" "SOURCES;LIBS;LABELS" ${ARGN})
  if("slow" IN_LIST T_LABELS AND NOT MRSC_BUILD_SLOW_TESTS)
    return()
  endif()
  if(T_RUNS_BINARY AND NOT MRSC_BUILD_CLI_TESTS)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  target_compile_options(${name} PRIVATE ${MRSC_TEST_OPTIMIZE})
  if(MRSC_SANITIZE)
    target_compile_definitions(${name} PRIVATE MRSC_SANITIZED_TESTS)  # fewer random cases: TestScale.hpp
  endif()
  target_link_libraries(${name} PRIVATE mrsc_catch_main ${T_LIBS})
  target_precompile_headers(${name} REUSE_FROM mrsc_test_pch)
  # With the standard headers precompiled, gcc 12 at -O1 no longer treats libstdc++'s inlined string
  # concatenation as system-header code and reports the false positives of the -Wrestrict note in
  # the top CMakeLists.txt under two more names ("forming offset [32, 49] is out of the bounds
  # [0, 32]", "writing 49 bytes into a region of size 16") in five test sources, on code such as
  # std::string(MRSC_SOURCE_DIR) + "/examples/...".
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${name} PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    MRSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MRSC_BINARY="$<TARGET_FILE:mrsc>")
  if(T_RUNS_BINARY)
    add_dependencies(${name} mrsc)
  endif()
  # A fresh tree has no timings yet, so ctest starts the tests in the order they are listed; the slow
  # ones are told to start first (COST), so that the run does not end on one long test and one idle core.
  set(_cost 0)
  if("slow" IN_LIST T_LABELS)
    set(_cost 100)
  endif()
  if(MRSC_TEST_PER_CASE)
    catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES LABELS "${T_LABELS}" COST ${_cost})
  else()
    # One entry per program, named after it (ctest -R test_solver); one case: bin/test_solver "its name".
    if(T_COST)
      set(_cost ${T_COST})
    endif()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" COST ${_cost})
  endif()
endfunction()

# A test case whose name starts with "-" is run by ctest as `test_x "--name"`, which Catch2 reads as
# an option: "--help ..." printed the help and passed without running. Names must not start so.
add_test(NAME "tests: no TEST_CASE name starts with '-'"
  COMMAND sh -c "! grep -rn 'TEST_CASE(\"-' '${PROJECT_SOURCE_DIR}/tests'")

add_subdirectory(support)
add_subdirectory(lib)
add_subdirectory(verifier)
if(MRSC_BUILD_SYNTH_TESTS)
  add_subdirectory(synth)
endif()
add_subdirectory(api)
add_subdirectory(cli)
add_subdirectory(fuzz)
if(MRSC_BUILD_PYTHON AND MRSC_BUILD_CLI_TESTS)  # they compare the module with the command
  add_subdirectory(python)
endif()

# The installed package as a user's project sees it (tests/consumer): cmake --install into a temporary
# prefix, find_package(mrsc), build, and the program's P(success) equals the command's (and the installed
# Python module's, when it is built). Release tree only:
# it installs the command too, which the sanitizer tree does not build.
if(MRSC_BUILD_CLI_TESTS)
  add_test(NAME "consumer: find_package(mrsc) from an installed prefix"
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/consumer/run-consumer.sh ${PROJECT_BINARY_DIR} $<TARGET_FILE:mrsc>
            ${PROJECT_SOURCE_DIR}/examples/construction/task1-dact-nois-nocomm.yaml
            $<$<BOOL:${MRSC_BUILD_PYTHON}>:${Python_EXECUTABLE}>)
  set_tests_properties("consumer: find_package(mrsc) from an installed prefix" PROPERTIES LABELS package COST 100)
endif()
