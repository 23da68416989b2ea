// The moving-boundary links of the particles: built after the cell
// transitions (one MovingLink per fluid cell and direction into a
// particle, with its surface velocity, crossing fraction and lever arm),
// applied by the lattice's link pass (link_passes.h, where the
// interpolated bounce-back is written), and turned into force and torque
// per particle by collect() with momentum_exchange.h.
#include <algorithm>
#include <cmath>

#include "lbm/particles.h"
#include "momentum_exchange.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace lbm {

namespace {

// Where the link from the fluid cell's centre `from` along c enters the
// particle: the smaller root q of |from + q c - x_p| = r. A cell covered as
// trapped (its centre outside) or round-off can leave no root in (0, 1]:
// such links stay half-way.
template <int D>
double crossing(const Particle& p, const double from[3], const std::array<int, 3>& c) {
  double a = 0.0, b = 0.0, e = -p.radius * p.radius;
  for (int k = 0; k < D; ++k) {
    const double d = from[k] - p.x[std::size_t(k)];
    a += double(c[std::size_t(k)] * c[std::size_t(k)]);
    b += 2.0 * c[std::size_t(k)] * d;
    e += d * d;
  }
  const double disc = b * b - 4.0 * a * e;
  if (e <= 0.0 || disc < 0.0) return 0.5;
  const double q = (-b - std::sqrt(disc)) / (2.0 * a);
  return q > 0.0 && q <= 1.0 ? q : 0.5;
}

}  // namespace

// How many whole cells lie between the cell and the block's nearest face
// (0 for a cell on the face, capped at 2): its neighbours up to that many
// steps away are interior cells.
int ParticleCoupling::cell_depth(int x, int y, int z) const {
  const int n[3] = {grid_.nx, grid_.ny, grid_.nz}, at[3] = {x, y, z};
  int depth = 2;
  for (int a = 0; a < dim_; ++a) depth = std::min({depth, at[a], n[a] - 1 - at[a]});
  return depth;
}

void ParticleCoupling::build_links_of(const std::vector<Particle>& particles, std::size_t k0, std::size_t k1,
                                      LinkList& out) const {
  if (dim_ == 2) build_links_in<2>(particles, k0, k1, out);
  else build_links_in<3>(particles, k0, k1, out);
}

// The lattice's dimension D known at compile time: the per-link loops over
// the axes unroll, and the third axis of a 2D lattice costs nothing.
template <int D>
void ParticleCoupling::build_links_in(const std::vector<Particle>& particles, std::size_t k0, std::size_t k1,
                                      LinkList& out) const {
  const int Q = q_;
  const bool linear = options_.boundary == ParticleBoundary::Linear;
  const CellFlag* flags = lattice_.flag_data();
  const int n[3] = {grid_.nx, grid_.ny, grid_.nz};
  for (std::size_t k = k0; k < k1; ++k) {
    const Particle& p = particles[k];
    const CellBox b = bounding_box(p, true);
    // A box two cells clear of the block's faces reaches no ghost cell with
    // its links or the cells behind them: no coordinate checks there.
    bool clear = true;
    for (int a = 0; a < D; ++a) clear = clear && b.lo[a] >= 2 && b.hi[a] <= n[a] - 3;
    // Only the cells of its surface shell can have a fluid neighbour
    // (cover_cells listed them, in cell order); of those, the ones another
    // particle took are not its own.
    for (std::size_t e = shell_begin_[k]; e < shell_begin_[k + 1]; ++e) {
      const ShellCell& cell = shell_[e];
      const std::int64_t s = cell.index;
      if (owner_[std::size_t(s)] != std::int32_t(k)) continue;
      const int x = cell.x, y = cell.y, z = cell.z;
      // In a box that is not clear, most cells still are: one and two
      // cells from every face, all their neighbours (and the cells
      // behind those) are interior, so only the outer two layers pay
      // for a check per direction.
      const int layers = clear ? 2 : cell_depth(x, y, z);
      for (int i = 1; i < Q; ++i) {
        const std::array<int, 3>& ci = c_[std::size_t(i)];
        if (layers < 1 && !grid_.interior(x - ci[0], y - ci[1], z - ci[2])) continue;
        const std::int64_t f = s - offset_[std::size_t(i)];
        if (flags[f] != CellFlag::Fluid) continue;
        const int fx = x - ci[0], fy = y - ci[1], fz = z - ci[2];
        // Ladd's boundary node: the middle of the link; with the linear
        // boundary, where the surface crosses it.
        const double from[3] = {fx + 0.5, fy + 0.5, D == 3 ? fz + 0.5 : 0.0};
        const double q = linear ? crossing<D>(p, from, ci) : 0.5;
        double arm[3] = {0.0, 0.0, 0.0};
        for (int a = 0; a < D; ++a) arm[a] = from[a] + q * ci[std::size_t(a)] - p.x[std::size_t(a)];
        // Filled in place: a temporary MovingLink copied in with wide
        // loads stalled on its own narrow stores (a quarter of this loop).
        MovingLink& link = out.links.emplace_back();
        link.cell = f;
        link.dir = i;
        link.velocity = rigid_velocity(p, arm);  // at the boundary point
        link.q = q;
        if (q < 0.5) {  // only q < 1/2 interpolates with the cell behind
          // Behind a cell at a periodic or rank face lies a ghost: its
          // image's fluid flag was mirrored this step, and the link pass
          // finds the population there in the ghost layer (link_passes.h),
          // so rank grids and periodic faces interpolate like the interior.
          const std::int64_t behind = f - offset_[std::size_t(i)];
          const bool fluid = layers >= 2 || grid_.interior(fx - ci[0], fy - ci[1], fz - ci[2])
                                 ? flags[behind] == CellFlag::Fluid
                                 : mirrored_fluid(behind);
          if (fluid) link.behind = behind;
        }
        out.owner.push_back(std::int32_t(k));
        out.arm.push_back({arm[0], arm[1], arm[2]});
      }
    }
  }
}

// Below a few hundred particles' worth of links a thread team costs more
// than it saves.
constexpr std::size_t kParticlesPerThread = 8;

void ParticleCoupling::build_links(const std::vector<Particle>& particles) {
  const std::size_t n = particles.size();
  const int teams = int(std::max<std::size_t>(1, std::min<std::size_t>(std::size_t(threads_), n / kParticlesPerThread)));
  links_.clear();
  link_range_.assign(std::size_t(teams) + 1, 0);
  if (teams == 1) {
    build_links_of(particles, 0, n, links_);
  } else {
    side_links_.resize(std::size_t(teams - 1));
#pragma omp parallel num_threads(teams)
    {
#ifdef _OPENMP
      const int t = omp_get_thread_num();
#else
      const int t = 0;
#endif
      LinkList& out = t == 0 ? links_ : side_links_[std::size_t(t - 1)];
      out.clear();
      build_links_of(particles, n * std::size_t(t) / std::size_t(teams), n * std::size_t(t + 1) / std::size_t(teams),
                     out);
    }
    link_range_[1] = links_.links.size();
    for (int t = 1; t < teams; ++t) {
      const LinkList& side = side_links_[std::size_t(t - 1)];
      links_.links.insert(links_.links.end(), side.links.begin(), side.links.end());
      links_.owner.insert(links_.owner.end(), side.owner.begin(), side.owner.end());
      links_.arm.insert(links_.arm.end(), side.arm.begin(), side.arm.end());
      link_range_[std::size_t(t) + 1] = links_.links.size();
    }
  }
  link_range_.back() = links_.links.size();
  stats_.links = long(links_.links.size());
}

const std::vector<HydroLoad>& ParticleCoupling::collect() {
  loads_ = transition_loads_;
  // Gauge pressure (CouplingOptions::gauge_pressure): the populations are
  // measured from the rest state w_i rho_0 (rho_0 = 1) before the exchange.
  const double gauge = options_.gauge_pressure ? 1.0 : 0.0;
  // Each thread's range of links belongs to its own particles.
  const int teams = int(link_range_.size()) - 1;
#pragma omp parallel for schedule(static, 1) num_threads(teams) if (teams > 1)
  for (int t = 0; t < teams; ++t)
    for (std::size_t l = link_range_[std::size_t(t)]; l < link_range_[std::size_t(t) + 1]; ++l) {
      const MovingLink& link = links_.links[l];
      const std::size_t i = std::size_t(link.dir);
      const double r = gauge * w_[i];
      const std::array<double, 3> dF =
          link_force(options_.exchange, c_[i], link.velocity, link.f_out - r, link.f_in - r);
      add_load(loads_[std::size_t(links_.owner[l])], links_.arm[l].data(), dF);
    }
  return loads_;
}

}  // namespace lbm
