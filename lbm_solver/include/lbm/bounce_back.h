// Ladd's (1994) moving-wall term of half-way bounce-back: a population
// f_i^* that hits a surface moving at u_b comes back as
//   f_opp(i) = f_i^* - 2 w_i rho_0 (c_i . u_b) / c_s^2,   rho_0 = 1.
// (The reference paper's Eq. 10-11 drop the 1/c_s^2.) One formula for the
// lattice's walls, the moving-body links and the coupling's force.
#pragma once

#include <array>

#include "lbm/descriptors.h"

namespace lbm {

inline double moving_wall_term(const std::array<int, 3>& c, double w, const double u_b[3]) {
  return -2.0 * w * (c[0] * u_b[0] + c[1] * u_b[1] + c[2] * u_b[2]) / cs2;
}

}  // namespace lbm
