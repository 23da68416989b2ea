// Lattice sizes named on the command line: "D2Q9:500x100",
// "D3Q19:256x256x256", or "D3Q19:256" for a cube.
#pragma once

#include <string>

#include "lbm/lattice.h"

namespace bench {

struct LatticeCase {
  std::string label;  // as given
  lbm::Stencil stencil;
  int nx, ny, nz;
  int q() const { return stencil == lbm::Stencil::D2Q9 ? 9 : 19; }
  long cells() const { return long(nx) * ny * nz; }
  // Cells of the padded grid (one ghost layer per face; none in z for 2D).
  double padded_cells() const {
    return double(nx + 2) * (ny + 2) * (stencil == lbm::Stencil::D2Q9 ? 1 : nz + 2);
  }
};

LatticeCase parse_case(const std::string& text);

}  // namespace bench
