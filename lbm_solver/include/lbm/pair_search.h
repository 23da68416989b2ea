// Pairs of points closer than a reach, found through a bucket grid in O(N):
// buckets at least `reach` wide, so only neighbouring buckets hold
// candidates. Used where a step must know which particles are near each
// other (trapped cells between particles, the adaptive sub-cycle's contact
// test) without a neighbour list of its own.
#pragma once

#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace lbm {

// Calls visit(i, j), i < j, for every pair whose points lie within `reach`
// of each other, and for some a little farther (the caller applies its own
// test); a pair may be visited more than once. Stops and returns true as soon
// as visit returns true.
template <class Visit>
bool any_pair_within(const std::vector<std::array<double, 3>>& x, double reach, int dimension, Visit&& visit) {
  if (x.size() < 2 || !(reach > 0.0)) return false;
  auto key = [&](const std::array<double, 3>& p, const int shift[3]) {
    long long k[3];
    for (int a = 0; a < 3; ++a)
      k[a] = a < dimension ? (long long)std::floor(p[std::size_t(a)] / reach) + shift[a] : 0;
    return (k[0] * 73856093LL) ^ (k[1] * 19349663LL) ^ (k[2] * 83492791LL);
  };
  std::unordered_multimap<long long, int> buckets;
  buckets.reserve(x.size());
  const int none[3] = {0, 0, 0};
  for (std::size_t i = 0; i < x.size(); ++i) buckets.emplace(key(x[i], none), int(i));
  const int zr = dimension == 3 ? 1 : 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int dz = -zr; dz <= zr; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int shift[3] = {dx, dy, dz};
          auto range = buckets.equal_range(key(x[i], shift));
          for (auto it = range.first; it != range.second; ++it) {
            const std::size_t j = std::size_t(it->second);
            if (j > i && visit(i, j)) return true;
          }
        }
  return false;
}

}  // namespace lbm
