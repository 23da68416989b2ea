#include "wall_lubrication.h"

#include <algorithm>

namespace lbdem {

std::vector<WallPlane> lattice_wall_planes(const lbm::Faces& faces, const std::array<double, 3>& box_lo,
                                           const std::array<double, 3>& box_hi, int dimension) {
  std::vector<WallPlane> walls;
  for (int a = 0; a < dimension; ++a) {
    if (faces[2 * a].kind != lbm::FaceBoundary::Periodic) walls.push_back({a, box_lo[a], +1.0});
    if (faces[2 * a + 1].kind != lbm::FaceBoundary::Periodic) walls.push_back({a, box_hi[a], -1.0});
  }
  return walls;
}

std::array<double, 3> wall_lubrication_coefficients(const std::vector<WallPlane>& walls,
                                                    const lbm::LubricationLaw& law, double mu,
                                                    const double x[3], double radius) {
  std::array<double, 3> k{0.0, 0.0, 0.0};
  for (const WallPlane& w : walls) {
    const double gap = (x[w.axis] - w.offset) * w.normal - radius;
    k[std::size_t(w.axis)] += lbm::lubrication_coefficient(law, mu, radius, gap);  // a* = r for a wall
  }
  return k;
}

std::array<double, 3> wall_lubrication_force(const std::vector<WallPlane>& walls,
                                             const lbm::LubricationLaw& law, double mu,
                                             const double x[3], const double v[3], double radius) {
  const std::array<double, 3> k = wall_lubrication_coefficients(walls, law, mu, x, radius);
  // v . n with n = normal e_axis; the force opposes the normal motion.
  return {-k[0] * v[0], -k[1] * v[1], -k[2] * v[2]};
}

}  // namespace lbdem
