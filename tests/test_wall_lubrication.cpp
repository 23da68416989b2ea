// Particle-wall lubrication (Eq. 21-22): a particle approaching a wall at
// constant speed gets the analytic correction below the cut-off and nothing
// above it.
//   sphere:   F = 6 pi mu r^2 v (1/h - 1/h_c)                  (Eq. 21)
//   cylinder: F = 3 sqrt(2) pi mu L r^1.5 v (h^-1.5 - h_c^-1.5)
// (the squeeze-film force of a cylinder of length L near a plane), both
// opposing the normal motion; gaps below h_min count as h_min; tangential
// motion gets nothing; each wall of a channel acts on its own gap.
#include <cmath>

#include "check.h"
#include "pair_lubrication.h"
#include "wall_lubrication.h"

using namespace lbdem_test;

int main() {
  const double dx = 4e-5, mu = 1e-3, r = 3 * dx, v = 2e-3;
  const lbm::Faces faces = lbm::channel_y();
  const std::vector<lbdem::WallPlane> walls =
      lbdem::lattice_wall_planes(faces, {0, 0, 0}, {20 * dx, 20 * dx, 0}, 2);
  check_true("a y channel has two wall planes", walls.size() == 2);
  for (auto geometry : {lbm::LubricationGeometry::Sphere, lbm::LubricationGeometry::Cylinder}) {
    lbm::LubricationLaw law;
    law.geometry = geometry;
    law.cutoff = dx;
    law.min_gap = 0.01 * dx;
    law.length = dx;
    const bool sphere = geometry == lbm::LubricationGeometry::Sphere;
    const std::string n = sphere ? "sphere" : "cylinder";
    auto analytic = [&](double h) {
      h = std::max(h, law.min_gap);
      return sphere ? 6 * M_PI * mu * r * r * v * (1 / h - 1 / law.cutoff)
                    : 3 * std::sqrt(2.0) * M_PI * mu * law.length * std::pow(r, 1.5) * v *
                          (std::pow(h, -1.5) - std::pow(law.cutoff, -1.5));
    };
    for (double h_over_dx : {0.005, 0.05, 0.3, 0.7, 0.99}) {
      const double h = h_over_dx * dx;
      const double x[3] = {5 * dx, r + h, 0};       // above the lower wall
      const double vel[3] = {0.0, -v, 0.0};         // approaching it
      const auto F = lbdem::wall_lubrication_force(walls, law, mu, x, vel, r);
      const double expected = analytic(h);
      check_near(n + " F_y at h = " + std::to_string(h_over_dx) + " dx (relative)", F[1] / expected, 1.0, 1e-12);
      check_true(n + " pushes away from the approached wall", F[1] > 0);
      const double vt[3] = {v, 0, 0};                // sliding along it
      check_near(n + " tangential motion: no force",
                 lbdem::wall_lubrication_force(walls, law, mu, x, vt, r)[0], 0.0, 0.0);
    }
    for (double h_over_dx : {1.001, 1.5, 3.0}) {
      const double x[3] = {5 * dx, r + h_over_dx * dx, 0};
      const double vel[3] = {0.0, -v, 0.0};
      check_near(n + " no force at h = " + std::to_string(h_over_dx) + " dx",
                 lbdem::wall_lubrication_force(walls, law, mu, x, vel, r)[1], 0.0, 0.0);
    }
    {  // the upper wall, receding: the force pulls back (a damper both ways)
      const double h = 0.2 * dx;
      const double x[3] = {5 * dx, 20 * dx - r - h, 0};
      const double vel[3] = {0.0, -v, 0.0};
      const auto F = lbdem::wall_lubrication_force(walls, law, mu, x, vel, r);
      check_near(n + " upper wall, receding: F_y / analytic", F[1] / analytic(h), 1.0, 1e-12);
    }
  }
  {  // pairs: reduced radius a* = r1 r2 / (r1 + r2), relative normal velocity, action = reaction
    lbm::LubricationLaw law;
    law.cutoff = dx;
    law.min_gap = 0.01 * dx;
    const double r2 = 2 * r, h = 0.3 * dx;
    const double xi[3] = {0, 0, 0}, xj[3] = {r + r2 + h, 0, 0};
    const double vi[3] = {v, 0.5 * v, 0}, vj[3] = {-v, 0, 0};  // closing at 2 v; tangential part ignored
    const auto F = lbdem::pair_lubrication_force(law, mu, xi, vi, r, xj, vj, r2, 2);
    const double a = r * r2 / (r + r2);
    const double expected = -6 * M_PI * mu * a * a * (2 * v) * (1 / h - 1 / law.cutoff);
    check_near("pair: F_x / analytic (sphere law, a*)", F[0] / expected, 1.0, 1e-12);
    check_near("pair: no force across the line of centres", F[1], 0.0, 0.0);
    const auto G = lbdem::pair_lubrication_force(law, mu, xj, vj, r2, xi, vi, r, 2);
    check_near("pair: action = reaction", G[0] / F[0], -1.0, 1e-12);
    const double xf[3] = {r + r2 + 1.2 * dx, 0, 0};
    check_near("pair: none above the cut-off",
               lbdem::pair_lubrication_force(law, mu, xi, vi, r, xf, vj, r2, 2)[0], 0.0, 0.0);
  }
  return summary();
}
