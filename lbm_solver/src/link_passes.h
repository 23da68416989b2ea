// Half-way bounce-back on links between fluid cells and solid cells (Eq. 8),
// with the moving-surface term of Ladd (1994):
//   f_opp(i)(x, t+1) = f_i^*(x, t) - 2 w_i rho_0 (c_i . u_b) / c_s^2.
// A link (x, i) joins fluid cell x to solid cell x + c_i.
//
// With the AA pattern the solid cell's slots serve as the mailbox:
//   after an even kernel, f_i^*(x) sits in slot opp(i) of x, and the next odd
//   kernel reads the population returning to x from slot i of x + c_i;
//   after an odd kernel, f_i^*(x) sits in slot i of x + c_i, and the next
//   even kernel reads the returning population from slot opp(i) of x.
// The pass moves f_i^* from where the kernel left it to where the next kernel
// looks, adds the wall term, and reports f_i^* (for the momentum exchange).
#pragma once

#include <cstdint>
#include <vector>

#include "lbm/bounce_back.h"
#include "lbm/descriptors.h"

namespace lbm::detail {

struct StaticLink {
  std::int64_t cell;
  std::int32_t dir;
  double correction;  // -2 w_i (c_i . u_w) / c_s^2 (zero for a resting wall)
};

// Moves one link's outgoing population; returns it (shifted, g = f - w).
template <class L, class R, bool AfterOdd>
inline R bounce_link(R* pops, std::int64_t stride, const std::int64_t* offset, std::int64_t cell,
                     int dir, double correction) {
  const int o = opposite(dir);
  if constexpr (AfterOdd) {
    const R out = pops[dir * stride + cell + offset[dir]];
    pops[o * stride + cell] = out + R(correction);
    return out;
  } else {
    const R out = pops[o * stride + cell];
    pops[dir * stride + cell + offset[dir]] = out + R(correction);
    return out;
  }
}

template <class L>
inline double moving_surface_correction(int dir, const double u[3]) {
  return moving_wall_term(L::c[dir], L::w[dir], u);
}

}  // namespace lbm::detail
