// Trapped cells (cell_cover.cpp): after ParticleCoupling::map(), no fluid
// cell may be left with every neighbour solid (such a cell exchanges
// nothing with the rest of the fluid, and its moving-boundary terms change
// its mass until it blows up).
//  1. Two overlapping disks resting on a wall trap the wall cell between
//     them (its neighbours: three wall cells, and cells of both disks).
//  2. Three overlapping disks around a cell in the open trap it.
//  3. Random packings of overlapping disks (D2Q9) and spheres (D3Q19) in a
//     closed box: every fluid cell keeps a fluid neighbour, checked by
//     brute force over all cells; each trapped cell goes to a particle that
//     covers one of its neighbours.
// The check is exact (no tolerance): a cell is trapped or it is not.
#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "check.h"
#include "lbm/lattice.h"
#include "lbm/particles.h"

using namespace lbdem_test;

namespace {

lbm::Faces closed_box() {
  lbm::Faces faces = lbm::all_periodic();
  for (lbm::FaceBoundary& f : faces) f.kind = lbm::FaceBoundary::Wall;
  return faces;
}

std::unique_ptr<lbm::Lattice> box(lbm::Stencil stencil, int nx, int ny, int nz) {
  lbm::Config cfg;
  cfg.stencil = stencil;
  cfg.nx = nx;
  cfg.ny = ny;
  cfg.nz = nz;
  cfg.faces = closed_box();
  return lbm::make_lattice(cfg);
}

lbm::Particle disk(std::int64_t tag, double x, double y, double r, double z = 0.0) {
  lbm::Particle p;
  p.tag = tag;
  p.x = {x, y, z};
  p.radius = r;
  return p;
}

// Cells left fluid with no fluid neighbour (walls beyond the box faces), and
// trapped cells whose owner covers none of their neighbours.
struct Census {
  long stranded = 0;
  long misassigned = 0;
  long trapped = 0;
};

Census census(const lbm::Lattice& lat, const lbm::ParticleCoupling& coupling,
              const std::vector<lbm::Particle>& particles) {
  const lbm::Config& cfg = lat.config();
  auto inside = [&](int x, int y, int z) {
    return x >= 0 && y >= 0 && z >= 0 && x < cfg.nx && y < cfg.ny && z < cfg.nz;
  };
  auto centre_inside = [&](const lbm::Particle& p, int x, int y, int z) {
    const double dx = x + 0.5 - p.x[0], dy = y + 0.5 - p.x[1], dz = cfg.nz > 1 ? z + 0.5 - p.x[2] : 0.0;
    return dx * dx + dy * dy + dz * dz < p.radius * p.radius;
  };
  Census c;
  c.trapped = coupling.stats().trapped_cells;
  for (int z = 0; z < cfg.nz; ++z)
    for (int y = 0; y < cfg.ny; ++y)
      for (int x = 0; x < cfg.nx; ++x) {
        const int o = coupling.owner(x, y, z);
        bool fluid_neighbour = false, owner_neighbour = false;
        for (int i = 1; i < lat.q(); ++i) {
          const std::array<int, 3>& e = lat.velocity(i);
          const int nx = x + e[0], ny = y + e[1], nz = z + e[2];
          if (!inside(nx, ny, nz)) continue;  // a wall
          const int on = coupling.owner(nx, ny, nz);
          fluid_neighbour = fluid_neighbour || on < 0;
          owner_neighbour = owner_neighbour || (o >= 0 && on == o);
        }
        if (o < 0 && !fluid_neighbour) ++c.stranded;
        // A cell covered although its centre lies in no particle is a trapped one.
        bool in_some = false;
        for (const lbm::Particle& p : particles) in_some = in_some || centre_inside(p, x, y, z);
        if (o >= 0 && !in_some && !owner_neighbour) ++c.misassigned;
      }
  return c;
}

void check_census(const std::string& what, const Census& c, bool expect_trapped) {
  check_true(what + ": no fluid cell without a fluid neighbour (" + std::to_string(c.stranded) + " stranded)",
             c.stranded == 0);
  check_true(what + ": each trapped cell goes to a particle covering a neighbour", c.misassigned == 0);
  if (expect_trapped)
    check_true(what + ": trapped cells found (" + std::to_string(c.trapped) + ")", c.trapped > 0);
}

void wall_trap() {
  auto lat = box(lbm::Stencil::D2Q9, 30, 20, 1);
  lbm::ParticleCoupling coupling(*lat);
  // Cell (15, 0), centre (15.5, 0.5): 26.5 > 25 from both centres; its upper
  // and side neighbours are inside one of them, the lower ones are wall.
  const std::vector<lbm::Particle> ps = {disk(1, 13.0, 5.0, 5.0), disk(2, 18.0, 5.0, 5.0)};
  coupling.map(ps);
  check_true("wall trap: cell (15, 0) covered", coupling.owner(15, 0) >= 0);
  check_census("wall trap", census(*lat, coupling, ps), true);
}

void open_trap() {
  auto lat = box(lbm::Stencil::D2Q9, 31, 31, 1);
  lbm::ParticleCoupling coupling(*lat);
  // Three disks of radius 3 at 3.05 from the centre of cell (15, 15), 120
  // degrees apart: each of the cell's eight neighbours lies in one of them.
  std::vector<lbm::Particle> ps;
  for (int k = 0; k < 3; ++k) {
    const double a = 1.5707963267948966 + k * 2.0943951023931957;
    ps.push_back(disk(k + 1, 15.5 + 3.05 * std::cos(a), 15.5 + 3.05 * std::sin(a), 3.0));
  }
  coupling.map(ps);
  check_true("open trap: cell (15, 15) covered", coupling.owner(15, 15) >= 0);
  check_census("open trap", census(*lat, coupling, ps), true);
}

void random_packings(lbm::Stencil stencil) {
  const bool three_d = stencil == lbm::Stencil::D3Q19;
  const int n[3] = {40, 32, three_d ? 24 : 1};
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  long trapped = 0;
  Census worst;
  for (int trial = 0; trial < 40; ++trial) {
    auto lat = box(stencil, n[0], n[1], n[2]);
    lbm::ParticleCoupling coupling(*lat);
    std::vector<lbm::Particle> ps;
    const int count = three_d ? 40 : 30;
    for (int k = 0; k < count; ++k) {
      const double r = 1.8 + 2.5 * unit(rng);
      // Anywhere in the box, overlapping each other and the walls' first rows.
      ps.push_back(disk(k + 1, r * 0.5 + (n[0] - r) * unit(rng), r * 0.5 + (n[1] - r) * unit(rng), r,
                        three_d ? r * 0.5 + (n[2] - r) * unit(rng) : 0.0));
    }
    coupling.map(ps);
    const Census c = census(*lat, coupling, ps);
    trapped += c.trapped;
    worst.stranded += c.stranded;
    worst.misassigned += c.misassigned;
  }
  worst.trapped = trapped;
  check_census(std::string("random overlapping packings, ") + (three_d ? "D3Q19" : "D2Q9"), worst, true);
}

}  // namespace

int main() {
  wall_trap();
  open_trap();
  random_packings(lbm::Stencil::D2Q9);
  random_packings(lbm::Stencil::D3Q19);
  return summary();
}
