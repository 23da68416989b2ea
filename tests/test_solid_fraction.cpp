// The solid fraction of a cell (solid_fraction.h) against independent
// references. 2D: the fractions of all cells sum to the disk's area pi r^2,
// to round-off (the per-cell area is exact), for random centres and r = 2.5,
// 5, 8; and a small disk inside one cell covers pi r^2 of it.
// 3D: the fractions sum to 4/3 pi r^3 within 1e-6 relative, and each cell
// agrees with a fine reference (the midpoint rule over 2000 slabs of the
// exact section area, error below 1e-6 for these cells) within 1e-4. Both
// tolerances sit ten times above the error the default rule reaches
// (measured 2.8e-6 per cell, 4e-7 of the volume at r = 2.5) and well below
// what a wrong rule gives (the midpoint rule with 16 slabs: 1.3e-2 per cell).
// Empty and full cells far from the surface are 0 and 1 exactly.
#include <cmath>
#include <random>

#include "check.h"
#include "lbm/solid_fraction.h"

using namespace lbdem_test;

namespace {

// Exact area of the disk of radius^2 r2 in the unit square centred at (cx,
// cy), by the midpoint rule over `n` columns of exact chords: a reference
// written independently of the library's corner formula.
double area_by_chords(double cx, double cy, double r2, int n) {
  double a = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = cx - 0.5 + (i + 0.5) / n;
    const double h2 = r2 - x * x;
    if (h2 <= 0.0) continue;
    const double h = std::sqrt(h2);
    a += std::max(0.0, std::min(cy + h, 0.5) - std::max(cy - h, -0.5));
  }
  return a / n;
}

double reference_3d(const std::array<double, 3>& d, double r) {
  const int slabs = 2000;
  double v = 0.0;
  for (int k = 0; k < slabs; ++k) {
    const double z = d[2] - 0.5 + (k + 0.5) / slabs;
    const double rz2 = r * r - z * z;
    if (rz2 > 0.0) v += area_by_chords(d[0], d[1], rz2, 400);
  }
  return v / slabs;
}

}  // namespace

int main() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> shift(-0.5, 0.5);
  for (double r : {2.5, 5.0, 8.0}) {
    double worst2 = 0.0, worst3 = 0.0;
    for (int trial = 0; trial < 4; ++trial) {
      const std::array<double, 3> c{shift(rng), shift(rng), shift(rng)};
      const int R = int(r) + 2;
      double area = 0.0, volume = 0.0;
      for (int y = -R; y <= R; ++y)
        for (int x = -R; x <= R; ++x) {
          area += lbm::cell_solid_fraction(2, {x - c[0], y - c[1], 0.0}, r);
          for (int z = -R; z <= R; ++z) volume += lbm::cell_solid_fraction(3, {x - c[0], y - c[1], z - c[2]}, r);
        }
      worst2 = std::max(worst2, std::fabs(area / (M_PI * r * r) - 1.0));
      worst3 = std::max(worst3, std::fabs(volume / (4.0 / 3.0 * M_PI * r * r * r) - 1.0));
    }
    check_below("2D: sum of fractions / pi r^2 - 1, r = " + std::to_string(r), worst2, 1e-13);
    check_below("3D: sum of fractions / (4/3 pi r^3) - 1, r = " + std::to_string(r), worst3, 1e-6);
  }
  // Per cell in 3D, cells cut by the surface, against the fine reference.
  const double r = 4.0;
  double worst = 0.0;
  int cut = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const std::array<double, 3> d{3.0 + 2.0 * shift(rng), 1.5 * shift(rng) + 1.0, 2.0 * shift(rng)};
    const double e = lbm::cell_solid_fraction(3, d, r);
    if (e <= 0.0 || e >= 1.0) continue;
    ++cut;
    worst = std::max(worst, std::fabs(e - reference_3d(d, r)));
  }
  std::printf("%d of 100 sampled cells are cut by the surface\n", cut);
  check_true("3D: more than 30 cut cells sampled", cut > 30);
  check_below("3D: |eps - fine reference| over cut cells, r = 4", worst, 1e-4);
  check_near("2D: a disk of r = 0.3 inside its cell", lbm::cell_solid_fraction(2, {0.1, -0.05, 0.0}, 0.3),
             M_PI * 0.09, 1e-14);
  check_near("3D: a sphere of r = 0.3 inside its cell", lbm::cell_solid_fraction(3, {0.1, -0.05, 0.15}, 0.3),
             4.0 / 3.0 * M_PI * 0.027, 1e-6);
  // The 2D box with shared corners gives the per-cell numbers.
  double worst_shared = 0.0;
  lbm::DiskCellFractions box;
  for (int trial = 0; trial < 20; ++trial) {
    const double cx = 10.0 + shift(rng), cy = 7.0 + shift(rng), rr = 2.0 + 3.0 * (0.5 + shift(rng));
    const int x0 = int(std::floor(cx - rr)), y0 = int(std::floor(cy - rr));
    const int nx = int(std::floor(cx + rr)) - x0 + 1, ny = int(std::floor(cy + rr)) - y0 + 1;
    box.reset(cx, cy, rr, x0, y0, nx, ny);
    for (int y = y0; y < y0 + ny; ++y)
      for (int x = x0; x < x0 + nx; ++x)
        worst_shared = std::max(worst_shared, std::fabs(box.fraction(x, y) -
                                                        lbm::cell_solid_fraction(2, {x + 0.5 - cx, y + 0.5 - cy, 0.0}, rr)));
  }
  check_below("2D: the box's shared corners against cell by cell", worst_shared, 1e-15);
  check_near("far cell is empty", lbm::cell_solid_fraction(3, {6.0, 0.0, 0.0}, 5.0), 0.0, 0.0);
  check_near("deep cell is full", lbm::cell_solid_fraction(3, {3.0, 0.0, 0.0}, 5.0), 1.0, 0.0);
  std::printf("%d passed, %d failed\n", passes(), failures());
  return failures() == 0 ? 0 : 1;
}
