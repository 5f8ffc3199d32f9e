// cli/Mpi.hpp with MPI (Open MPI on Debian; any MPI-3 library): MPI_COMM_WORLD, collectives called
// from the main thread only (MPI_THREAD_FUNNELED), non-blocking ones polled with short sleeps.
#include "Mpi.hpp"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace mrsc::cli::mpi {
namespace {

bool g_started = false;
int g_rank = 0, g_size = 1;
std::atomic<bool> g_waiting{false};

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

// A blocking collective would busy-poll: on an oversubscribed machine the ranks that finished early
// would take the cores from the ones still running trials. Tests every 200 µs instead.
void wait(MPI_Request& request, const char* what) {
  struct Waiting {
    Waiting() { g_waiting = true; }
    ~Waiting() { g_waiting = false; }
  } waiting;
  int done = 0;
  for (int spins = 0;; ++spins) {
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), what);
    if (done) return;
    if (spins > 50) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

}  // namespace

bool built_with_mpi() { return true; }

void init(int& argc, char**& argv) {
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  g_started = true;
  // Errors come back as codes (check() throws), not as MPI's default abort of the job.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
}

void finalize() {
  if (g_started) MPI_Finalize();
  g_started = false;
}

int rank() { return g_rank; }
bool waiting() { return g_waiting; }
int size() { return g_size; }

void allreduce(std::vector<std::uint64_t>& words, Op op) {
  if (g_size == 1) return;
  MPI_Request request;
  check(MPI_Iallreduce(MPI_IN_PLACE, words.data(), static_cast<int>(words.size()), MPI_UINT64_T,
                       op == Op::Sum ? MPI_SUM : MPI_MIN, MPI_COMM_WORLD, &request),
        "MPI_Iallreduce");
  wait(request, "MPI_Iallreduce");
}

void broadcast(std::string& text, int root) {
  if (g_size == 1) return;
  std::uint64_t length = text.size();
  MPI_Request request;
  check(MPI_Ibcast(&length, 1, MPI_UINT64_T, root, MPI_COMM_WORLD, &request), "MPI_Ibcast");
  wait(request, "MPI_Ibcast");
  text.resize(length);
  if (length == 0) return;
  check(MPI_Ibcast(text.data(), static_cast<int>(length), MPI_CHAR, root, MPI_COMM_WORLD, &request), "MPI_Ibcast");
  wait(request, "MPI_Ibcast");
}

std::vector<std::string> gather(const std::string& text, int root) {
  if (g_size == 1) return {text};
  // The lengths first, then the bytes at the offsets they give (MPI counts are ints: 2 GiB per rank).
  if (text.size() > static_cast<std::size_t>(INT32_MAX)) throw std::runtime_error("MPI: a message above 2 GiB");
  int length = static_cast<int>(text.size());
  std::vector<int> lengths(g_rank == root ? g_size : 0), offsets(lengths.size());
  MPI_Request request;
  check(MPI_Igather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, root, MPI_COMM_WORLD, &request), "MPI_Igather");
  wait(request, "MPI_Igather");
  long long all = 0;
  for (std::size_t r = 0; r < lengths.size(); ++r) {
    offsets[r] = static_cast<int>(all);
    all += lengths[r];
    if (all > INT32_MAX) throw std::runtime_error("MPI: gathered messages above 2 GiB");
  }
  std::string bytes(static_cast<std::size_t>(all), '\0');
  check(MPI_Igatherv(text.data(), length, MPI_CHAR, bytes.data(), lengths.data(), offsets.data(), MPI_CHAR, root, MPI_COMM_WORLD,
                     &request),
        "MPI_Igatherv");
  wait(request, "MPI_Igatherv");
  std::vector<std::string> out;
  for (std::size_t r = 0; r < lengths.size(); ++r) out.push_back(bytes.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lengths[r])));
  return out;
}

}  // namespace mrsc::cli::mpi
