# mrsc: principled design of controllers for minimalist multi-robot systems (Jones 2005).
# Layers, dependencies pointing down only: lib <- verifier <- synth <- api <- cli (and python/).
cmake_minimum_required(VERSION 3.25)
project(mrsc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# A consumer that includes mrsc with add_subdirectory gets the libraries only, unless it asks for more.
option(MRSC_BUILD_TESTS "Build the Catch2 tests" ${PROJECT_IS_TOP_LEVEL})
option(MRSC_BUILD_SLOW_TESTS "Also build the tests labelled slow (the example sweep, scale and grid tests)" ON)
option(MRSC_BUILD_CLI_TESTS "Also build the tests that run the mrsc command (off: the command is not built by default either)" ON)
option(MRSC_BUILD_SYNTH_TESTS "Also build the synthesis tests, tests/synth (off: synth/ is not built by default either)" ON)
option(MRSC_TEST_PER_CASE "One ctest entry per Catch2 test case (off: one entry per test program)" ON)
option(MRSC_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(MRSC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MRSC_BUILD_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; make fuzz)" OFF)
option(MRSC_UNITY_CLI "Compile the mrsc command's sources in a few unity batches (off: one object per source, for quicker rebuilds of one file)" ON)
# MRSC_MPI (mpirun -np K mrsc simulate) is declared in cmake/Dependencies.cmake: ON when MPI is found.
# The Python module (python/) needs pybind11 (Debian pybind11-dev, python3-pybind11): ON when it is found.
# The Debian packages (python3-pybind11, python3-pytest, python3-matplotlib) serve /usr/bin/python3; a
# python3 earlier on PATH (pyenv, a virtualenv) would lack them, so /usr/bin/python3 is preferred
# unless -DPython_EXECUTABLE=... names another. FindPython (not pybind11's older search) finds it.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
# Not in the sanitizer and fuzz trees: an ASan-instrumented module cannot be imported by a plain python3.
set(_python_default ${pybind11_FOUND})
if(MRSC_SANITIZE OR MRSC_BUILD_FUZZ)
  set(_python_default OFF)
endif()
option(MRSC_BUILD_PYTHON "Build the Python module mrsc (python/, pybind11)" ${_python_default})
if(MRSC_BUILD_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "mrsc: MRSC_BUILD_PYTHON needs pybind11 (Debian: pybind11-dev python3-pybind11)")
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# The static libraries also go into shared objects (the Python module).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# LLVM's lld (Debian lld) links the test programs several times faster than GNU ld, which matters
# most in the sanitizer tree (14 links of 4 s each, at the end of the build where nothing else runs).
# Only the link speed changes; without lld the default linker is used.
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=lld MRSC_HAVE_LLD)
if(MRSC_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()
# GCC 12 reports a false -Wrestrict in libstdc++'s string concatenation ("literal" + std::string&&,
# GCC bug 105651, fixed in GCC 13); nothing in mrsc triggers it otherwise.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(MRSC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The fuzz build (build-fuzz, make fuzz): every library instrumented for libFuzzer and the sanitizers;
# the targets of fuzz/ link the libFuzzer driver itself.
if(MRSC_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "mrsc: MRSC_BUILD_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14; "
                        "the compiler is ${CMAKE_CXX_COMPILER_ID}.")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)
include(GNUInstallDirs)
include(cmake/Headers.cmake)

add_subdirectory(lib)
add_subdirectory(verifier)
add_subdirectory(synth)
add_subdirectory(api)
add_subdirectory(cli)
if(MRSC_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(NOT MRSC_BUILD_CLI_TESTS)
  # Nothing runs the command or the facade's tests there (the sanitizer tree of make test), so neither
  # the command nor the facade above the layers is built by default.
  set_target_properties(mrsc mrsc_api PROPERTIES EXCLUDE_FROM_ALL TRUE)
endif()
if(NOT MRSC_BUILD_SYNTH_TESTS)
  # The same for the synthesis layer without its tests (the sanitizer tree): what links it still builds it.
  set_target_properties(mrsc_synth PROPERTIES EXCLUDE_FROM_ALL TRUE)
endif()

include(cmake/Install.cmake)

if(MRSC_BUILD_TESTS)
  enable_testing()
  include(Catch)
  add_subdirectory(tests)
endif()
if(MRSC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MRSC_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
