// Particle-wall lubrication (Liu & Wu Eq. 21-22) for the lattice's walls.
//
// The walls are the box faces that fix lb/mbb turned into half-way
// bounce-back walls. For a particle of radius r at distance d from a wall
// (normal n pointing into the fluid) the gap is h = d - r; below the cut-off
// the unresolved part of the squeeze-flow force is added,
//   F = -K(h) (v . n) n,
// with K from lbm::lubrication_coefficient (sphere law in 3D, cylinder law
// for a 2D disk of one cell's depth). Only the normal component of the
// relative velocity enters: the squeeze force is normal to the surfaces, and
// the tangential lubrication terms grow only like log(1/h).
// The force is a stiff damper (K grows like 1/h): the fix integrates it
// implicitly (implicit_lubrication.h) from the per-axis coefficients.
// Pure C++ (SI units throughout), so it is tested without LIGGGHTS.
#pragma once

#include <algorithm>
#include <array>
#include <vector>

#include "lbm/lattice.h"
#include "lbm/lubrication.h"

namespace lbdem {

struct WallPlane {
  int axis;       // 0, 1, 2
  double offset;  // wall position along the axis [m]
  double normal;  // +1: the fluid is above the wall (lower face), -1: below
};

// Wall planes of the lattice: each non-periodic face of the box.
std::vector<WallPlane> lattice_wall_planes(const lbm::Faces& faces, const std::array<double, 3>& box_lo,
                                           const std::array<double, 3>& box_hi, int dimension);

// The smallest gap between the particle's surface and a wall [m].
inline double nearest_wall_gap(const std::vector<WallPlane>& walls, const double x[3], double radius) {
  double gap = 1e300;
  for (const WallPlane& w : walls) gap = std::min(gap, (x[w.axis] - w.offset) * w.normal - radius);
  return gap;
}

// Per axis, the summed coefficient K [kg/s] of the walls across it at the
// particle's gaps (zero above the cut-off).
std::array<double, 3> wall_lubrication_coefficients(const std::vector<WallPlane>& walls,
                                                    const lbm::LubricationLaw& law, double mu,
                                                    const double x[3], double radius);

// The law itself, F = -K (v . n) n summed over the walls [N], for a given
// velocity (the fix integrates it implicitly instead).
std::array<double, 3> wall_lubrication_force(const std::vector<WallPlane>& walls,
                                             const lbm::LubricationLaw& law, double mu,
                                             const double x[3], const double v[3], double radius);

}  // namespace lbdem
