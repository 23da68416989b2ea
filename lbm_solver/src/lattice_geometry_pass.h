// The geometry of LatticeImpl (lattice_impl.h), a cache of the flag field:
// ghost walls mirrored or set from the faces, the fluid intervals the kernel
// runs over, and the links to static walls.
#pragma once

#include <cstring>
#include <vector>

namespace lbm::detail {

// Ghost cells beyond a wall face are walls (moving walls with the face's
// velocity). Mirrored ghost cells (periodic faces, neighbouring blocks)
// take the wall flags and velocities of their images, so links to walls
// across those faces are found like any other; whether a mirrored ghost is
// fluid or a particle's obstacle is the particle coupling's business.
// Collective under MPI.
template <class L, class R>
inline void LatticeImpl<L, R>::sync_ghost_walls() {
  std::vector<double> mirror;
  mirror_to_ghosts(
      4,
      [&](std::int64_t image, double* v) {
        const CellFlag f = flags_[std::size_t(image)];
        const bool wall = f == CellFlag::Wall || f == CellFlag::MovingWall;
        v[0] = wall ? double(f) : double(CellFlag::Fluid);
        std::array<double, 3> u{0.0, 0.0, 0.0};
        if (f == CellFlag::MovingWall) {
          auto it = wall_velocity_.find(image);
          if (it != wall_velocity_.end()) u = it->second;
        }
        for (int a = 0; a < 3; ++a) v[1 + a] = u[a];
      },
      mirror);
  ghost_wall_velocity_.clear();
  for (int z = -grid_.pz; z < grid_.nz + grid_.pz; ++z)
    for (int y = -1; y <= grid_.ny; ++y)
      for (int x = -1; x <= grid_.nx; ++x) {
        if (grid_.interior(x, y, z)) continue;
        const std::int64_t c = grid_.index(x, y, z);
        if (exchange_.mirrored(c)) {
          const double* v = &mirror[std::size_t(c) * 4];
          flags_[c] = CellFlag(int(v[0]));
          if (flags_[c] == CellFlag::MovingWall) ghost_wall_velocity_[c] = {v[1], v[2], v[3]};
          continue;
        }
        const int n[3] = {grid_.nx, grid_.ny, grid_.nz};
        const int xc[3] = {x, y, z};
        for (int a = 0; a < 3; ++a) {
          if (xc[a] >= 0 && xc[a] < n[a]) continue;
          const int face = 2 * a + (xc[a] < 0 ? 0 : 1);
          if (exchange_.ghosted(face)) continue;
          const FaceBoundary& f = cfg_.faces[face];
          flags_[c] = f.kind == FaceBoundary::MovingWall ? CellFlag::MovingWall : CellFlag::Wall;
          if (f.kind == FaceBoundary::MovingWall) ghost_wall_velocity_[c] = f.velocity;
          break;
        }
      }
}

template <class L, class R>
inline void LatticeImpl<L, R>::rebuild_geometry() {
  // One block: walls changed by a query before any step are synced here;
  // under MPI only step() may (the sync is collective).
  if (walls_dirty_ && !exchange_.distributed()) sync_ghost_walls();
  // A particle changes a few cells per step: the rows it touched are
  // scanned again, the others' intervals copied.
  const std::size_t rows = std::size_t(grid_.ny) * std::size_t(grid_.nz);
  dirty_rows_.resize(rows, 0);
  next_intervals_.clear();
  next_row_intervals_.assign(1, 0);
  for (int z = 0; z < grid_.nz; ++z)
    for (int y = 0; y < grid_.ny; ++y) {
      const std::size_t r = std::size_t(y + grid_.ny * z);
      if (!all_rows_dirty_ && !dirty_rows_[r]) {
        next_intervals_.insert(next_intervals_.end(), intervals_.begin() + std::ptrdiff_t(row_intervals_[r]),
                               intervals_.begin() + std::ptrdiff_t(row_intervals_[r + 1]));
      } else {
        const CellFlag* row = flags_.data() + grid_.index(0, y, z);
        const std::uint8_t* partial = partial_mask_.data() + grid_.index(0, y, z);
        int x = 0;
        while (x < grid_.nx) {
          while (x < grid_.nx && (row[x] != CellFlag::Fluid || partial[x])) ++x;
          const int x0 = x;
          x = end_of_fluid_run(row, partial, x, grid_.nx);
          if (x > x0) next_intervals_.push_back({grid_.index(x0, y, z), std::int32_t(x - x0)});
        }
      }
      next_row_intervals_.push_back(next_intervals_.size());
    }
  intervals_.swap(next_intervals_);
  row_intervals_.swap(next_row_intervals_);
  for (int r : changed_rows_) dirty_rows_[std::size_t(r)] = 0;
  changed_rows_.clear();
  all_rows_dirty_ = false;
  if (walls_dirty_) rebuild_wall_links();
  geometry_dirty_ = false;
}

// First cell of row[x..n) that is not plain fluid (a solid or a partially
// saturated cell; n if none). Fluid is the flag 0, so eight cells at a time
// are plain fluid when their flag and mask bytes read as zero words: the
// geometry is rebuilt after every step in which a particle covered or
// uncovered a cell, and a row of a suspension is mostly long fluid runs.
template <class L, class R>
inline int LatticeImpl<L, R>::end_of_fluid_run(const CellFlag* row, const std::uint8_t* partial, int x, int n) {
  static_assert(std::uint8_t(CellFlag::Fluid) == 0 && sizeof(CellFlag) == 1);
  while (x + 8 <= n) {
    std::uint64_t word, mask;
    std::memcpy(&word, row + x, sizeof word);
    std::memcpy(&mask, partial + x, sizeof mask);
    if ((word | mask) != 0) break;
    x += 8;
  }
  while (x < n && row[x] == CellFlag::Fluid && !partial[x]) ++x;
  return x;
}

// Links to static walls from every cell that is or may become fluid
// (Fluid or Obstacle); the pass skips those whose cell is not fluid now,
// so moving obstacles never force a rebuild.
template <class L, class R>
inline void LatticeImpl<L, R>::rebuild_wall_links() {
  wall_links_.clear();
  for (int z = 0; z < grid_.nz; ++z)
    for (int y = 0; y < grid_.ny; ++y)
      for (int x = 0; x < grid_.nx; ++x) {
      const std::int64_t c = grid_.index(x, y, z);
      if (flags_[c] != CellFlag::Fluid && flags_[c] != CellFlag::Obstacle) continue;
      for (int i = 1; i < Q; ++i) {
        const std::int64_t t = c + offset_[i];
        const CellFlag f = flags_[t];
        if (f != CellFlag::Wall && f != CellFlag::MovingWall) continue;
        double corr = 0.0;
        if (f == CellFlag::MovingWall) {
          const std::array<double, 3> u = wall_velocity_of(t);
          corr = moving_surface_correction<L>(i, u.data());
        }
        wall_links_.push_back({c, i, corr});
      }
    }
  walls_dirty_ = false;
}

template <class L, class R>
inline std::array<double, 3> LatticeImpl<L, R>::wall_velocity_of(std::int64_t t) const {
  const auto& velocities = grid_.interior(t) ? wall_velocity_ : ghost_wall_velocity_;
  auto it = velocities.find(t);
  return it != velocities.end() ? it->second : std::array<double, 3>{0.0, 0.0, 0.0};
}

}  // namespace lbm::detail
