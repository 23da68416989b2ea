// Particle mapping, cell transitions and boundary links (steps 1-2 of an LBM
// step, see particles.h).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "lbm/pair_search.h"
#include "lbm/particles.h"
#include "momentum_exchange.h"

namespace lbm {

namespace {
// Force f applied at lever arm r from the centre: force and torque r x f.
void add_load(HydroLoad& load, const double r[3], const std::array<double, 3>& f) {
  for (int a = 0; a < 3; ++a) load.force[a] += f[a];
  load.torque[0] += r[1] * f[2] - r[2] * f[1];
  load.torque[1] += r[2] * f[0] - r[0] * f[2];
  load.torque[2] += r[0] * f[1] - r[1] * f[0];
}
}  // namespace

ParticleCoupling::ParticleCoupling(Lattice& lattice, CouplingOptions options)
    : lattice_(lattice),
      options_(options),
      grid_(lattice.grid()),
      dim_(lattice.config().stencil == Stencil::D2Q9 ? 2 : 3),
      q_(lattice.q()),
      owner_(std::size_t(grid_.cells), -1),
      previous_owner_(std::size_t(grid_.cells), -1) {
  for (int i = 0; i < q_; ++i) {
    c_[std::size_t(i)] = lattice.velocity(i);
    w_[std::size_t(i)] = lattice.weight(i);
    offset_[std::size_t(i)] = grid_.offset(c_[std::size_t(i)]);
  }
}

// Cells whose centres can lie inside p, clipped to the interior plus, across
// mirrored faces (periodic, or another block), the ghost layer (where links
// to images start and end).
ParticleCoupling::CellBox ParticleCoupling::bounding_box(const Particle& p, bool with_ghosts) const {
  CellBox b;
  const int n[3] = {grid_.nx, grid_.ny, grid_.nz};
  for (int a = 0; a < 3; ++a) {
    if (a == 2 && dim_ == 2) {
      b.lo[a] = b.hi[a] = 0;
      continue;
    }
    const bool ghost_lo = with_ghosts && lattice_.face_is_ghosted(2 * a);
    const bool ghost_hi = with_ghosts && lattice_.face_is_ghosted(2 * a + 1);
    b.lo[a] = std::max(int(std::floor(p.x[a] - p.radius - 0.5)), ghost_lo ? -1 : 0);
    b.hi[a] = std::min(int(std::ceil(p.x[a] + p.radius - 0.5)), ghost_hi ? n[a] : n[a] - 1);
  }
  return b;
}

// Of two overlapping particles, the one whose surface is farther from the
// cell centre (relative to its radius) covers it; ties go to the smaller
// tag. The rule depends on geometry only, not on list order, so every block
// and every image agrees on the owner of a cell.
bool ParticleCoupling::covers_first(const Particle& p, const Particle& q, int x, int y, int z) const {
  const std::array<double, 3> c = cell_centre(x, y, z);
  double dp = 0.0, dq = 0.0;
  for (int a = 0; a < dim_; ++a) {
    dp += (c[a] - p.x[a]) * (c[a] - p.x[a]);
    dq += (c[a] - q.x[a]) * (c[a] - q.x[a]);
  }
  dp /= p.radius * p.radius;
  dq /= q.radius * q.radius;
  if (dp != dq) return dp < dq;
  return p.tag < q.tag;
}

// Momentum a cell of populations f carries into (covering) or out of
// (uncovering, with the sign reversed) the particle p at `at`. Standard
// exchange: all of it, sum_i f_i c_i, so that fluid and particles together
// conserve momentum exactly. Galilean-invariant exchange: its part relative
// to the surface velocity u_s there, sum_i f_i c_i - rho u_s, the same frame
// as that exchange's links. Each convention is consistent only with its own
// links: the absolute transitions of a rotating particle moving at U across
// the lattice add about rho A omega U (their continuum limit, rho times the
// integral of (omega x r)(U . n) over the surface), which the standard links
// cancel on average and the Galilean links already contain; mixed, the lift
// in a channel came out 10 times too large. The relative transitions are
// small (the fluid at the surface moves with it), so the part of them that
// depends on where the particle sits within its cell, which pins a free
// particle near its equilibrium, is small as well (validation/README.md, A3).
// The first map() covers every footprint at once: that is the start of the
// run, not a surface sweeping through fluid, so there each particle takes
// the covered fluid's whole momentum in both conventions (a particle started
// with the velocity of the fluid around it would otherwise not get it, and
// one started faster than the fluid would lose rho A (v - u)), measured in
// the frame the particles started in (CouplingOptions::start_frame_velocity).
std::array<double, 3> ParticleCoupling::transition_momentum(const double* f, const Particle& p,
                                                            const std::array<double, 3>& at,
                                                            bool relative_allowed) const {
  std::array<double, 3> momentum{0, 0, 0};
  double rho = 0.0;
  for (int i = 0; i < q_; ++i) {
    rho += f[i];
    for (int a = 0; a < 3; ++a) momentum[a] += f[i] * c_[std::size_t(i)][std::size_t(a)];
  }
  if (relative_allowed && options_.exchange == MomentumExchange::GalileanInvariant) {
    const std::array<double, 3> u_s = surface_velocity(p, at);
    for (int a = 0; a < 3; ++a) momentum[a] -= rho * u_s[a];
  }
  if (!relative_allowed)  // the first cover, in the particles' starting frame
    for (int a = 0; a < 3; ++a) momentum[a] += rho * options_.start_frame_velocity[std::size_t(a)];
  return momentum;
}

void ParticleCoupling::add_impulse(int k, const std::array<double, 3>& at,
                                   const std::array<double, 3>& impulse) {
  const Particle& p = particles_[std::size_t(k)];
  const double r[3] = {at[0] - p.x[0], at[1] - p.x[1], dim_ == 3 ? at[2] - p.x[2] : 0.0};
  add_load(transition_loads_[std::size_t(k)], r, impulse);
}

int ParticleCoupling::owner(int x, int y, int z) const { return owner_[std::size_t(grid_.index(x, y, z))]; }

void ParticleCoupling::map(const std::vector<Particle>& particles) {
  // The previous step's ownership becomes "previous"; the array of two steps
  // ago is cleared through its cell list and reused.
  std::swap(owner_, previous_owner_);
  std::swap(covered_, previous_covered_);
  for (std::int64_t c : covered_) owner_[std::size_t(c)] = -1;
  covered_.clear();
  previous_tags_.clear();
  for (const Particle& p : particles_) previous_tags_.push_back(p.tag);
  particles_ = particles;
  transition_loads_.assign(particles_.size(), HydroLoad{});
  stats_ = CouplingStats{};

  cover_cells(particles_);
  apply_transitions(particles_);
  mapped_before_ = true;
  build_links(particles_);
  lattice_.set_moving_links(&links_);
}

void ParticleCoupling::cover_cells(const std::vector<Particle>& particles) {
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const Particle& p = particles[k];
    const CellBox b = bounding_box(p, true);
    for (int z = b.lo[2]; z <= b.hi[2]; ++z)
      for (int y = b.lo[1]; y <= b.hi[1]; ++y)
        for (int x = b.lo[0]; x <= b.hi[0]; ++x) {
          if (!inside(p, x, y, z)) continue;
          const std::int64_t c = grid_.index(x, y, z);
          std::int32_t& owner = owner_[std::size_t(c)];
          if (owner >= 0) {  // overlapping particles
            if (covers_first(p, particles[std::size_t(owner)], x, y, z)) owner = std::int32_t(k);
            continue;
          }
          owner = std::int32_t(k);
          covered_.push_back(c);
          if (grid_.interior(x, y, z)) ++stats_.covered_cells;
        }
  }
  cover_trapped_cells(particles);
}

// A fluid cell whose every neighbour is solid (between a particle and a
// wall, or between touching particles) exchanges nothing with the rest of
// the fluid; its moving-boundary terms then change its mass step after step
// until it blows up. Such cells are covered by the nearest particle.
void ParticleCoupling::cover_trapped_cells(const std::vector<Particle>& particles) {
  const int Q = q_;
  const CellFlag* flags = lattice_.flag_data();
  // Ghost cells count too: their owner comes from the images, their wall
  // flag from the faces.
  auto solid = [&](std::int64_t n) {
    return owner_[std::size_t(n)] >= 0 || flags[n] == CellFlag::Wall || flags[n] == CellFlag::MovingWall;
  };
  // A cell outside one sphere or disk cannot have all its neighbours inside
  // it (it lies between two opposite neighbours, and the body is convex),
  // so a trapped cell touches two bodies: only particles within a few cells
  // of another particle or of a wall are searched. Their surfaces are then
  // at most 2 sqrt 2 apart; the margin of 4 also covers a trapped cell that
  // makes its neighbour trapped.
  const double margin = 4.0;
  std::vector<char> near(particles.size(), 0);
  std::vector<std::array<double, 3>> centres;
  double rmax = 0.0;
  for (const Particle& p : particles) {
    centres.push_back(p.x);
    rmax = std::max(rmax, p.radius);
  }
  lbm::any_pair_within(centres, 2.0 * rmax + margin, dim_, [&](std::size_t i, std::size_t j) {
    double d2 = 0.0;
    for (int a = 0; a < dim_; ++a) d2 += (centres[i][a] - centres[j][a]) * (centres[i][a] - centres[j][a]);
    const double reach = particles[i].radius + particles[j].radius + margin;
    if (d2 < reach * reach) near[i] = near[j] = 1;
    return false;
  });
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const Particle& p = particles[k];
    if (!near[k] && !wall_near(bounding_box(p, false), int(std::ceil(margin)))) continue;
    CellBox b = bounding_box(p, false);
    for (int a = 0; a < dim_; ++a) {
      const int n = a == 0 ? grid_.nx : a == 1 ? grid_.ny : grid_.nz;
      b.lo[a] = std::max(b.lo[a] - 1, 0);
      b.hi[a] = std::min(b.hi[a] + 1, n - 1);
    }
    for (int z = b.lo[2]; z <= b.hi[2]; ++z)
      for (int y = b.lo[1]; y <= b.hi[1]; ++y) {
        const std::int64_t row = grid_.index(0, y, z);
        for (int x = b.lo[0]; x <= b.hi[0]; ++x) {
          const std::int64_t c = row + x;
          if (solid(c)) continue;
          bool trapped = true;
          for (int i = 1; i < Q && trapped; ++i) trapped = solid(c + offset_[std::size_t(i)]);
          if (!trapped) continue;
          // The nearest of the particles around it takes it (by the same
          // geometric rule as overlaps, so the choice does not depend on
          // which particle's box found the cell first).
          std::int32_t best = -1;
          for (int i = 1; i < Q; ++i) {
            const std::int32_t o = owner_[std::size_t(c + offset_[std::size_t(i)])];
            if (o >= 0 && (best < 0 || covers_first(particles[std::size_t(o)], particles[std::size_t(best)], x, y, z)))
              best = o;
          }
          owner_[std::size_t(c)] = best >= 0 ? best : std::int32_t(k);
          covered_.push_back(c);
          ++stats_.trapped_cells;
          ++stats_.covered_cells;  // the loop runs over interior cells only
        }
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
    owner_[std::size_t(c)] = -2;  // marks "refill pending" for the neighbour averages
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
  for (std::int64_t c : uncovered) owner_[std::size_t(c)] = -1;
}

// Fraction q of the link from the fluid cell centre `from` along c where it
// enters the particle: the smaller root of |from + q c - x_p| = r. A cell
// covered as trapped (its centre outside) or round-off can leave no root in
// (0, 1]: such links stay half-way.
double ParticleCoupling::crossing(const Particle& p, const std::array<double, 3>& from,
                                  const std::array<int, 3>& c) const {
  double a = 0.0, b = 0.0, e = -p.radius * p.radius;
  for (int k = 0; k < dim_; ++k) {
    const double d = from[k] - p.x[k];
    a += double(c[k] * c[k]);
    b += 2.0 * c[k] * d;
    e += d * d;
  }
  const double disc = b * b - 4.0 * a * e;
  if (e <= 0.0 || disc < 0.0) return 0.5;
  const double q = (-b - std::sqrt(disc)) / (2.0 * a);
  return q > 0.0 && q <= 1.0 ? q : 0.5;
}

// How many whole cells lie between the cell and the block's nearest face
// (0 for a cell on the face, capped at 2): its neighbours up to that many
// steps away are interior cells.
int ParticleCoupling::cell_depth(int x, int y, int z) const {
  const int n[3] = {grid_.nx, grid_.ny, grid_.nz}, at[3] = {x, y, z};
  int depth = 2;
  for (int a = 0; a < dim_; ++a) depth = std::min({depth, at[a], n[a] - 1 - at[a]});
  return depth;
}

void ParticleCoupling::build_links(const std::vector<Particle>& particles) {
  links_.clear();
  link_owner_.clear();
  link_arm_.clear();
  const int Q = q_;
  const CellFlag* flags = lattice_.flag_data();
  const int n[3] = {grid_.nx, grid_.ny, grid_.nz};
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const Particle& p = particles[k];
    // Cells deeper than the longest lattice vector (sqrt 2) have no fluid
    // neighbour: skip them without looking.
    const double deep = std::max(0.0, p.radius - 1.5);
    const CellBox b = bounding_box(p, true);
    // A box two cells clear of the block's faces reaches no ghost cell with
    // its links or the cells behind them: no coordinate checks there.
    bool clear = true;
    for (int a = 0; a < dim_; ++a) clear = clear && b.lo[a] >= 2 && b.hi[a] <= n[a] - 3;
    for (int z = b.lo[2]; z <= b.hi[2]; ++z)
      for (int y = b.lo[1]; y <= b.hi[1]; ++y) {
        // The row's middle cells, well inside the deep core, are skipped
        // without a look (the margin of one cell keeps the d2 test below
        // the only judge of the cells near the core's edge).
        const double dy = y + 0.5 - p.x[1], dz = dim_ == 3 ? z + 0.5 - p.x[2] : 0.0;
        const double core2 = deep * deep - dy * dy - dz * dz;
        const double half = core2 > 0.0 ? std::sqrt(core2) - 1.0 : -1.0;
        const int skip_lo = half > 0.0 ? int(std::ceil(p.x[0] - 0.5 - half)) : b.hi[0] + 1;
        const int skip_hi = half > 0.0 ? int(std::floor(p.x[0] - 0.5 + half)) : b.hi[0];
        const std::int64_t row = grid_.index(0, y, z);
        for (int x = b.lo[0]; x <= b.hi[0]; ++x) {
          if (x == skip_lo) x = skip_hi + 1;
          if (x > b.hi[0]) break;
          const std::int64_t s = row + x;
          if (owner_[std::size_t(s)] != std::int32_t(k)) continue;
          const double dx = x + 0.5 - p.x[0];
          double d2 = dx * dx + dy * dy;
          if (dim_ == 3) d2 += dz * dz;
          if (d2 < deep * deep) continue;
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
            const std::array<double, 3> from = {fx + 0.5, fy + 0.5, dim_ == 3 ? fz + 0.5 : 0.0};
            const double q = options_.boundary == ParticleBoundary::Linear ? crossing(p, from, ci) : 0.5;
            const std::array<double, 3> at = {from[0] + q * ci[0], from[1] + q * ci[1],
                                              dim_ == 3 ? from[2] + q * ci[2] : 0.0};
            // Filled in place: a temporary MovingLink copied in with wide
            // loads stalled on its own narrow stores (a quarter of this loop).
            MovingLink& link = links_.emplace_back();
            link.cell = f;
            link.dir = i;
            link.velocity = surface_velocity(p, at);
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
            link_owner_.push_back(std::int32_t(k));
            link_arm_.push_back({at[0] - p.x[0], at[1] - p.x[1], dim_ == 3 ? at[2] - p.x[2] : 0.0});
          }
        }
      }
  }
  stats_.links = long(links_.size());
}

const std::vector<HydroLoad>& ParticleCoupling::collect() {
  loads_ = transition_loads_;
  // Gauge pressure (CouplingOptions::gauge_pressure): the populations are
  // measured from the rest state w_i rho_0 (rho_0 = 1) before the exchange.
  const double gauge = options_.gauge_pressure ? 1.0 : 0.0;
  for (std::size_t l = 0; l < links_.size(); ++l) {
    const MovingLink& link = links_[l];
    const std::size_t i = std::size_t(link.dir);
    const double r = gauge * w_[i];
    const std::array<double, 3> dF =
        link_force(options_.exchange, c_[i], link.velocity, link.f_out - r, link.f_in - r);
    add_load(loads_[std::size_t(link_owner_[l])], link_arm_[l].data(), dF);
  }
  return loads_;
}

}  // namespace lbm
