// Random non-overlapping packings of equal disks (2D) in a channel that is
// periodic along x and bounded by walls at y = 0 and y = H.
//
// Random sequential addition jams near an area fraction of 0.547, short of
// the 50 % the dense-suspension study needs. Instead all disks are placed at
// once, uniformly at random (overlaps allowed), and the overlaps are then
// relaxed: every overlapping pair is pushed apart along its line of centres
// and disks are kept inside the walls, sweeping until no gap is smaller
// than the requested minimum. Far below random close packing (about 0.82
// for disks) this converges in a few hundred sweeps, in well under a second
// for the paper's 500 x 100 channel. The result is reproducible from the seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lbdem {

struct PackingRequest {
  double length = 500.0;     // channel length along x (periodic)
  double height = 100.0;     // wall-to-wall height along y
  double radius = 3.0;
  double area_fraction = 0.1;
  double min_gap = 0.1;      // smallest surface gap, disk-disk and disk-wall
  std::uint64_t seed = 1;
  int max_sweeps = 100000;
};

struct Disk {
  double x, y;
};

struct Packing {
  std::vector<Disk> disks;
  double radius = 0.0;
  double area_fraction = 0.0;  // achieved: N pi r^2 / (L H)
  int sweeps = 0;
  double smallest_gap = 0.0;   // measured after relaxation
};

// Throws std::runtime_error if the relaxation does not converge (the request
// is too dense for the channel) or the request is inconsistent.
Packing pack_disks(const PackingRequest& request);

// Smallest surface gap (disk-disk across the periodic x face, and disk-wall).
double smallest_gap(const std::vector<Disk>& disks, double radius, double length, double height);

}  // namespace lbdem
