#include "pair_lubrication.h"

#include <algorithm>
#include <cmath>

namespace lbdem {

std::array<double, 3> pair_lubrication_force(const lbm::LubricationLaw& law, double mu, const double xi[3],
                                             const double vi[3], double ri, double mi, const double xj[3],
                                             const double vj[3], double rj, double mj, double dt,
                                             int dimension) {
  std::array<double, 3> f{0.0, 0.0, 0.0};
  double d[3] = {0.0, 0.0, 0.0}, dist2 = 0.0;
  for (int a = 0; a < dimension; ++a) {
    d[a] = xi[a] - xj[a];
    dist2 += d[a] * d[a];
  }
  const double dist = std::sqrt(dist2);
  if (dist <= 0.0) return f;
  double k = lbm::lubrication_coefficient(law, mu, lbm::reduced_radius(ri, rj), dist - ri - rj);
  if (k == 0.0) return f;
  if (dt > 0.0) k = std::min(k, mi * mj / (mi + mj) / dt);
  double vn = 0.0;
  for (int a = 0; a < dimension; ++a) vn += (vi[a] - vj[a]) * d[a] / dist;
  for (int a = 0; a < dimension; ++a) f[a] = -k * vn * d[a] / dist;
  return f;
}

}  // namespace lbdem
