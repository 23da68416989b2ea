// Periodic faces through the ghost layer.
//
// The slots of a ghost cell g that interior cells touch in a step are those
// s with g - c_s interior (AA: a cell reads the locations it writes, so the
// read and write sets are the same). Before an odd step (after the even
// kernel) the halo pass fills those slots from g's periodic image; after the
// odd kernel it moves what interior cells wrote into g back to the image.
// The list of (ghost, image, slot) triples is built once, so the passes cost
// O(surface) and the kernel never wraps an index.
#pragma once

#include <cstdint>
#include <vector>

#include "lbm/padded_grid.h"

namespace lbm::detail {

struct HaloSlot {
  std::int64_t ghost;
  std::int64_t image;
  std::int32_t slot;
};

// Image of a ghost cell through periodic faces; false when the ghost lies
// beyond a non-periodic face (it is a wall cell then).
inline bool periodic_image(const PaddedGrid& g, const Faces& faces, int x, int y, int z, int& ix,
                           int& iy, int& iz) {
  const int n[3] = {g.nx, g.ny, g.nz};
  int c[3] = {x, y, z};
  for (int a = 0; a < 3; ++a) {
    if (c[a] >= 0 && c[a] < n[a]) continue;
    if (faces[2 * a + (c[a] < 0 ? 0 : 1)].kind != FaceBoundary::Periodic) return false;
    c[a] = (c[a] + n[a]) % n[a];
  }
  ix = c[0];
  iy = c[1];
  iz = c[2];
  return true;
}

template <class L>
std::vector<HaloSlot> build_halo_slots(const PaddedGrid& g, const Faces& faces) {
  std::vector<HaloSlot> slots;
  const int zlo = -g.pz, zhi = g.nz + g.pz;
  for (int z = zlo; z < zhi; ++z)
    for (int y = -1; y <= g.ny; ++y)
      for (int x = -1; x <= g.nx; ++x) {
        if (g.interior(x, y, z)) continue;
        int ix, iy, iz;
        if (!periodic_image(g, faces, x, y, z, ix, iy, iz)) continue;
        for (int s = 1; s < L::Q; ++s) {
          // the interior cell that reaches this ghost along c_s
          if (!g.interior(x - L::c[s][0], y - L::c[s][1], z - L::c[s][2])) continue;
          slots.push_back({g.index(x, y, z), g.index(ix, iy, iz), s});
        }
      }
  return slots;
}

template <class R>
void halo_fill_ghosts(R* pops, std::int64_t stride, const std::vector<HaloSlot>& slots) {
  for (const HaloSlot& h : slots) pops[h.slot * stride + h.ghost] = pops[h.slot * stride + h.image];
}

template <class R>
void halo_return_to_images(R* pops, std::int64_t stride, const std::vector<HaloSlot>& slots) {
  for (const HaloSlot& h : slots) pops[h.slot * stride + h.image] = pops[h.slot * stride + h.ghost];
}

}  // namespace lbm::detail
