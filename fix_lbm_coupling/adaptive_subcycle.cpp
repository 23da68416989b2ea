#include "adaptive_subcycle.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace lbdem {

namespace {
double speed(const MovingDisk& p) {
  return std::sqrt(p.v[0] * p.v[0] + p.v[1] * p.v[1] + p.v[2] * p.v[2]);
}
}  // namespace

bool contact_possible(const std::vector<MovingDisk>& particles, const std::vector<WallPlane>& walls,
                      double horizon, double safety, double wall_margin, int dimension) {
  if (particles.empty()) return false;
  double rmax = 0.0, vmax = 0.0;
  for (const MovingDisk& p : particles) {
    rmax = std::max(rmax, p.radius);
    vmax = std::max(vmax, speed(p));
  }
  for (const MovingDisk& p : particles)
    for (const WallPlane& w : walls) {
      const double gap = (p.x[w.axis] - w.offset) * w.normal - p.radius;
      if (gap <= wall_margin + safety * speed(p) * horizon) return true;
    }
  // Buckets at least as wide as the largest distance at which a pair can
  // still meet, so only neighbouring buckets hold candidates.
  const double reach = 2.0 * rmax + 2.0 * safety * vmax * horizon;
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
            for (int a = 0; a < dimension; ++a) d2 += (p.x[a] - q.x[a]) * (p.x[a] - q.x[a]);
            const double gap = std::sqrt(d2) - p.radius - q.radius;
            if (gap <= safety * (speed(p) + speed(q)) * horizon) return true;
          }
        }
  }
  return false;
}

}  // namespace lbdem
