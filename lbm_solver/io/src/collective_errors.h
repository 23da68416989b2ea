// Errors in collective code: when one rank fails, every rank must throw, or
// the others wait forever in the next collective call. Both helpers end with
// every rank throwing the same message, or none throwing.
#pragma once

#include <mpi.h>

#include <functional>

namespace lbm::io {

// Every rank runs `check`; if any throws, all throw the message of the lowest
// failing rank.
void run_on_all(MPI_Comm comm, const std::function<void()>& check);

// Rank 0 runs `action` (file-system work done once for all); if it throws,
// all throw its message.
void run_on_root(MPI_Comm comm, const std::function<void()>& action);

}  // namespace lbm::io
