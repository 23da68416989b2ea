// What the checkpoint writer and reader agree on: the names in the file
// (lbm_solver/io/README.md, "Checkpoints"), the lattice's communicator and block, and the
// order of a block's cells (x fastest, as in the global arrays).
#pragma once

#include <mpi.h>

#include <array>

#include "hdf5_blocks.h"
#include "lbm/lattice.h"

namespace lbm::io {

inline constexpr const char* checkpoint_format = "lbm_solver checkpoint";
inline constexpr int checkpoint_version = 2;  // 2: a checksum on every dataset (1: none)
inline constexpr const char* populations_dataset = "populations";  // f_i - w_i, (nz, ny, nx, Q)
inline constexpr const char* flag_dataset = "flag";                // CellFlag, (nz, ny, nx)
inline constexpr const char* wall_velocity_dataset = "wall_velocity";  // (nz, ny, nx, 3), if any MovingWall
inline constexpr const char* cover_tag_dataset = "cover_tag";      // int64 tag or -1, (nz, ny, nx)
inline constexpr const char* counters_group = "counters";          // the caller's int64 attributes

// A lattice without decomposition is the whole grid, alone.
inline MPI_Comm lattice_comm(const Lattice& lattice) {
  const Decomposition& d = lattice.config().decomposition;
  return d.active() ? d.comm : MPI_COMM_SELF;
}

inline BlockShape lattice_block(const Lattice& lattice, int components) {
  const Config& c = lattice.config();
  const Decomposition& d = c.decomposition;
  BlockShape s;
  s.lattice_size = {c.nx, c.ny, c.nz};
  for (int a = 0; a < 3; ++a)
    if (d.global[std::size_t(a)] > 0) s.lattice_size[std::size_t(a)] = d.global[std::size_t(a)];
  s.block.offset = d.offset;
  s.block.size = {c.nx, c.ny, c.nz};
  s.components = components;
  return s;
}

// f(x, y, z, n) for every cell of the block, n = x + nx * (y + ny * z).
template <class F>
void for_each_block_cell(const Lattice& lattice, F&& f) {
  const Config& c = lattice.config();
  std::size_t n = 0;
  for (int z = 0; z < c.nz; ++z)
    for (int y = 0; y < c.ny; ++y)
      for (int x = 0; x < c.nx; ++x, ++n) f(x, y, z, n);
}

}  // namespace lbm::io
