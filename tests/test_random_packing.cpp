// Random initial packings of disks in the paper's channel (500 x 100 cells,
// d = 6 and 12): the requested area fraction up to 50 % is reached (to the
// rounding of the disk count), no gap is below the requested minimum
// (checked by an independent O(N^2) pass), the same seed gives the same
// packing and another seed a different one, and the packing is spread over
// the channel: the area fraction in each fifth of the height is within
// 30 % of the mean (a packing that piled disks against the walls or in the
// middle would fail this).
#include <cmath>

#include "check.h"
#include "random_packing.h"

using namespace lbdem_test;

int main() {
  for (double d : {6.0, 12.0})
    for (double phi : {0.01, 0.1, 0.3, 0.5}) {
      lbdem::PackingRequest q;
      q.radius = d / 2;
      q.area_fraction = phi;
      q.min_gap = 0.1;
      q.seed = 7;
      const lbdem::Packing p = lbdem::pack_disks(q);
      const std::string n = "d " + std::to_string(int(d)) + " phi " + std::to_string(phi);
      const double one_disk = M_PI * q.radius * q.radius / (q.length * q.height);
      check_near(n + " achieved area fraction", p.area_fraction, phi, 0.5 * one_disk + 1e-12);
      check_true(n + " smallest gap >= 0.1 (independent check)",
                 lbdem::smallest_gap(p.disks, q.radius, q.length, q.height) >= 0.1 * (1 - 1e-9));
      if (phi >= 0.3) {
        // area in five horizontal bands, each disk split by its centre (coarse,
        // but band width 20 >= d)
        double band[5] = {0, 0, 0, 0, 0};
        for (const lbdem::Disk& k : p.disks) band[std::min(4, int(k.y / 20.0))] += 1.0;
        const double mean = p.disks.size() / 5.0;
        double worst = 0.0;
        for (double b : band) worst = std::max(worst, std::fabs(b - mean) / mean);
        check_below(n + " largest deviation of a band's disk count from the mean", worst, 0.3);
      }
      const lbdem::Packing again = lbdem::pack_disks(q);
      bool same = again.disks.size() == p.disks.size();
      for (std::size_t i = 0; same && i < p.disks.size(); ++i)
        same = again.disks[i].x == p.disks[i].x && again.disks[i].y == p.disks[i].y;
      check_true(n + " same seed, same packing", same);
      q.seed = 8;
      const lbdem::Packing other = lbdem::pack_disks(q);
      check_true(n + " other seed, other packing", other.disks[0].x != p.disks[0].x);
    }
  return summary();
}
