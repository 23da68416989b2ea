#include "adaptive_subcycle.h"

#include <algorithm>
#include <cmath>

#include "lbm/pair_search.h"

namespace lbdem {

namespace {
double norm(const std::array<double, 3>& u) { return std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]); }

// Largest closing of a gap over T at relative velocity dv and acceleration da.
double closing(double dv, double da, double T, double safety) { return safety * (dv * T + 0.5 * da * T * T); }
}  // namespace

bool contact_possible(const std::vector<MovingDisk>& particles, const std::vector<WallPlane>& walls,
                      double horizon, double safety, int dimension) {
  if (particles.empty()) return false;
  double rmax = 0.0, vmax = 0.0, amax = 0.0;
  for (const MovingDisk& p : particles) {
    rmax = std::max(rmax, p.radius);
    vmax = std::max(vmax, norm(p.v));
    amax = std::max(amax, norm(p.a));
  }
  for (const MovingDisk& p : particles)
    for (const WallPlane& w : walls) {
      const double gap = (p.x[std::size_t(w.axis)] - w.offset) * w.normal - p.radius;
      const double vn = std::fabs(p.v[std::size_t(w.axis)]), an = std::fabs(p.a[std::size_t(w.axis)]);
      if (gap <= closing(vn, an, horizon, safety)) return true;
    }
  std::vector<std::array<double, 3>> x;
  x.reserve(particles.size());
  for (const MovingDisk& p : particles) x.push_back(p.x);
  const double reach = 2.0 * rmax + closing(2.0 * vmax, 2.0 * amax, horizon, safety);
  return lbm::any_pair_within(x, reach, dimension, [&](std::size_t i, std::size_t j) {
    const MovingDisk &p = particles[i], &q = particles[j];
    double d2 = 0.0;
    std::array<double, 3> dv{0.0, 0.0, 0.0}, da{0.0, 0.0, 0.0};
    for (std::size_t a = 0; a < std::size_t(dimension); ++a) {
      d2 += (p.x[a] - q.x[a]) * (p.x[a] - q.x[a]);
      dv[a] = p.v[a] - q.v[a];
      da[a] = p.a[a] - q.a[a];
    }
    const double gap = std::sqrt(d2) - p.radius - q.radius;
    return gap <= closing(norm(dv), norm(da), horizon, safety);
  });
}

}  // namespace lbdem
