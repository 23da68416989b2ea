// lbdem_pack: writes a random non-overlapping packing of equal disks in a
// 2D channel as a LIGGGHTS data file (atom_style sphere), in SI units.
//
//   lbdem_pack --length 500 --height 100 --diameter 6 --phi 0.3 --dx 4e-5
//              --density 0.04 --seed 1 --out particles.data
//
// Lengths are in lattice cells, converted with --dx [m]. --density is what
// LIGGGHTS reads for each atom: in 2D a mass per area (rho_p * dx for the
// one-cell-deep disk the fluid sees), in kg/m^2.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include "random_packing.h"

namespace {
[[noreturn]] void usage(const char* what) {
  std::fprintf(stderr,
               "lbdem_pack: %s\nusage: lbdem_pack --length L --height H --diameter d --phi f "
               "--dx m --density rho [--gap g] [--seed s] [--z z0] --out file\n",
               what);
  std::exit(2);
}
}  // namespace

int main(int argc, char** argv) {
  lbdem::PackingRequest q;
  double dx = 0.0, density = 0.0, diameter = 0.0, z0 = 0.0;
  std::string out;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (i + 1 >= argc) usage(("missing value after " + key).c_str());
    const char* v = argv[++i];
    if (key == "--length") q.length = std::atof(v);
    else if (key == "--height") q.height = std::atof(v);
    else if (key == "--diameter") diameter = std::atof(v);
    else if (key == "--phi") q.area_fraction = std::atof(v);
    else if (key == "--gap") q.min_gap = std::atof(v);
    else if (key == "--seed") q.seed = std::strtoull(v, nullptr, 10);
    else if (key == "--dx") dx = std::atof(v);
    else if (key == "--density") density = std::atof(v);
    else if (key == "--z") z0 = std::atof(v);
    else if (key == "--out") out = v;
    else usage(("unknown option " + key).c_str());
  }
  if (!(diameter > 0)) usage("--diameter must be > 0");
  if (!(dx > 0)) usage("--dx must be > 0");
  if (!(density > 0)) usage("--density must be > 0");
  if (out.empty()) usage("--out is required");
  q.radius = 0.5 * diameter;
  lbdem::Packing p;
  try {
    p = lbdem::pack_disks(q);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lbdem_pack: %s\n", e.what());
    return 1;
  }
  std::ofstream f(out);
  f.precision(12);
  f << "LIGGGHTS data file: " << p.disks.size() << " disks, d = " << diameter
    << " cells, area fraction " << p.area_fraction << ", seed " << q.seed << "\n\n";
  f << p.disks.size() << " atoms\n1 atom types\n\n";
  f << 0.0 << ' ' << q.length * dx << " xlo xhi\n";
  f << 0.0 << ' ' << q.height * dx << " ylo yhi\n";
  // In 2D the z extent only has to exceed LIGGGHTS' neighbour cut-off
  // (2 r + skin), or its binning refuses the box; the lattice ignores it.
  f << -2.0 * diameter * dx << ' ' << 2.0 * diameter * dx << " zlo zhi\n\nAtoms\n\n";
  for (std::size_t i = 0; i < p.disks.size(); ++i)
    f << i + 1 << " 1 " << diameter * dx << ' ' << density << ' ' << p.disks[i].x * dx << ' '
      << p.disks[i].y * dx << ' ' << z0 << '\n';
  std::printf("lbdem_pack: %zu disks, area fraction %.4f, smallest gap %.3f cells, %d sweeps -> %s\n",
              p.disks.size(), p.area_fraction, p.smallest_gap, p.sweeps, out.c_str());
  return 0;
}
