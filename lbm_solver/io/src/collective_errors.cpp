#include "collective_errors.h"

#include <exception>
#include <stdexcept>
#include <string>

namespace lbm::io {
namespace {

std::string message_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& e) {
    return e.what()[0] ? e.what() : "unknown error";
  }
  return {};
}

// Rank `from` sends its message to all; every rank throws it.
[[noreturn]] void throw_from(MPI_Comm comm, int from, std::string message) {
  int length = int(message.size());
  MPI_Bcast(&length, 1, MPI_INT, from, comm);
  message.resize(std::size_t(length));
  MPI_Bcast(&message[0], length, MPI_CHAR, from, comm);
  throw std::runtime_error(message);
}

}  // namespace

void run_on_all(MPI_Comm comm, const std::function<void()>& check) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const std::string error = message_of(check);
  int first_failing = error.empty() ? ranks : rank;
  MPI_Allreduce(MPI_IN_PLACE, &first_failing, 1, MPI_INT, MPI_MIN, comm);
  if (first_failing < ranks) throw_from(comm, first_failing, error);
}

void run_on_root(MPI_Comm comm, const std::function<void()>& action) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const std::string error = rank == 0 ? message_of(action) : std::string();
  int failed = error.empty() ? 0 : 1;
  MPI_Bcast(&failed, 1, MPI_INT, 0, comm);
  if (failed) throw_from(comm, 0, error);
}

}  // namespace lbm::io
