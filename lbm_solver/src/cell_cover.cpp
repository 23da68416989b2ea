// Which cells are solid this step (step 1 of map(), particles.h): the
// cells whose centres lie inside a particle, and the fluid cells that no
// fluid neighbour reaches.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "lbm/pair_search.h"
#include "lbm/particles.h"

namespace lbm {

void ParticleCoupling::cover_cells(const std::vector<Particle>& particles) {
  shell_.clear();
  shell_begin_.assign(1, 0);
  if (dim_ == 2) cover_cells_in<2>(particles);
  else cover_cells_in<3>(particles);
  cover_trapped_cells(particles);
}

template <int D>
void ParticleCoupling::cover_cells_in(const std::vector<Particle>& particles) {
  const int n[3] = {grid_.nx, grid_.ny, grid_.nz};
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const Particle& p = particles[k];
    const CellBox b = bounding_box(p, true);
    // A box within the block's interior needs no test of each cell for the
    // count of covered interior cells.
    bool inside = true;
    for (int a = 0; a < D; ++a) inside = inside && b.lo[a] >= 0 && b.hi[a] < n[a];
    // Cells deeper than the longest lattice vector (sqrt 2) have no fluid
    // neighbour; the others, its surface shell, are listed for build_links.
    const double deep = std::max(0.0, p.radius - 1.5);
    const double r2 = p.radius * p.radius, deep2 = deep * deep;
    for (int z = b.lo[2]; z <= b.hi[2]; ++z)
      for (int y = b.lo[1]; y <= b.hi[1]; ++y) {
        const double dy = y + 0.5 - p.x[1], dz = D == 3 ? z + 0.5 - p.x[2] : 0.0;
        const double dyz2 = dy * dy + dz * dz;
        const std::int64_t row = grid_.index(0, y, z);
        for (int x = b.lo[0]; x <= b.hi[0]; ++x) {
          const double dx = x + 0.5 - p.x[0];
          const double d2 = dx * dx + dyz2;
          if (!(d2 < r2)) continue;
          const std::int64_t c = row + x;
          if (d2 >= deep2) shell_.push_back({c, x, y, z});
          std::int32_t& owner = owner_[std::size_t(c)];
          if (owner >= 0) {  // overlapping particles
            if (covers_first(p, particles[std::size_t(owner)], x, y, z)) owner = std::int32_t(k);
            continue;
          }
          owner = std::int32_t(k);
          covered_.push_back(c);
          if (inside || grid_.interior(x, y, z)) ++stats_.covered_cells;
        }
      }
    shell_begin_.push_back(shell_.size());
  }
}

// Covers cell c (interior, at x, y, z) if it is fluid with no fluid
// neighbour; the nearest of the particles around it takes it (by the same
// geometric rule as overlaps, so the choice does not depend on which region
// found the cell first), or `fallback` if no neighbour is a particle's.
inline void ParticleCoupling::cover_if_trapped(const std::vector<Particle>& particles, std::int64_t c, int x, int y, int z,
                                        std::int32_t fallback) {
  const CellFlag* flags = lattice_.flag_data();
  // Ghost cells count too: their owner comes from the images, their wall
  // flag from the faces.
  auto solid = [&](std::int64_t m) {
    return owner_[std::size_t(m)] >= 0 || flags[m] == CellFlag::Wall || flags[m] == CellFlag::MovingWall;
  };
  if (solid(c)) return;
  for (int i = 1; i < q_; ++i)
    if (!solid(c + offset_[std::size_t(i)])) return;
  std::int32_t best = -1;
  for (int i = 1; i < q_; ++i) {
    const std::int32_t o = owner_[std::size_t(c + offset_[std::size_t(i)])];
    if (o >= 0 && (best < 0 || covers_first(particles[std::size_t(o)], particles[std::size_t(best)], x, y, z)))
      best = o;
  }
  owner_[std::size_t(c)] = best >= 0 ? best : fallback;
  covered_.push_back(c);
  ++stats_.trapped_cells;
  ++stats_.covered_cells;  // interior cells only
}

// A fluid cell whose every neighbour is solid (between a particle and a
// wall, or between touching particles) exchanges nothing with the rest of
// the fluid; its moving-boundary terms then change its mass step after step
// until it blows up. Such cells are covered by the nearest particle.
//
// Where to look: a cell outside one sphere or disk cannot have all its
// neighbours inside it (it lies between two opposite neighbours, and the
// body is convex), so a trapped cell touches two bodies. Between particles
// i and j it has a neighbour in each, so its centre lies within r + sqrt 2
// of both centres: the lens of the two grown bodies, searched row by row
// within the boxes grown by two cells. A cell that a trapped neighbour
// traps is found by the worklist at the end. Only particles within a few
// cells of each other are paired (their surfaces are then at most
// 2 sqrt 2 apart; the margin of 4 is wider), and only particles near a
// wall search their box for cells against it.
void ParticleCoupling::cover_trapped_cells(const std::vector<Particle>& particles) {
  const double margin = 4.0;
  const int n[3] = {grid_.nx, grid_.ny, grid_.nz};
  auto grown = [&](CellBox b, int by) {  // within the interior cells: the loops below cover only those
    for (int a = 0; a < dim_; ++a) {
      b.lo[a] = std::max(b.lo[a] - by, 0);
      b.hi[a] = std::min(b.hi[a] + by, n[a] - 1);
    }
    return b;
  };
  trapped_regions_.clear();
  std::vector<std::array<double, 3>>& centres = trapped_centres_;
  centres.clear();
  double rmax = 0.0;
  for (const Particle& p : particles) {
    centres.push_back(p.x);
    rmax = std::max(rmax, p.radius);
  }
  lbm::any_pair_within(centres, 2.0 * rmax + margin, dim_, [&](std::size_t i, std::size_t j) {
    double d2 = 0.0;
    for (int a = 0; a < dim_; ++a) d2 += (centres[i][a] - centres[j][a]) * (centres[i][a] - centres[j][a]);
    const double reach = particles[i].radius + particles[j].radius + margin;
    if (!(d2 < reach * reach)) return false;
    const CellBox bi = grown(bounding_box(particles[i], false), 2), bj = grown(bounding_box(particles[j], false), 2);
    CellBox both;
    for (int a = 0; a < 3; ++a) {
      both.lo[a] = std::max(bi.lo[a], bj.lo[a]);
      both.hi[a] = std::min(bi.hi[a], bj.hi[a]);
      if (both.hi[a] < both.lo[a]) return false;
    }
    trapped_regions_.push_back({both, std::int32_t(i), std::int32_t(j)});
    return false;
  });
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const CellBox b = bounding_box(particles[k], false);
    if (wall_near(b, int(std::ceil(margin)))) trapped_regions_.push_back({grown(b, 1), std::int32_t(k), -1});
  }
  const std::size_t first_trapped = covered_.size();
  for (const TrappedRegion& region : trapped_regions_) {
    const CellBox& b = region.box;
    // A pair's trapped cell has a neighbour in each of the two: its centre
    // lies within r + sqrt 2 of both centres (the lens of the grown disks or
    // spheres), which in a row is the overlap of two chords.
    const Particle* pair[2] = {region.other >= 0 ? &particles[std::size_t(region.fallback)] : nullptr,
                               region.other >= 0 ? &particles[std::size_t(region.other)] : nullptr};
    for (int z = b.lo[2]; z <= b.hi[2]; ++z)
      for (int y = b.lo[1]; y <= b.hi[1]; ++y) {
        int x0 = b.lo[0], x1 = b.hi[0];
        if (pair[0]) {
          for (const Particle* p : pair) {
            const double reach = p->radius + 1.4142135623730951 + 1e-9;
            const double dy = y + 0.5 - p->x[1], dz = dim_ == 3 ? z + 0.5 - p->x[2] : 0.0;
            const double h2 = reach * reach - dy * dy - dz * dz;
            if (h2 < 0.0) {
              x1 = x0 - 1;
              break;
            }
            const double h = std::sqrt(h2);
            x0 = std::max(x0, int(std::floor(p->x[0] - h - 0.5)));
            x1 = std::min(x1, int(std::ceil(p->x[0] + h - 0.5)));
          }
        }
        const std::int64_t row = grid_.index(0, y, z);
        for (int x = x0; x <= x1; ++x) cover_if_trapped(particles, row + x, x, y, z, region.fallback);
      }
  }
  // A cell covered here can trap a neighbour outside the regions, or one
  // the scan passed before: its neighbours are looked at again, until no
  // cell is left trapped whatever the order of the search.
  for (std::size_t e = first_trapped; e < covered_.size(); ++e) {
    const std::int64_t c = covered_[e];
    int x, y, z;
    grid_.coords(c, x, y, z);
    for (int i = 1; i < q_; ++i) {
      const std::array<int, 3>& ci = c_[std::size_t(i)];
      const int nx = x + ci[0], ny = y + ci[1], nz = z + ci[2];
      if (grid_.interior(nx, ny, nz))
        cover_if_trapped(particles, c + offset_[std::size_t(i)], nx, ny, nz, owner_[std::size_t(c)]);
    }
  }
}

// Whether a wall cell lies within `margin` cells of the box (the ghost
// layer included: box faces are walls there).
bool ParticleCoupling::wall_near(CellBox b, int margin) const {
  const CellFlag* flags = lattice_.flag_data();
  const int n[3] = {grid_.nx, grid_.ny, grid_.nz};
  for (int a = 0; a < dim_; ++a) {
    b.lo[a] = std::max(b.lo[a] - margin, -1);
    b.hi[a] = std::min(b.hi[a] + margin, n[a]);
  }
  const std::size_t length = std::size_t(b.hi[0] - b.lo[0] + 1);
  for (int z = b.lo[2]; z <= b.hi[2]; ++z)
    for (int y = b.lo[1]; y <= b.hi[1]; ++y) {
      const CellFlag* row = flags + grid_.index(b.lo[0], y, z);
      if (std::memchr(row, int(CellFlag::Wall), length) || std::memchr(row, int(CellFlag::MovingWall), length))
        return true;
    }
  return false;
}


}  // namespace lbm
