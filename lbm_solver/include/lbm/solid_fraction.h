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
#include <cmath>
#include <limits>
#include <vector>

namespace lbm {

inline constexpr int kSolidFractionGaussPoints = 4;

// The fraction of a cell the surface cuts (out of line: the quadrature).
double cut_cell_solid_fraction(int dim, const std::array<double, 3>& d, double radius, int gauss_points);

// 0 or 1 for a cell farther than sqrt(D)/2 from the surface (its centre at
// squared distance dist2 from the particle's), -1 for a cut cell. Inline,
// so that the mapping's loop over a particle's box decides the many empty
// and full cells without a call.
inline double trivial_solid_fraction(int dim, double dist2, double radius) {
  const double half_diagonal = dim == 3 ? 0.8660254037844386 : 0.7071067811865476;
  const double outer = radius + half_diagonal, inner = radius - half_diagonal;
  if (dist2 >= outer * outer) return 0.0;
  if (inner > 0.0 && dist2 <= inner * inner) return 1.0;
  return -1.0;
}

inline double cell_solid_fraction(int dim, const std::array<double, 3>& d, double radius,
                                  int gauss_points = 0) {  // 3D, 2 to 6; 0: kSolidFractionGaussPoints
  const double trivial = trivial_solid_fraction(dim, d[0] * d[0] + d[1] * d[1] + (dim == 3 ? d[2] * d[2] : 0.0), radius);
  return trivial >= 0.0 ? trivial : cut_cell_solid_fraction(dim, d, radius, gauss_points);
}

// The area of the disk x^2 + y^2 <= r2 within [0, X] x [0, Y], signed (odd
// in X and in Y): a cell is four of these at its corners.
double disk_corner_area(double X, double Y, double r2);

// The fractions of the cells of one disk's box, each grid node's corner
// area computed once and shared by the cells around it (a cut cell's
// corners are mostly another cut cell's as well): the same numbers as
// cell_solid_fraction in 2D, with about half the corner areas.
class DiskCellFractions {
 public:
  // The box of cells [x0, x0 + nx) x [y0, y0 + ny), cell centres at i + 1/2.
  void reset(double cx, double cy, double radius, int x0, int y0, int nx, int ny) {
    cx_ = cx;
    cy_ = cy;
    r_ = radius;
    x0_ = x0;
    y0_ = y0;
    nodes_x_ = nx + 1;
    node_.assign(std::size_t(nodes_x_) * std::size_t(ny + 1), std::numeric_limits<double>::quiet_NaN());
  }
  double fraction(int x, int y) {
    const double dx = x + 0.5 - cx_, dy = y + 0.5 - cy_;
    const double trivial = trivial_solid_fraction(2, dx * dx + dy * dy, r_);
    if (trivial >= 0.0) return trivial;
    const int i = x - x0_, j = y - y0_;
    const double a = corner(i + 1, j + 1) - corner(i, j + 1) - corner(i + 1, j) + corner(i, j);
    return a < 0.0 ? 0.0 : (a > 1.0 ? 1.0 : a);
  }

 private:
  double corner(int i, int j) {
    double& v = node_[std::size_t(i) + std::size_t(nodes_x_) * std::size_t(j)];
    if (std::isnan(v)) v = disk_corner_area(x0_ + i - cx_, y0_ + j - cy_, r_ * r_);
    return v;
  }
  double cx_ = 0.0, cy_ = 0.0, r_ = 0.0;
  int x0_ = 0, y0_ = 0, nodes_x_ = 0;
  std::vector<double> node_;
};

}  // namespace lbm
