// Particle-particle lubrication (an option the reference paper leaves out):
// the same correction as at a wall (lbm/lubrication.h) with the reduced
// radius a* = r_i r_j / (r_i + r_j) and the relative normal velocity,
//   F_i = -K(a*, h) ((v_i - v_j) . n) n = -F_j,   n = (x_i - x_j) / |x_i - x_j|,
// h = |x_i - x_j| - r_i - r_j; the fix integrates it implicitly
// (implicit_lubrication.h).
// Pure C++ (SI units).
#pragma once

#include <array>

#include "implicit_lubrication.h"
#include "lbm/lubrication.h"

namespace lbdem {

// The damper of a pair: K at its gap (zero above the cut-off) and the
// normal from j to i.
Damper pair_lubrication_damper(const lbm::LubricationLaw& law, double mu, const double xi[3], double ri,
                               const double xj[3], double rj, int dimension);

// The law itself, F_i for given velocities [N].
std::array<double, 3> pair_lubrication_force(const lbm::LubricationLaw& law, double mu, const double xi[3],
                                             const double vi[3], double ri, const double xj[3],
                                             const double vj[3], double rj, int dimension);

}  // namespace lbdem
