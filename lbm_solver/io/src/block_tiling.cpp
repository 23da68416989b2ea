#include "block_tiling.h"

#include <sstream>
#include <stdexcept>
#include <vector>

namespace lbm::io {
namespace {

std::string describe(int rank, const int* b) {
  std::ostringstream s;
  s << "rank " << rank << " block offset (" << b[0] << ", " << b[1] << ", " << b[2] << ") size ("
    << b[3] << ", " << b[4] << ", " << b[5] << ")";
  return s.str();
}

bool overlap(const int* a, const int* b) {
  for (int d = 0; d < 3; ++d)
    if (a[d] >= b[d] + b[3 + d] || b[d] >= a[d] + a[3 + d]) return false;
  return true;
}

}  // namespace

void check_blocks_tile(MPI_Comm comm, const std::array<int, 3>& n, const LatticeBlock& block) {
  int ranks = 0;
  MPI_Comm_size(comm, &ranks);
  const int mine[6] = {block.offset[0], block.offset[1], block.offset[2],
                       block.size[0],   block.size[1],   block.size[2]};
  std::vector<int> all(6 * std::size_t(ranks));
  MPI_Allgather(mine, 6, MPI_INT, all.data(), 6, MPI_INT, comm);

  // Every rank runs the same checks on the same data, so all throw alike.
  long long cells = 0;
  for (int r = 0; r < ranks; ++r) {
    const int* b = &all[6 * std::size_t(r)];
    for (int d = 0; d < 3; ++d)
      if (b[3 + d] < 0 || b[d] < 0 || b[d] + b[3 + d] > n[d])
        throw std::invalid_argument("lbm::FieldWriter: " + describe(r, b) +
                                    " lies outside the lattice " + std::to_string(n[0]) + " x " +
                                    std::to_string(n[1]) + " x " + std::to_string(n[2]));
    cells += (long long)b[3] * b[4] * b[5];
    for (int s = 0; s < r; ++s) {
      const int* o = &all[6 * std::size_t(s)];
      if (b[3] * b[4] * b[5] > 0 && o[3] * o[4] * o[5] > 0 && overlap(b, o))
        throw std::invalid_argument("lbm::FieldWriter: " + describe(r, b) + " overlaps " +
                                    describe(s, o));
    }
  }
  const long long total = (long long)n[0] * n[1] * n[2];
  if (cells != total)
    throw std::invalid_argument("lbm::FieldWriter: the ranks' blocks cover " + std::to_string(cells) +
                                " of the lattice's " + std::to_string(total) + " cells");
}

}  // namespace lbm::io
