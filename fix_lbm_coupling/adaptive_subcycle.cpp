#include "adaptive_subcycle.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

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
  // Buckets at least as wide as the largest distance at which a pair can
  // still meet, so only neighbouring buckets hold candidates.
  const double reach = 2.0 * rmax + closing(2.0 * vmax, 2.0 * amax, horizon, safety);
  auto key = [&](const std::array<double, 3>& x, const int shift[3]) {
    long long k[3];
    for (int a = 0; a < 3; ++a) k[a] = a < dimension ? (long long)std::floor(x[a] / reach) + shift[a] : 0;
    return (k[0] * 73856093LL) ^ (k[1] * 19349663LL) ^ (k[2] * 83492791LL);
  };
  std::unordered_multimap<long long, int> buckets;
  const int none[3] = {0, 0, 0};
  for (std::size_t i = 0; i < particles.size(); ++i) buckets.emplace(key(particles[i].x, none), int(i));
  const int zr = dimension == 3 ? 1 : 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const MovingDisk& p = particles[i];
    for (int dz = -zr; dz <= zr; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int shift[3] = {dx, dy, dz};
          auto range = buckets.equal_range(key(p.x, shift));
          for (auto it = range.first; it != range.second; ++it) {
            const std::size_t j = std::size_t(it->second);
            if (j <= i) continue;
            const MovingDisk& q = particles[j];
            double d2 = 0.0;
            std::array<double, 3> dv{0.0, 0.0, 0.0}, da{0.0, 0.0, 0.0};
            for (int a = 0; a < dimension; ++a) {
              d2 += (p.x[std::size_t(a)] - q.x[std::size_t(a)]) * (p.x[std::size_t(a)] - q.x[std::size_t(a)]);
              dv[std::size_t(a)] = p.v[std::size_t(a)] - q.v[std::size_t(a)];
              da[std::size_t(a)] = p.a[std::size_t(a)] - q.a[std::size_t(a)];
            }
            const double gap = std::sqrt(d2) - p.radius - q.radius;
            if (gap <= closing(norm(dv), norm(da), horizon, safety)) return true;
          }
        }
  }
  return false;
}

}  // namespace lbdem
