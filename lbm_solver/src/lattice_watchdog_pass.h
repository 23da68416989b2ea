// The watchdog's scan of LatticeImpl (lattice_impl.h): the worst cell of
// the block, a non-finite one before a negative density before the largest
// Mach number, reported with its step and global position.
#pragma once

#include <cmath>

namespace lbm::detail {

// Severity order of the watchdog: kind 1 (not finite) > 2 (density <= 0,
// the lowest first) > 3 (Mach, the largest first); then the lower index.
template <class L, class R>
inline bool LatticeImpl<L, R>::worse(int kind, double value, std::int64_t cell, int other_kind,
                                     double other_value, std::int64_t other_cell) {
  if (kind != other_kind) return kind < other_kind;
  if (kind == 2 && value != other_value) return value < other_value;
  if (kind == 3 && value != other_value) return value > other_value;
  return cell < other_cell;
}

template <class L, class R>
inline void LatticeImpl<L, R>::check_stability() const {
  ensure_geometry();
  // The worst cell, found in parallel: a non-finite one before a negative
  // density before the largest Mach number (a blow-up spreads from where
  // it starts, and by the next check the first cell in index order may
  // be far from there); ties go to the lower index.
  std::int64_t bad_cell = -1;
  int bad_kind = 0;
  double bad_value = 0.0;
  const double mach2_limit = cfg_.watchdog.mach_limit * cfg_.watchdog.mach_limit * cs2;
  // The cell's kind of failure (0: none) and its value.
  auto examine = [&](std::int64_t c, int& kind, double& value) {
    R g[Q];
    gather(c, g);
    const CellMoments m = moments_of(g);
    const double uu = m.u[0] * m.u[0] + m.u[1] * m.u[1] + m.u[2] * m.u[2];
    kind = 0;
    value = 0.0;
    if (!std::isfinite(m.rho) || !std::isfinite(uu)) {
      kind = 1;
      value = std::isfinite(m.rho) ? uu : m.rho;
    } else if (m.rho <= 0.0) {
      kind = 2;
      value = m.rho;
    } else if (uu > mach2_limit) {
      kind = 3;
      value = std::sqrt(uu / cs2);
    }
  };
  const std::int64_t n_iv = std::int64_t(intervals_.size());
#pragma omp parallel for schedule(static) num_threads(threads_) if (grid_.cells > 16384)
  for (std::int64_t k = 0; k < n_iv; ++k) {
    // The interval's worst cell first, then one critical section per
    // interval (a blown-up lattice has every cell bad).
    std::int64_t worst_cell = -1;
    int worst_kind = 0;
    double worst_value = 0.0;
    for (int x = 0; x < intervals_[k].length; ++x) {
      const std::int64_t c = intervals_[k].start + x;
      int kind;
      double value;
      examine(c, kind, value);
      if (kind != 0 && (worst_cell < 0 || worse(kind, value, c, worst_kind, worst_value, worst_cell))) {
        worst_cell = c;
        worst_kind = kind;
        worst_value = value;
      }
    }
    if (worst_cell < 0) continue;
#pragma omp critical(lbm_watchdog)
    if (bad_cell < 0 || worse(worst_kind, worst_value, worst_cell, bad_kind, bad_value, bad_cell)) {
      bad_cell = worst_cell;
      bad_kind = worst_kind;
      bad_value = worst_value;
    }
  }
  if (partial_)
    for (const std::int64_t c : partial_->cell) {
      int kind;
      double value;
      examine(c, kind, value);
      if (kind != 0 && (bad_cell < 0 || worse(kind, value, c, bad_kind, bad_value, bad_cell))) {
        bad_cell = c;
        bad_kind = kind;
        bad_value = value;
      }
    }
  if (bad_cell >= 0) {
    int x, y, z;
    grid_.coords(bad_cell, x, y, z);
    const std::array<int, 3>& o = exchange_.offset();
    throw_stability_error(time_, x + o[0], y + o[1], z + o[2], bad_kind, bad_value, cfg_.watchdog.mach_limit);
  }
}

}  // namespace lbm::detail
