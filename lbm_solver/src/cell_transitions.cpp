// Cell transitions (step 2 of map(), particles.h): a cell a particle
// covers hands its momentum to it (Aidun, Lu & Ding 1998); a cell it
// leaves is refilled (equilibrium, or Caiazzo's equilibrium plus
// non-equilibrium, 2008) and that momentum is taken from it.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "lbm/equilibrium.h"
#include "lbm/particles.h"

namespace lbm {

void ParticleCoupling::apply_transitions(const std::vector<Particle>& particles) {
  const CellFlag* flags = lattice_.flag_data();
  double f[32];
  int x, y, z;
  // Covering (Aidun, Lu & Ding 1998): the fluid momentum of the cell goes to
  // the particle that covers it; with the Galilean-invariant exchange, the
  // momentum relative to the particle's surface there (transition_momentum).
  // Most covered cells were solid already: the flag is read first, and a
  // cell's coordinates (two integer divisions) only computed for the few
  // that change.
  for (std::int64_t c : covered_) {
    if (flags[c] != CellFlag::Fluid) continue;  // already solid (or a wall)
    grid_.coords(c, x, y, z);
    if (!grid_.interior(x, y, z)) continue;
    lattice_.read_cell(x, y, z, f);
    const int k = owner_[std::size_t(c)];
    const std::array<double, 3> at = cell_centre(x, y, z);
    add_impulse(k, at, transition_momentum(f, particles[std::size_t(k)], at, mapped_before_));
    lattice_.set_flag(x, y, z, CellFlag::Obstacle);
    ++stats_.newly_covered;
  }
  // Uncovering: all flags first, so that refills average fluid cells only.
  std::vector<std::int64_t> uncovered;
  for (std::int64_t c : previous_covered_) {
    if (owner_[std::size_t(c)] >= 0 || flags[c] != CellFlag::Obstacle) continue;
    grid_.coords(c, x, y, z);
    if (!grid_.interior(x, y, z)) continue;
    lattice_.set_flag(x, y, z, CellFlag::Fluid);
    owner_[std::size_t(c)] = kRefillPending;  // not averaged over by the other refills
    uncovered.push_back(c);
  }
  // In cell order: the refill impulses are summed in an order that does not
  // depend on how the previous cover was listed (a coupling restored from a
  // checkpoint lists it differently), so a restart repeats the sums bit for bit.
  std::sort(uncovered.begin(), uncovered.end());
  mirror_neighbour_state(!uncovered.empty());
  if (uncovered.empty()) return;
  std::unordered_multimap<std::int64_t, int> by_tag;
  for (std::size_t k = 0; k < particles.size(); ++k) by_tag.emplace(particles[k].tag, int(k));
  for (std::int64_t c : uncovered) {
    grid_.coords(c, x, y, z);
    // The particle that left the cell: the nearest current image of the
    // previous owner's tag.
    const std::int64_t tag = previous_tags_[std::size_t(previous_owner_[std::size_t(c)])];
    int best = -1;
    double best_d2 = 0.0;
    const std::array<double, 3> at = cell_centre(x, y, z);
    auto range = by_tag.equal_range(tag);
    for (auto it = range.first; it != range.second; ++it) {
      const Particle& p = particles[std::size_t(it->second)];
      double d2 = 0.0;
      for (int a = 0; a < dim_; ++a) d2 += (at[a] - p.x[a]) * (at[a] - p.x[a]);
      if (best < 0 || d2 < best_d2) {
        best = it->second;
        best_d2 = d2;
      }
    }
    refill(c, best);
    ++stats_.newly_uncovered;
  }
  for (std::int64_t c : uncovered) owner_[std::size_t(c)] = kNoOwner;
}

namespace {
// f_i^eq(rho, u) of a direction known at run time (equilibrium.h).
double equilibrium_at(const std::array<int, 3>& c, double w, double rho, const std::array<double, 3>& u) {
  return w + shifted_equilibrium_along<double>(c, w, rho - 1.0, u.data());
}
}  // namespace

// What a refill needs of the cells across mirrored faces (periodic, or
// another block): whether each is fluid and not being refilled itself, its
// density, and for eq_neq its velocity and populations, as seen by the block
// that owns it; the linear boundary's links ask whether a cell behind is
// fluid (refilled or not). v[0] is a MirroredCell. Collective under MPI, so every block calls it every step;
// one block skips it when nothing is refilled and no link interpolates.
void ParticleCoupling::mirror_neighbour_state(bool needed) {
  const bool distributed = lattice_.config().decomposition.active();
  if (!needed && options_.boundary != ParticleBoundary::Linear && !distributed) return;
  // One block without refills needs the fluid flags only (for the links);
  // under MPI the other block may refill next to this one's cells.
  const bool refill_state = needed || distributed;
  const int Q = q_;
  const bool with_f = options_.refill == RefillMethod::EquilibriumNonEquilibrium;
  mirror_width_ = with_f ? 5 + Q : 2;
  const CellFlag* flags = lattice_.flag_data();
  lattice_.mirror_to_ghosts(
      mirror_width_,
      [&](std::int64_t image, double* v) {
        const bool fluid = flags[image] == CellFlag::Fluid;
        const bool usable = fluid && owner_[std::size_t(image)] != kRefillPending;
        for (int j = 0; j < mirror_width_; ++j) v[j] = 0.0;
        v[0] = double(usable ? MirroredCell::UsableFluid : fluid ? MirroredCell::RefilledFluid : MirroredCell::NotFluid);
        if (!usable || !refill_state) return;
        int x, y, z;
        grid_.coords(image, x, y, z);
        const CellMoments m = lattice_.cell_moments(x, y, z);
        v[1] = m.rho;
        if (!with_f) return;
        for (int a = 0; a < 3; ++a) v[2 + a] = m.u[a];
        lattice_.read_cell(x, y, z, v + 5);
      },
      neighbour_state_);
}

void ParticleCoupling::refill(std::int64_t cell, int k) {
  const int Q = q_;
  const CellFlag* flags = lattice_.flag_data();
  int x, y, z;
  grid_.coords(cell, x, y, z);
  const std::array<double, 3> at = cell_centre(x, y, z);
  std::array<double, 3> u{0, 0, 0}, normal{0, 0, 0};
  if (k >= 0) {
    const Particle& p = particles_[std::size_t(k)];
    u = surface_velocity(p, at);
    for (int a = 0; a < dim_; ++a) normal[a] = at[a] - p.x[a];
  }
  // Mean density of the fluid neighbours (not those refilled in this pass);
  // the neighbour best aligned with the outward normal donates its
  // non-equilibrium part.
  double rho_sum = 0.0, best_align = -2.0;
  int n_fluid = 0, donor = -1;
  for (int i = 1; i < Q; ++i) {
    const std::array<int, 3>& c = c_[std::size_t(i)];
    const int nx = x + c[0], ny = y + c[1], nz = z + c[2];
    const std::int64_t n = grid_.index(nx, ny, nz);
    if (grid_.interior(nx, ny, nz)) {
      if (flags[n] != CellFlag::Fluid || owner_[std::size_t(n)] == kRefillPending) continue;
      rho_sum += lattice_.cell_moments(nx, ny, nz).rho;
    } else {
      if (!lattice_.mirrored(n) || neighbour_state_[std::size_t(n) * mirror_width_] != double(MirroredCell::UsableFluid)) continue;
      rho_sum += neighbour_state_[std::size_t(n) * mirror_width_ + 1];
    }
    ++n_fluid;
    const double len = std::sqrt(double(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]));
    const double align = (c[0] * normal[0] + c[1] * normal[1] + c[2] * normal[2]) / len;
    if (align > best_align) {
      best_align = align;
      donor = i;
    }
  }
  const double rho = n_fluid > 0 ? rho_sum / n_fluid : 1.0;
  double f[32];
  for (int i = 0; i < Q; ++i) f[i] = equilibrium_at(c_[std::size_t(i)], w_[std::size_t(i)], rho, u);
  if (options_.refill == RefillMethod::EquilibriumNonEquilibrium && donor > 0) {
    const std::array<int, 3>& c = c_[std::size_t(donor)];
    const int dx = x + c[0], dy = y + c[1], dz = z + c[2];
    double g[32];
    CellMoments m;
    if (grid_.interior(dx, dy, dz)) {
      lattice_.read_cell(dx, dy, dz, g);
      m = lattice_.cell_moments(dx, dy, dz);
    } else {
      const double* v = &neighbour_state_[std::size_t(grid_.index(dx, dy, dz)) * mirror_width_];
      m.rho = v[1];
      m.u = {v[2], v[3], v[4]};
      for (int i = 0; i < Q; ++i) g[i] = v[5 + i];
    }
    for (int i = 0; i < Q; ++i) f[i] += g[i] - equilibrium_at(c_[std::size_t(i)], w_[std::size_t(i)], m.rho, m.u);
  }
  lattice_.write_cell(x, y, z, f);
  if (k < 0) return;
  // The refilled fluid's momentum comes from the particle (for the
  // Galilean-invariant exchange, its part relative to the surface).
  std::array<double, 3> momentum = transition_momentum(f, particles_[std::size_t(k)], at, true);
  for (double& m : momentum) m = -m;
  add_impulse(k, at, momentum);
}

}  // namespace lbm
