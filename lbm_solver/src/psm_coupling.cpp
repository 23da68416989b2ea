// PartiallySaturatedCoupling (psm_coupling.h): the cells each particle
// overlaps, their weights, and the force and torque from the solid term.
#include "lbm/psm_coupling.h"

#include <algorithm>
#include <cmath>

#include "lbm/psm_collision.h"
#include "lbm/solid_fraction.h"
#include "momentum_exchange.h"

namespace lbm {

PartiallySaturatedCoupling::PartiallySaturatedCoupling(Lattice& lattice)
    : lattice_(lattice),
      grid_(lattice.grid()),
      dim_(lattice.config().stencil == Stencil::D2Q9 ? 2 : 3),
      tau_(lattice.config().tau),
      cell_slot_(std::size_t(lattice.grid().cells), -1),
      eps_sum_(std::size_t(lattice.grid().cells), 0.0) {}

PartiallySaturatedCoupling::~PartiallySaturatedCoupling() {
  // The lattice must not keep reading a list this object owned.
  lattice_.set_partial_cells(nullptr);
}

void PartiallySaturatedCoupling::map(const std::vector<Particle>& particles) {
  for (const std::int64_t c : cells_.cell) cell_slot_[std::size_t(c)] = -1;
  cells_.cell.clear();
  cell_eps_.clear();
  shares_.clear();
  particles_ = particles;
  stats_ = PartialCouplingStats{};
  const int n[3] = {grid_.nx, grid_.ny, grid_.nz};
  spans_.clear();
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    const Particle& p = particles_[k];
    // Interior cells the particle can reach: cell x spans [x, x + 1).
    int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (int a = 0; a < dim_; ++a) {
      lo[a] = std::max(int(std::floor(p.x[a] - p.radius)), 0);
      hi[a] = std::min(int(std::floor(p.x[a] + p.radius)), n[a] - 1);
    }
    if (hi[0] < lo[0] || hi[1] < lo[1]) continue;  // a ghost or image wholly outside the block
    if (dim_ == 2) disk_.reset(p.x[0], p.x[1], p.radius, lo[0], lo[1], hi[0] - lo[0] + 1, hi[1] - lo[1] + 1);
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y) {
        const std::size_t row = std::size_t(y) + std::size_t(grid_.ny) * std::size_t(z);
        spans_.push_back({std::int32_t(row), lo[0], hi[0]});
        for (int x = lo[0]; x <= hi[0]; ++x) {
          const std::array<double, 3> arm{x + 0.5 - p.x[0], y + 0.5 - p.x[1], dim_ == 3 ? z + 0.5 - p.x[2] : 0.0};
          const double eps = dim_ == 2 ? disk_.fraction(x, y) : cell_solid_fraction(dim_, arm, p.radius);
          if (eps <= 0.0) continue;
          const std::int64_t c = grid_.index(x, y, z);
          eps_sum_[std::size_t(c)] += eps;
          shares_.push_back({c, -1, std::int32_t(k), eps, rigid_velocity(p, arm.data()), arm});
        }
      }
  }
  list_cells_in_index_order();
  // Weights: B of the cell's summed fraction, shared in proportion to eps_s.
  cells_.fit_values();
  std::vector<double>& weight_per_eps = cell_eps_;  // turned into B / eps in place
  for (std::size_t j = 0; j < cells_.size(); ++j) {
    const double eps = std::min(cell_eps_[j], 1.0);
    cells_.solid[j] = psm_weight(eps, tau_);
    weight_per_eps[j] = cells_.solid[j] / cell_eps_[j];  // reads eps_j, then replaces it
    stats_.solid_volume += eps;
    if (eps >= 1.0) ++stats_.full_cells;
  }
  auto& u1 = cells_.solid_velocity;
  auto& u2 = cells_.solid_velocity2;
  for (Share& s : shares_) {
    const std::size_t j = std::size_t(s.cell);
    s.eps *= weight_per_eps[j];  // now B_s
    const std::array<double, 3>& u = s.velocity;
    for (int a = 0; a < 3; ++a) u1[std::size_t(a)][j] += s.eps * u[std::size_t(a)];
    u2[0][j] += s.eps * u[0] * u[0];
    u2[1][j] += s.eps * u[1] * u[1];
    u2[2][j] += s.eps * u[2] * u[2];
    u2[3][j] += s.eps * u[0] * u[1];
    u2[4][j] += s.eps * u[0] * u[2];
    u2[5][j] += s.eps * u[1] * u[2];
  }
  stats_.partial_cells = long(cells_.size());
  lattice_.set_partial_cells(&cells_);
}

// The covered cells in padded-index order (the lattice then sweeps a
// particle's cells of one row as one run, partial_cells.h), with their
// summed fractions: the particles' row spans sorted by row (counting sort)
// and by start within a row, and the cells of their union visited once;
// then each share learns its cell's entry.
void PartiallySaturatedCoupling::list_cells_in_index_order() {
  const std::size_t rows = std::size_t(grid_.ny) * std::size_t(grid_.nz);
  span_start_.assign(rows + 1, 0);
  for (const RowSpan& sp : spans_) ++span_start_[std::size_t(sp.row) + 1];
  for (std::size_t r = 0; r < rows; ++r) span_start_[r + 1] += span_start_[r];
  sorted_spans_.resize(spans_.size());
  {
    std::vector<std::size_t>& next = span_next_;
    next.assign(span_start_.begin(), span_start_.end() - 1);
    for (const RowSpan& sp : spans_) sorted_spans_[next[std::size_t(sp.row)]++] = sp;
  }
  for (std::size_t r = 0; r < rows; ++r) {
    RowSpan* first = sorted_spans_.data() + span_start_[r];
    RowSpan* last = sorted_spans_.data() + span_start_[r + 1];
    if (first == last) continue;
    for (RowSpan* i = first + 1; i < last; ++i)  // insertion sort by start: a handful per row
      for (RowSpan* j = i; j > first && j->lo < (j - 1)->lo; --j) std::swap(*j, *(j - 1));
    const std::int64_t base = grid_.index(0, int(r % std::size_t(grid_.ny)), int(r / std::size_t(grid_.ny)));
    int done = first->lo - 1;  // the cells up to here were visited
    for (const RowSpan* sp = first; sp < last; ++sp)
      for (int x = std::max(sp->lo, done + 1); x <= sp->hi; ++x) {
        done = x;
        double& eps = eps_sum_[std::size_t(base + x)];
        if (eps <= 0.0) continue;
        cell_slot_[std::size_t(base + x)] = std::int32_t(cells_.size());
        cells_.cell.push_back(base + x);
        cell_eps_.push_back(eps);
        eps = 0.0;
      }
  }
  for (Share& s : shares_) s.cell = cell_slot_[std::size_t(s.padded)];
}

const std::vector<HydroLoad>& PartiallySaturatedCoupling::collect() {
  loads_.assign(particles_.size(), HydroLoad{});
  for (const Share& s : shares_) {
    const std::size_t j = std::size_t(s.cell);
    const double rho = cells_.rho[j];
    std::array<double, 3> f;
    for (int a = 0; a < 3; ++a)
      f[std::size_t(a)] = s.eps * (cells_.momentum[std::size_t(a)][j] - rho * s.velocity[std::size_t(a)]);
    add_load(loads_[std::size_t(s.particle)], s.arm.data(), f);
  }
  return loads_;
}

}  // namespace lbm
