// Resolved particles as moving boundaries (Ladd 1994; Aidun, Lu & Ding 1998).
//
// Each LBM step, in order:
//   coupling.map(particles);   // 1. cells whose centre lies in a particle
//                              //    become Obstacle, found through each
//                              //    particle's bounding box only;
//                              // 2. cell transitions: a covered cell's fluid
//                              //    momentum goes to its particle, an
//                              //    uncovered cell is refilled and that
//                              //    momentum is taken from the particle;
//                              //    the boundary links are listed per particle
//   lattice.step();            // 3.-4. collide, stream, moving bounce-back
//   coupling.collect();        // 5. force and torque per particle: momentum
//                              //    exchange on its links plus transitions
//
// Particles are given in lattice units: positions with cell centres at
// i + 1/2, velocities in cells per step. A particle near a periodic face (or,
// under MPI, a rank face) must be passed once per image, each with its own
// position; every entry gets its own load, and the caller sums the loads of
// a particle's images (LIGGGHTS does that by reverse communication;
// periodic_images() and sum_loads_by_tag() do it for standalone programs).
// In 2D (D2Q9) particles are disks: z is ignored.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "lbm/lattice.h"

namespace lbm {

struct Particle {
  std::int64_t tag = 0;  // identity across steps; images share it
  std::array<double, 3> x{0, 0, 0};
  std::array<double, 3> v{0, 0, 0};
  std::array<double, 3> omega{0, 0, 0};
  double radius = 0.0;
};

// The rigid-body velocity v + omega x r of particle p at the lever arm r
// (a point minus its centre): the bounce-back links' surface velocity and
// the partially saturated cells' solid velocity.
inline std::array<double, 3> rigid_velocity(const Particle& p, const double r[3]) {
  return {p.v[0] + p.omega[1] * r[2] - p.omega[2] * r[1],
          p.v[1] + p.omega[2] * r[0] - p.omega[0] * r[2],
          p.v[2] + p.omega[0] * r[1] - p.omega[1] * r[0]};
}

// Hydrodynamic impulse of one LBM step (= force in lattice units) and torque
// about the particle centre.
struct HydroLoad {
  std::array<double, 3> force{0, 0, 0};
  std::array<double, 3> torque{0, 0, 0};
};

// How a newly uncovered cell is refilled.
//  Equilibrium: f_eq(rho_n, u_s), with rho_n the mean density of its fluid
//    neighbours and u_s the particle's surface velocity at the cell centre.
//  EquilibriumNonEquilibrium: the same equilibrium plus the non-equilibrium
//    part of the fluid neighbour closest to the outward normal (Caiazzo 2008),
//    which keeps the local stress and reduces the force jump.
enum class RefillMethod { Equilibrium, EquilibriumNonEquilibrium };

// How link populations and cell transitions become a force.
//  Standard (Ladd 1994): dF = c_i (f_out + f_in); a covered or refilled cell
//    trades all its momentum with the particle (Aidun, Lu & Ding 1998), so
//    fluid and particles conserve momentum exactly.
//  GalileanInvariant (Wen et al. 2014): dF = (c_i - u_b) f_out + (c_i + u_b) f_in,
//    and a transition trades the cell's momentum relative to the surface,
//    sum f_i c_i - rho u_s. Measured in the frame of the moving surface, the
//    force no longer depends on where a particle sits within its cell as it
//    crosses the lattice (the cause of pinning); momentum is conserved on
//    average, not step by step.
enum class MomentumExchange { Standard, GalileanInvariant };

// Where a particle's surface sits on its boundary links.
//  HalfWay (Ladd 1994): in the middle of every link, a staircase of the
//    cells whose centres are inside.
//  Linear: where the sphere or disk crosses the link, the returning
//    population interpolated linearly (Bouzidi, Firdaouss & Lallemand 2001;
//    lattice.h, MovingLink); the surface moves smoothly as the particle
//    crosses the lattice. Links whose second fluid cell lies across a
//    periodic or block face fall back to half-way, so results depend
//    slightly on the rank grid.
enum class ParticleBoundary { HalfWay, Linear };

struct CouplingOptions {
  RefillMethod refill = RefillMethod::Equilibrium;
  MomentumExchange exchange = MomentumExchange::Standard;
  // Link forces measured against the reference pressure: each link's
  // momentum exchange less the share of the fluid at rest, 2 w_i rho_0 c_i
  // (rho_0 = 1). The rest pressure rho_0 c_s^2 sums to zero over a body's
  // links only when fluid surrounds it completely; where solid cells of two
  // bodies (or of a body and a wall) are lattice neighbours the links
  // between them are missing and it pushes the bodies together with
  // 2 w_i rho_0 per missing link (rho_0 c_s^2 = 1/3 per cell of a flat
  // contact), hundreds of times the hydrodynamic force of a slow particle.
  // Unchanged for a body with fluid all around; equal and opposite between
  // two bodies, so momentum is conserved. Off only for comparison.
  bool gauge_pressure = true;
  ParticleBoundary boundary = ParticleBoundary::HalfWay;
  // Velocity of the lattice through the frame the particles were started in
  // (lattice units; fix lb/mbb's frame_velocity). The first map() hands
  // each particle the momentum of the fluid it covers as that frame sees
  // it, sum_i f_i c_i + rho U: a particle started at rest there takes the
  // velocity of the fluid around it whatever frame the lattice runs in.
  std::array<double, 3> start_frame_velocity{0.0, 0.0, 0.0};
};

struct CouplingStats {
  long links = 0;
  long covered_cells = 0;    // solid cells this step
  long newly_covered = 0;
  long newly_uncovered = 0;
  long trapped_cells = 0;    // fluid cells with no fluid neighbour, covered too
};

// What a driver needs of a particle-fluid coupling, whichever the method:
// this one (bounce-back on the particles' links) or the partially saturated
// cells of psm_coupling.h.
class ResolvedCoupling {
 public:
  virtual ~ResolvedCoupling() = default;
  // Before lattice.step(): the particles at their current positions and
  // velocities. The loads of collect() refer to this list, in this order.
  virtual void map(const std::vector<Particle>& particles) = 0;
  // After lattice.step(): one load per particle passed to map().
  virtual const std::vector<HydroLoad>& collect() = 0;
};

class ParticleCoupling final : public ResolvedCoupling {
 public:
  ParticleCoupling(Lattice& lattice, CouplingOptions options = {});

  // Steps 1 and 2 for the particles at their current positions and
  // velocities. The loads of collect() refer to this list, in this order.
  void map(const std::vector<Particle>& particles) override;
  // Step 5, after lattice.step(): one load per particle passed to map().
  const std::vector<HydroLoad>& collect() override;

  const CouplingStats& stats() const { return stats_; }
  const CouplingOptions& options() const { return options_; }
  // Index into the last map() list of the particle covering a cell, or -1.
  int owner(int x, int y, int z = 0) const;

  // The coupling's memory between steps, for checkpoints. The next map()
  // compares its cover with the last one: cells no longer covered are
  // refilled (and that momentum taken from the particle of the same tag that
  // left them). previous_cover_tags() gives, per interior cell of the block
  // (index x + nx * (y + ny * z)), the tag of the particle that the last
  // map() let cover it, or -1. restore_previous_cover() on a new coupling of
  // a restored lattice (Obstacle flags included) makes its first map()
  // uncover and refill exactly as the uninterrupted run's next map() would.
  // The tags do not depend on the block layout, so a run may restart on
  // another number of ranks.
  std::vector<std::int64_t> previous_cover_tags() const;
  void restore_previous_cover(const std::vector<std::int64_t>& tags);

 private:
  struct CellBox {
    int lo[3], hi[3];
  };
  CellBox bounding_box(const Particle& p, bool with_ghosts) const;
  bool covers_first(const Particle& p, const Particle& q, int x, int y, int z) const;
  // Called per cell and per link of every particle: defined here, so that
  // they inline into the mapping loops of every file that uses them.
  std::array<double, 3> cell_centre(int x, int y, int z) const {
    return {x + 0.5, y + 0.5, dim_ == 3 ? z + 0.5 : 0.0};
  }
  double centre_distance2(const Particle& p, int x, int y, int z) const {
    const double dx = x + 0.5 - p.x[0], dy = y + 0.5 - p.x[1], dz = dim_ == 3 ? z + 0.5 - p.x[2] : 0.0;
    return dx * dx + dy * dy + dz * dz;
  }
  std::array<double, 3> surface_velocity(const Particle& p, const std::array<double, 3>& at) const {
    const double r[3] = {at[0] - p.x[0], at[1] - p.x[1], dim_ == 3 ? at[2] - p.x[2] : 0.0};
    return rigid_velocity(p, r);
  }

  void cover_cells(const std::vector<Particle>& particles);
  template <int D>
  void cover_cells_in(const std::vector<Particle>& particles);
  void cover_trapped_cells(const std::vector<Particle>& particles);
  void cover_if_trapped(const std::vector<Particle>& particles, std::int64_t c, int x, int y, int z,
                        std::int32_t fallback);
  bool wall_near(CellBox box, int margin) const;
  int cell_depth(int x, int y, int z) const;
  void apply_transitions(const std::vector<Particle>& particles);
  void mirror_neighbour_state(bool needed);
  void refill(std::int64_t cell, int k);  // k = -1: the particle is gone
  void build_links(const std::vector<Particle>& particles);
  // The links of particles [k0, k1), appended to `out` in cell order.
  struct LinkList {
    std::vector<MovingLink> links;
    std::vector<std::int32_t> owner;
    // Lever arm of each link: its boundary point (the midpoint, Ladd's
    // boundary node, or with the linear boundary where the surface crosses
    // it) minus the owner's centre, set when the link is built.
    std::vector<std::array<double, 3>> arm;
    void clear() {
      links.clear();
      owner.clear();
      arm.clear();
    }
  };
  void build_links_of(const std::vector<Particle>& particles, std::size_t k0, std::size_t k1, LinkList& out) const;
  template <int D>
  void build_links_in(const std::vector<Particle>& particles, std::size_t k0, std::size_t k1, LinkList& out) const;
  void add_impulse(int k, const std::array<double, 3>& at, const std::array<double, 3>& impulse);
  // Momentum of populations f that a covered or refilled cell at `at` trades
  // with p, in the frame of the momentum exchange if relative_allowed (not
  // on the first map(); particle_mapping.cpp).
  std::array<double, 3> transition_momentum(const double* f, const Particle& p,
                                            const std::array<double, 3>& at, bool relative_allowed) const;

  Lattice& lattice_;
  CouplingOptions options_;
  const PaddedGrid& grid_;
  int dim_;
  // The lattice's directions and weights, read once: the per-cell and
  // per-link loops use them without a virtual call each.
  int q_;
  std::array<std::array<int, 3>, 32> c_{};
  std::array<double, 32> w_{};
  std::array<std::int64_t, 32> offset_{};  // padded-index step of each direction
  // The state of a cell is its lattice flag (CellFlag) together with
  // owner_[padded cell]:
  //   fluid             Fluid     kNoOwner
  //   covered by k      Obstacle  k >= 0, the index into particles_ of the
  //                               covering particle (also a ghost cell
  //                               covered by an image)
  //   refill pending    Fluid     kRefillPending: uncovered in this map(),
  //                               not refilled yet, so that refills average
  //                               only over fluid that was fluid before
  //   wall              Wall or MovingWall, kNoOwner
  // previous_owner_ is the same for the last map(), whose particle list
  // previous_tags_ names.
  static constexpr std::int32_t kNoOwner = -1, kRefillPending = -2;
  std::vector<std::int32_t> owner_, previous_owner_;
  std::vector<std::int64_t> covered_, previous_covered_;  // padded indices
  std::vector<std::int64_t> previous_tags_;
  bool mapped_before_ = false;  // false until the first map() (or a restore)
  std::vector<Particle> particles_;
  // The cells of each particle's surface shell (inside it, less than the
  // longest lattice vector from its surface), in cell order: of this step's
  // particle k, shell_[shell_begin_[k]] to shell_[shell_begin_[k + 1] - 1].
  struct ShellCell {
    std::int64_t index;  // padded
    int x, y, z;
  };
  std::vector<ShellCell> shell_;
  std::vector<std::size_t> shell_begin_;
  // Where cover_trapped_cells() searches this step (cell_cover.cpp): a box,
  // and the pair of particles whose lens it holds (other = -1: a particle
  // near a wall, its whole box); a trapped cell with no particle neighbour
  // goes to `fallback`.
  struct TrappedRegion {
    CellBox box;
    std::int32_t fallback, other;
  };
  std::vector<TrappedRegion> trapped_regions_;
  std::vector<std::array<double, 3>> trapped_centres_;
  // This step's links, particle after particle. With threads, particles
  // are dealt to them in contiguous ranges: the first thread's links go
  // straight here, the others' to side lists appended in order, so the list
  // is the same for any number of threads; link_range_ holds where each
  // thread's links begin (the ranges collect() sums over).
  LinkList links_;
  std::vector<LinkList> side_links_;
  std::vector<std::size_t> link_range_{0, 0};
  int threads_ = 1;
  // Loads of the cell transitions (known when mapping), and the step's.
  std::vector<HydroLoad> transition_loads_, loads_;
  // Per mirrored ghost cell, what refills and interpolated links need of its
  // image (see mirror_neighbour_state), mirror_width_ values each; the first
  // says whether the image is fluid.
  enum class MirroredCell { NotFluid = 0, UsableFluid = 1, RefilledFluid = 2 };
  bool mirrored_fluid(std::int64_t ghost) const {
    return lattice_.mirrored(ghost) &&
           neighbour_state_[std::size_t(ghost) * mirror_width_] != double(MirroredCell::NotFluid);
  }
  std::vector<double> neighbour_state_;
  int mirror_width_ = 2;
  CouplingStats stats_;
};

// Periodic images of particles that reach within `margin` cells of a periodic
// face of the lattice (margin >= radius + 1 covers every cell and link),
// along the periodic axes that `axes` selects (default: all). Each particle
// comes first, then its images; `source`, when given, receives the index in
// `particles` of every entry.
std::vector<Particle> periodic_images(const std::vector<Particle>& particles, const Lattice& lattice,
                                      const std::array<bool, 3>& axes = {true, true, true},
                                      std::vector<std::size_t>* source = nullptr);
// Sums per-entry loads onto one load per distinct tag, in order of first
// appearance, for a list made by periodic_images().
std::vector<HydroLoad> sum_loads_by_tag(const std::vector<Particle>& particles,
                                        const std::vector<HydroLoad>& loads);

}  // namespace lbm
