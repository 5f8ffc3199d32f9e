// The few MPI operations mrsc uses, behind one small interface: cli/Mpi.cpp implements it with Open
// MPI (MRSC_MPI on), cli/NoMpi.cpp as a job of one process (MRSC_MPI off: no MPI on the machine).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mrsc::cli::mpi {

// True when this binary was built with MPI (the CMake option MRSC_MPI).
bool built_with_mpi();

// Starts MPI (cli/Distributed.cpp calls it only under an MPI launcher). Without MPI: nothing.
void init(int& argc, char**& argv);
// Ends MPI if init() started it (every rank calls it, last).
void finalize();

int rank();  // 0 .. size() - 1
int size();  // 1 without MPI

enum class Op { Sum, Min };
// In place, over every rank: the same number of words on each. Waits without spinning a core (the
// ranks of an oversubscribed machine share it with the ones still computing).
void allreduce(std::vector<std::uint64_t>& words, Op op);
// `text` of rank `root` onto every rank.
void broadcast(std::string& text, int root);
// Every rank's `text` onto rank `root`, in rank order; the other ranks get an empty list.
std::vector<std::string> gather(const std::string& text, int root);

// True while this rank waits in allreduce() or broadcast() for the others (any thread may ask).
bool waiting();

}  // namespace mrsc::cli::mpi
