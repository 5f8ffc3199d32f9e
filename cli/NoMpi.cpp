// cli/Mpi.hpp without MPI (MRSC_MPI off): every process is a job of one, so the collectives are the
// identity.
#include "Mpi.hpp"

namespace mrsc::cli::mpi {

bool built_with_mpi() { return false; }
void init(int&, char**&) {}
void finalize() {}
int rank() { return 0; }
int size() { return 1; }
void allreduce(std::vector<std::uint64_t>&, Op) {}
void broadcast(std::string&, int) {}
std::vector<std::string> gather(const std::string& text, int) { return {text}; }
bool waiting() { return false; }

}  // namespace mrsc::cli::mpi
