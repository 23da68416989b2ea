// Index arithmetic of the padded grid (public: the particle coupling walks
// cells with it): the interior cells plus one ghost
// layer on every face that the lattice's velocities reach (no z layer in 2D).
// A population moving along c_i from cell n lands in cell n + offset(i).
#pragma once

#include <array>
#include <cstdint>

namespace lbm {

struct PaddedGrid {
  int nx = 0, ny = 0, nz = 0;  // interior size
  int pz = 0;                  // ghost layers in z: 1 in 3D, 0 in 2D
  std::int64_t sx = 0, sy = 0, sz = 0;  // padded extents
  std::int64_t cells = 0;      // padded cell count
  std::int64_t stride = 0;     // distance between direction slots (>= cells, aligned)

  PaddedGrid() = default;
  PaddedGrid(int nx_, int ny_, int nz_, int dim) : nx(nx_), ny(ny_), nz(nz_), pz(dim == 3 ? 1 : 0) {
    sx = nx + 2;
    sy = ny + 2;
    sz = nz + 2 * pz;
    cells = sx * sy * sz;
    stride = (cells + 15) / 16 * 16;  // keeps every slot 64-byte aligned
  }

  // Index of cell (x, y, z); ghost coordinates -1 and n are allowed.
  std::int64_t index(int x, int y, int z) const {
    return std::int64_t(x + 1) + sx * (std::int64_t(y + 1) + sy * std::int64_t(z + pz));
  }
  std::int64_t offset(const std::array<int, 3>& c) const { return c[0] + sx * (c[1] + sy * c[2]); }

  void coords(std::int64_t n, int& x, int& y, int& z) const {
    x = int(n % sx) - 1;
    y = int((n / sx) % sy) - 1;
    z = int(n / (sx * sy)) - pz;
  }
  bool interior(int x, int y, int z) const {
    return x >= 0 && x < nx && y >= 0 && y < ny && z >= 0 && z < nz;
  }
  bool interior(std::int64_t n) const {
    int x, y, z;
    coords(n, x, y, z);
    return interior(x, y, z);
  }
};

}  // namespace lbm
