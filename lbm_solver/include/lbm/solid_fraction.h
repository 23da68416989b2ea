// The fraction of a lattice cell that a disk (2D) or a sphere (3D) covers,
// for the partially saturated coupling (psm_coupling.h).
//
// The cell is the unit square or cube around its centre; `d` is the cell
// centre minus the particle centre (lattice units). Cells farther than
// sqrt(D)/2 from the surface are empty or full without arithmetic. In 2D the
// area is exact (the disk within a square is four signed corner areas, each
// a rectangle and a circular segment). In 3D it is the integral over z of
// the exact area of the sphere's section within the square, by
// Gauss-Legendre quadrature on the pieces between the heights where that
// area is not smooth (where the section's circle touches an edge line or a
// corner of the square). tests/test_solid_fraction.cpp measures the error
// per cell against a fine reference, and the sum over cells against the
// exact volume.
#pragma once

#include <array>

namespace lbm {

inline constexpr int kSolidFractionGaussPoints = 4;

// The fraction of a cell the surface cuts (out of line: the quadrature).
double cut_cell_solid_fraction(int dim, const std::array<double, 3>& d, double radius, int gauss_points);

// Inline, so that the mapping's loop over a particle's box decides the
// many empty and full cells without a call.
inline double cell_solid_fraction(int dim, const std::array<double, 3>& d, double radius,
                                  int gauss_points = 0) {  // 3D, 2 to 6; 0: kSolidFractionGaussPoints
  const double dist2 = d[0] * d[0] + d[1] * d[1] + (dim == 3 ? d[2] * d[2] : 0.0);
  const double half_diagonal = dim == 3 ? 0.8660254037844386 : 0.7071067811865476;
  const double outer = radius + half_diagonal, inner = radius - half_diagonal;
  if (dist2 >= outer * outer) return 0.0;
  if (inner > 0.0 && dist2 <= inner * inner) return 1.0;
  return cut_cell_solid_fraction(dim, d, radius, gauss_points);
}

}  // namespace lbm
