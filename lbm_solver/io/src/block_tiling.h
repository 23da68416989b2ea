// Checks, collectively, that the ranks' blocks tile the global lattice: each
// inside it, no two overlapping, together covering every cell. A gap or an
// overlap would otherwise leave cells unwritten or written twice, silently.
#pragma once

#include <mpi.h>

#include <array>

#include "lbm/field_writer.h"

namespace lbm::io {

// Throws std::invalid_argument on every rank, naming the offending rank(s).
void check_blocks_tile(MPI_Comm comm, const std::array<int, 3>& lattice_size,
                       const LatticeBlock& block);

}  // namespace lbm::io
