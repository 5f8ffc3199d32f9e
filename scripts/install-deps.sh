#!/bin/sh
# Installs the Debian packages mrsc builds against, when any is missing (make build/test/demo run this).
# As root it runs apt-get; otherwise it prints the command to run and fails.
# Open MPI (libopenmpi-dev, openmpi-bin) is optional for the build (-DMRSC_MPI=OFF builds without it),
# but installed here so that make test and CI build and test `mpirun -np K mrsc simulate`. Likewise
# graphviz: only `analyze --svg` runs its `dot`, and the tests of that run where it is installed.
# The Python module (python/) needs pybind11-dev and python3-pybind11 (without them it is not built);
# its tests need python3-pytest, the example scripts python3-matplotlib (which brings python3-numpy).
# libginac-dev (GiNaC, with CLN) computes the rational functions of analyze --parametric.
# lld only links faster (CMakeLists.txt); without it the default linker is used.
set -eu

PACKAGES="cmake g++ make ninja-build lld pkg-config libeigen3-dev libsuitesparse-dev libboost-graph-dev catch2 \
libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libgmp-dev libmpfr-dev libnlopt-cxx-dev libbenchmark-dev \
libginac-dev libopenmpi-dev openmpi-bin graphviz python3-dev pybind11-dev python3-pybind11 python3-pytest python3-matplotlib python3-numpy"

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  exit 0
fi

echo "mrsc: missing Debian packages:$missing" >&2
if [ "$(id -u)" -ne 0 ]; then
  echo "mrsc: run as root:  apt-get update && apt-get install -y$missing" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
# shellcheck disable=SC2086
apt-get install -y -q --no-install-recommends $missing
