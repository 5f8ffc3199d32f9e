# Finds every third-party dependency of mrsc; a missing one stops configure naming its Debian package.
# All come from Debian 12 packages; scripts/install-deps.sh installs them (make build runs it).

function(mrsc_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR
      "mrsc: ${what} not found. Install the Debian package '${package}' "
      "(apt-get install ${package}), or run 'make build', which installs what is missing when run as root.")
  endif()
endfunction()

# Eigen (header-only): the dense LU of small strongly connected components (verifier/solver/DenseBlock),
# the sparse matrices and iterative solvers of verifier/solver (BiCGSTAB, GMRES), the small dense systems
# of the gradient (verifier/analysis/Gradient).
find_package(Eigen3 3.3 QUIET NO_MODULE)
mrsc_require(Eigen3_FOUND "Eigen 3" libeigen3-dev)

# Boost (headers only): Boost.Graph for the checks (strong components, vertex colouring of Eq. 4.1),
# Boost.Math for the Monte Carlo intervals (normal and beta quantiles).
find_package(Boost 1.74 QUIET)
if(Boost_FOUND AND NOT EXISTS "${Boost_INCLUDE_DIRS}/boost/graph/strong_components.hpp")
  set(Boost_FOUND FALSE)
endif()
mrsc_require(Boost_FOUND "Boost.Graph" libboost-graph-dev)
if(TARGET Boost::headers)
  set(MRSC_BOOST_HEADERS Boost::headers)
else()
  set(MRSC_BOOST_HEADERS Boost::boost)
endif()

# SuiteSparse: UMFPACK (sparse LU), SLIP_LU (exact rational LU); AMD, COLAMD and CHOLMOD are the
# orderings UMFPACK links.
find_path(SUITESPARSE_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse)
find_path(SLIPLU_INCLUDE_DIR SLIP_LU.h PATH_SUFFIXES suitesparse)
foreach(lib umfpack amd colamd cholmod suitesparseconfig sliplu)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib})
  if(NOT SUITESPARSE_${lib}_LIBRARY)
    set(SUITESPARSE_INCLUDE_DIR SUITESPARSE_INCLUDE_DIR-NOTFOUND)
  endif()
endforeach()
if(SUITESPARSE_INCLUDE_DIR AND SLIPLU_INCLUDE_DIR)
  set(SuiteSparse_OK TRUE)
else()
  set(SuiteSparse_OK FALSE)
endif()
mrsc_require(SuiteSparse_OK "SuiteSparse (UMFPACK, SLIP_LU)" libsuitesparse-dev)
add_library(mrsc_suitesparse INTERFACE)
target_include_directories(mrsc_suitesparse SYSTEM INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(mrsc_suitesparse INTERFACE
  ${SUITESPARSE_sliplu_LIBRARY} ${SUITESPARSE_umfpack_LIBRARY}
  ${SUITESPARSE_cholmod_LIBRARY} ${SUITESPARSE_amd_LIBRARY}
  ${SUITESPARSE_colamd_LIBRARY} ${SUITESPARSE_suitesparseconfig_LIBRARY})

# GMP: exact rational probabilities (the rational solver, exact decimals from the model file).
find_path(GMPXX_INCLUDE_DIR gmpxx.h)
find_library(GMP_LIBRARY gmp)
find_library(GMPXX_LIBRARY gmpxx)
if(GMPXX_INCLUDE_DIR AND GMP_LIBRARY AND GMPXX_LIBRARY)
  set(GMP_OK TRUE)
else()
  set(GMP_OK FALSE)
endif()
mrsc_require(GMP_OK "GMP with C++ bindings (gmpxx)" libgmp-dev)
add_library(mrsc_gmp INTERFACE)
target_include_directories(mrsc_gmp SYSTEM INTERFACE ${GMPXX_INCLUDE_DIR})
target_link_libraries(mrsc_gmp INTERFACE ${GMPXX_LIBRARY} ${GMP_LIBRARY})

# MPFR: SLIP_LU.h includes mpfr.h (libsliplu itself already links libmpfr).
find_path(MPFR_INCLUDE_DIR mpfr.h)
if(MPFR_INCLUDE_DIR)
  set(MPFR_OK TRUE)
else()
  set(MPFR_OK FALSE)
endif()
mrsc_require(MPFR_OK "MPFR headers (needed by SuiteSparse's SLIP_LU.h)" libmpfr-dev)

# GiNaC (with CLN): the rational functions of analyze/export --parametric (verifier/chain/RatFun.cpp,
# the only file that includes it). Issue 11 asks for a real computer-algebra library for them rather
# than hand-written polynomial arithmetic: GiNaC's normal() (multivariate gcd) keeps every function
# in lowest terms, which is what makes equality and "is this the zero function" exact tests.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(GINAC QUIET IMPORTED_TARGET ginac)
endif()
mrsc_require(GINAC_FOUND "GiNaC" libginac-dev)

# yaml-cpp: the model file (it keeps line/column marks for error messages).
find_package(yaml-cpp 0.6 QUIET)
mrsc_require(yaml-cpp_FOUND "yaml-cpp" libyaml-cpp-dev)

# CLI11: the mrsc command line.
find_package(CLI11 2.1 QUIET)
mrsc_require(CLI11_FOUND "CLI11" libcli11-dev)

# nlohmann/json: every --json output.
find_package(nlohmann_json 3.9 QUIET)
mrsc_require(nlohmann_json_FOUND "nlohmann/json" nlohmann-json3-dev)

# NLopt: bound-constrained optimisation for gradient synthesis.
find_package(NLopt 2.6 QUIET)
mrsc_require(NLopt_FOUND "NLopt (C++)" libnlopt-cxx-dev)

find_package(Threads REQUIRED)

# MPI (Open MPI from Debian: libopenmpi-dev, openmpi-bin), optional: `mpirun -np K mrsc simulate`
# shares the trials between K processes (docs/scaling.md). MRSC_MPI defaults to ON when MPI is found,
# so a machine without it still builds everything (--shard and `mrsc merge` need no MPI).
if(NOT DEFINED MRSC_MPI OR MRSC_MPI)
  find_package(MPI QUIET COMPONENTS CXX)
endif()
option(MRSC_MPI "mpirun -np K mrsc simulate/crosscheck (needs MPI: Debian libopenmpi-dev openmpi-bin)" ${MPI_CXX_FOUND})
if(MRSC_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR
    "mrsc: MRSC_MPI is ON but no MPI for C++ was found. Install the Debian packages 'libopenmpi-dev openmpi-bin' "
    "(apt-get install libopenmpi-dev openmpi-bin), or configure with -DMRSC_MPI=OFF.")
endif()
if(MRSC_MPI)
  message(STATUS "mrsc: MPI ${MPI_CXX_VERSION} found: mpirun -np K mrsc simulate is on")
else()
  message(STATUS "mrsc: building without MPI (MRSC_MPI=OFF); --shard and mrsc merge still work")
endif()

if(MRSC_BUILD_TESTS)
  find_package(Catch2 2.13 QUIET)
  mrsc_require(Catch2_FOUND "Catch2 v2" catch2)
endif()

if(MRSC_BUILD_BENCH)
  find_package(benchmark 1.5 QUIET)
  mrsc_require(benchmark_FOUND "Google Benchmark" libbenchmark-dev)
endif()
