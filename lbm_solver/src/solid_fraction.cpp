// cell_solid_fraction (solid_fraction.h).
#include "lbm/solid_fraction.h"

#include <algorithm>
#include <cmath>

namespace lbm {

namespace {

// Area of the disk x^2 + y^2 <= r2 within [0, X] x [0, Y], X, Y >= 0.
double quadrant_area(double X, double Y, double r2) {
  const double r = std::sqrt(r2);
  X = std::min(X, r);
  Y = std::min(Y, r);
  if (X * X + Y * Y <= r2) return X * Y;
  // Below the chord y = Y up to where the circle meets it, then under the arc.
  const double xa = std::sqrt(std::max(0.0, r2 - Y * Y));
  auto under_arc = [&](double x) {  // integral of sqrt(r2 - t^2) from 0 to x
    return 0.5 * (x * std::sqrt(std::max(0.0, r2 - x * x)) + r2 * std::asin(std::min(1.0, x / r)));
  };
  return xa * Y + under_arc(X) - under_arc(xa);
}

// The same, signed: odd in X and in Y, so that a rectangle is four corners.
double corner_area(double X, double Y, double r2) {
  const double s = (X < 0.0) == (Y < 0.0) ? 1.0 : -1.0;
  return s * quadrant_area(std::fabs(X), std::fabs(Y), r2);
}

// Exact area of the disk x^2 + y^2 <= r2 within the unit square centred at (cx, cy).
double square_area(double cx, double cy, double r2) {
  const double x0 = cx - 0.5, x1 = cx + 0.5, y0 = cy - 0.5, y1 = cy + 0.5;
  return corner_area(x1, y1, r2) - corner_area(x0, y1, r2) - corner_area(x1, y0, r2) + corner_area(x0, y0, r2);
}

struct GaussRule {
  int n;
  double x[6], w[6];
};

// Gauss-Legendre nodes and weights on [-1, 1], 2 to 6 points.
const GaussRule& gauss_rule(int points) {
  static const GaussRule rules[5] = {
      {2, {-0.5773502691896257, 0.5773502691896257}, {1.0, 1.0}},
      {3, {-0.7745966692414834, 0.0, 0.7745966692414834}, {0.5555555555555556, 0.8888888888888888, 0.5555555555555556}},
      {4, {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526},
       {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538}},
      {5, {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640},
       {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891}},
      {6, {-0.9324695142031521, -0.6612093864662645, -0.2386191860831969, 0.2386191860831969, 0.6612093864662645,
           0.9324695142031521},
       {0.1713244923791704, 0.3607615730481386, 0.4679139345726910, 0.4679139345726910, 0.3607615730481386,
        0.1713244923791704}},
  };
  return rules[std::clamp(points, 2, 6) - 2];
}

}  // namespace

double disk_corner_area(double X, double Y, double r2) { return corner_area(X, Y, r2); }

double cut_cell_solid_fraction(int dim, const std::array<double, 3>& d, double radius, int gauss_points) {
  const double r2 = radius * radius;
  if (dim == 2) return std::clamp(square_area(d[0], d[1], r2), 0.0, 1.0);
  // The section's area A(z) is smooth except where the section's circle
  // touches an edge line or a corner of the square (and at the sphere's
  // poles): those heights cut [z0, z1] into pieces, each integrated by
  // Gauss-Legendre with `points` nodes.
  const int points = gauss_points > 0 ? gauss_points : kSolidFractionGaussPoints;
  const double z0 = std::max(d[2] - 0.5, -radius), z1 = std::min(d[2] + 0.5, radius);
  if (!(z1 > z0)) return 0.0;
  double cuts[10];
  int n_cuts = 0;
  cuts[n_cuts++] = z0;
  const double ex[2] = {d[0] - 0.5, d[0] + 0.5}, ey[2] = {d[1] - 0.5, d[1] + 0.5};
  double touch2[8];
  for (int i = 0; i < 2; ++i) {
    touch2[i] = ex[i] * ex[i];
    touch2[2 + i] = ey[i] * ey[i];
    for (int j = 0; j < 2; ++j) touch2[4 + 2 * i + j] = ex[i] * ex[i] + ey[j] * ey[j];
  }
  for (double t2 : touch2) {
    if (!(t2 < r2)) continue;
    const double zt = std::sqrt(r2 - t2);
    // The slab is one unit thick and the sphere is symmetric: at most one
    // of +-zt can matter unless the slab straddles z = 0.
    for (double z : {zt, -zt})
      if (z > z0 && z < z1 && n_cuts < 9) cuts[n_cuts++] = z;
  }
  cuts[n_cuts++] = z1;
  for (int k = 1; k < n_cuts; ++k)  // insertion sort of at most ten heights
    for (int m = k; m > 0 && cuts[m] < cuts[m - 1]; --m) std::swap(cuts[m], cuts[m - 1]);
  const GaussRule& rule = gauss_rule(points);
  double sum = 0.0;
  for (int k = 0; k + 1 < n_cuts; ++k) {
    const double a = cuts[k], b = cuts[k + 1];
    if (!(b > a)) continue;
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (int q = 0; q < rule.n; ++q) {
      const double z = mid + half * rule.x[q];
      const double rz2 = r2 - z * z;
      if (rz2 > 0.0) sum += half * rule.w[q] * square_area(d[0], d[1], rz2);
    }
  }
  return std::clamp(sum, 0.0, 1.0);
}

}  // namespace lbm
