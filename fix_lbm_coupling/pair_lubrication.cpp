#include "pair_lubrication.h"

#include <algorithm>
#include <cmath>

namespace lbdem {

Damper pair_lubrication_damper(const lbm::LubricationLaw& law, double mu, const double xi[3], double ri,
                               const double xj[3], double rj, int dimension) {
  Damper d;
  double dist2 = 0.0;
  for (int a = 0; a < dimension; ++a) {
    d.n[std::size_t(a)] = xi[a] - xj[a];
    dist2 += d.n[std::size_t(a)] * d.n[std::size_t(a)];
  }
  const double dist = std::sqrt(dist2);
  if (dist <= 0.0) return Damper{};
  for (double& c : d.n) c /= dist;
  d.k = lbm::lubrication_coefficient(law, mu, lbm::reduced_radius(ri, rj), dist - ri - rj);
  return d;
}

std::array<double, 3> pair_lubrication_force(const lbm::LubricationLaw& law, double mu, const double xi[3],
                                             const double vi[3], double ri, const double xj[3],
                                             const double vj[3], double rj, int dimension) {
  const Damper d = pair_lubrication_damper(law, mu, xi, ri, xj, rj, dimension);
  double vn = 0.0;
  for (int a = 0; a < 3; ++a) vn += (vi[a] - vj[a]) * d.n[std::size_t(a)];
  return {-d.k * vn * d.n[0], -d.k * vn * d.n[1], -d.k * vn * d.n[2]};
}

}  // namespace lbdem
