// Particle-particle lubrication (an option the reference paper leaves out):
// the same correction as at a wall (lbm/lubrication.h) with the reduced
// radius a* = r_i r_j / (r_i + r_j) and the relative normal velocity,
//   F_i = -K(a*, h) ((v_i - v_j) . n) n = -F_j,   n = (x_i - x_j) / |x_i - x_j|,
// h = |x_i - x_j| - r_i - r_j, with K capped at m* / dt (m* the reduced
// mass) for the same stability reason as at walls (wall_lubrication.h).
// Pure C++ (SI units).
#pragma once

#include <array>

#include "lbm/lubrication.h"

namespace lbdem {

std::array<double, 3> pair_lubrication_force(const lbm::LubricationLaw& law, double mu, const double xi[3],
                                             const double vi[3], double ri, double mi, const double xj[3],
                                             const double vj[3], double rj, double mj, double dt,
                                             int dimension);

}  // namespace lbdem
