// Refilling newly uncovered cells, and periodic images for standalone use.
#include <cmath>
#include <unordered_map>

#include "lbm/particles.h"

namespace lbm {

namespace {
double equilibrium_at(const Lattice& lat, int i, double rho, const std::array<double, 3>& u) {
  const std::array<int, 3>& c = lat.velocity(i);
  const double cu = c[0] * u[0] + c[1] * u[1] + c[2] * u[2];
  const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  return lat.weight(i) * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * uu);
}
}  // namespace

void ParticleCoupling::refill(std::int64_t cell, int k) {
  const int Q = lattice_.q();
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
    const std::array<int, 3>& c = lattice_.velocity(i);
    const int nx = x + c[0], ny = y + c[1], nz = z + c[2];
    if (!grid_.interior(nx, ny, nz)) continue;
    const std::int64_t n = grid_.index(nx, ny, nz);
    if (flags[n] != CellFlag::Fluid || owner_[std::size_t(n)] == -2) continue;
    rho_sum += lattice_.cell_moments(nx, ny, nz).rho;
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
  for (int i = 0; i < Q; ++i) f[i] = equilibrium_at(lattice_, i, rho, u);
  if (options_.refill == RefillMethod::EquilibriumNonEquilibrium && donor > 0) {
    const std::array<int, 3>& c = lattice_.velocity(donor);
    double g[32];
    lattice_.read_cell(x + c[0], y + c[1], z + c[2], g);
    const CellMoments m = lattice_.cell_moments(x + c[0], y + c[1], z + c[2]);
    for (int i = 0; i < Q; ++i) f[i] += g[i] - equilibrium_at(lattice_, i, m.rho, m.u);
  }
  lattice_.write_cell(x, y, z, f);
  if (k < 0) return;
  // The refilled fluid's momentum comes from the particle.
  std::array<double, 3> momentum{0, 0, 0};
  for (int i = 0; i < Q; ++i)
    for (int a = 0; a < 3; ++a) momentum[a] -= f[i] * lattice_.velocity(i)[a];
  add_impulse(k, at, momentum);
}

std::vector<Particle> periodic_images(const std::vector<Particle>& particles, const Lattice& lattice) {
  const Config& cfg = lattice.config();
  const int dim = cfg.stencil == Stencil::D2Q9 ? 2 : 3;
  const int n[3] = {cfg.nx, cfg.ny, cfg.nz};
  std::vector<Particle> out;
  for (const Particle& p : particles) {
    // Shifts per direction: 0 and, near a periodic face, -n or +n.
    std::vector<double> shifts[3];
    for (int a = 0; a < 3; ++a) {
      shifts[a].push_back(0.0);
      if (a >= dim || cfg.faces[2 * a].kind != FaceBoundary::Periodic) continue;
      const double reach = p.radius + 1.0;
      if (p.x[a] - reach < 0.0) shifts[a].push_back(n[a]);
      if (p.x[a] + reach > n[a]) shifts[a].push_back(-n[a]);
    }
    for (double sz : shifts[2])
      for (double sy : shifts[1])
        for (double sx : shifts[0]) {
          Particle q = p;
          q.x = {p.x[0] + sx, p.x[1] + sy, p.x[2] + sz};
          out.push_back(q);
        }
  }
  return out;
}

std::vector<HydroLoad> sum_loads_by_tag(const std::vector<Particle>& particles,
                                        const std::vector<HydroLoad>& loads) {
  std::vector<HydroLoad> out;
  std::unordered_map<std::int64_t, std::size_t> slot;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    auto it = slot.find(particles[k].tag);
    if (it == slot.end()) {
      it = slot.emplace(particles[k].tag, out.size()).first;
      out.push_back(HydroLoad{});
    }
    // Torques are about each image's own centre, which is the same point of
    // the particle, so they add like the forces.
    for (int a = 0; a < 3; ++a) {
      out[it->second].force[a] += loads[k].force[a];
      out[it->second].torque[a] += loads[k].torque[a];
    }
  }
  return out;
}

}  // namespace lbm
