// fix lb/mbb: the particle half of an LBM step and of every DEM step.
//
// LBM step (every `subcycle` DEM steps, end_of_step):
//   map_particles_to_lattice  owned and ghost atoms of the group -> lattice
//                             units -> lbm::ParticleCoupling::map (solid cells,
//                             momentum-conserving transitions, links)
//   step_lattice              (fix_lb_mbb.cpp)
//   collect_link_forces       momentum exchange per atom, in SI; ghost loads
//                             summed onto their owners (reverse communication)
//   hand_forces_to_dem        the held load (optionally averaged over two
//                             LBM steps) for the coming sub-cycle
// DEM step (post_force): held load + particle-wall lubrication (Eq. 21-22).
// The sub-cycle (contact time, adaptive choice, the single step's load):
// fix_lb_mbb_subcycle.cpp.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "fix_lb_mbb.h"
#include "group.h"
#include "memory.h"
#include "engine/engine.h"
#include "lbm/psm_coupling.h"
#include "text_format.h"
#include "update.h"

using namespace LAMMPS_NS;
using lbdem::format;

const lbm::ParticleCoupling *FixLbMbb::bounce_back_coupling() const
{
  return dynamic_cast<const lbm::ParticleCoupling *>(coupling_.get());
}

lbm::ParticleCoupling *FixLbMbb::bounce_back_coupling()
{
  return dynamic_cast<lbm::ParticleCoupling *>(coupling_.get());
}

void FixLbMbb::setup_particle_coupling()
{
  if (!atom->sphere_flag)
    fail(format("needs atom_style sphere (particles with radius, angular velocity and torque), the deck has "
                "atom_style %s",
                atom->atom_style));
  const bool bounce_back = options_.coupling == lbdem::LbMbbOptions::Coupling::BounceBack;
  if (bounce_back) {
    lbm::CouplingOptions coupling;
    coupling.refill = options_.refill;
    coupling.exchange = options_.exchange;
    coupling.gauge_pressure = options_.gauge_pressure;
    coupling.boundary = options_.particle_boundary;
    coupling.start_frame_velocity = frame_.velocity();  // the deck's frame
    coupling_ = std::make_unique<lbm::ParticleCoupling>(*lattice_, coupling);
  } else {
    coupling_ = std::make_unique<lbm::PartiallySaturatedCoupling>(*lattice_);
    if (!options_.bounce_back_keywords.empty()) {
      std::string given;
      for (const std::string &k : options_.bounce_back_keywords) given += (given.empty() ? "" : ", ") + k;
      warning("coupling psm: " + given + " belong" + (options_.bounce_back_keywords.size() == 1 ? "s" : "") +
              " to the bounce-back coupling (coupling mbb) and ha" +
              (options_.bounce_back_keywords.size() == 1 ? "s" : "ve") +
              " no effect: partially saturated cells have no links and no cell transitions");
    }
  }
  if (bounce_back && frame_.moving() && options_.exchange == lbm::MomentumExchange::Standard)
    warning("frame_velocity with exchange standard: cell transitions hand over the momentum of the cells as "
            "the moving lattice measures it, so the particles' motion depends on the frame (the standard "
            "exchange is not Galilean invariant); exchange galilean measures them relative to the surface");

  comm_forward = 6;  // v, omega of ghost atoms
  comm_reverse = 6;  // force, torque of ghost atoms
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  for (int i = 0; i < atom->nmax; ++i) set_arrays(i);

  const std::array<double, 3> lo{box_.lo[0], box_.lo[1], box_.lo[2]};
  const std::array<double, 3> hi{box_.hi[0], box_.hi[1], box_.hi[2]};
  walls_ = lbdem::lattice_wall_planes(geometry_.faces, lo, hi, geometry_.dimension);
  lubrication_.geometry =
      geometry_.dimension == 3 ? lbm::LubricationGeometry::Sphere : lbm::LubricationGeometry::Cylinder;
  lubrication_.cutoff = options_.lub_cutoff * geometry_.dx;
  lubrication_.min_gap = options_.lub_min_gap * geometry_.dx;
  lubrication_.length = geometry_.dx;  // a 2D disk is one cell deep
  mu_ = units_->rho_f() * units_->nu();
  setup_pair_list();
}

void FixLbMbb::set_arrays(int i)
{
  for (int c = 0; c < hydro_columns; ++c) hydro_[i][c] = 0.0;
  for (int c = 0; c < 9; ++c) ghost_motion_[i][c] = 0.0;
}

/* ----------------------------------------------------------------------
   checks
------------------------------------------------------------------------- */

// Smallest and largest particle radius of the group over all ranks
// (rmax = 0 when the group is empty).
void FixLbMbb::group_radius_range(double &rmin, double &rmax) const
{
  double extremes[2] = {0.0, -1e300};  // max radius, max of -radius
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) {
      extremes[0] = std::max(extremes[0], atom->radius[i]);
      extremes[1] = std::max(extremes[1], -atom->radius[i]);
    }
  MPI_Allreduce(MPI_IN_PLACE, extremes, 2, MPI_DOUBLE, MPI_MAX, world);
  rmax = extremes[0];
  rmin = -extremes[1];
}

void FixLbMbb::check_particles() const
{
  double rmin, rmax;
  group_radius_range(rmin, rmax);
  if (rmax <= 0.0) return;  // no particles: a pure fluid
  for (const lbdem::WallPlane &w : walls_) {
    const double gap = box_.hi[w.axis] - box_.lo[w.axis];
    if (2.0 * rmax >= gap)
      fail(format("a particle of diameter %g m does not fit between the walls %g m apart along %c",
                  2.0 * rmax, gap, "xyz"[w.axis]));
  }
  for (int a = 0; a < geometry_.dimension; ++a) {
    if (geometry_.faces[2 * a].kind != lbm::FaceBoundary::Periodic) continue;
    const double length = box_.hi[a] - box_.lo[a];
    if (2.0 * rmax >= length)
      fail(format("a particle of diameter %g m is wider than the periodic box along %c (%g m): it would overlap "
                  "its own image",
                  2.0 * rmax, "xyz"[a], length));
  }
  if (rmin < 1.5 * geometry_.dx)
    warning(format("the smallest particle radius is %g m = %.3g cells: fewer than 1.5 cells per radius "
                   "resolve neither its shape nor its drag",
                   rmin, rmin / geometry_.dx));
}

// A particle near a periodic face or a rank's subdomain face is seen through
// its ghost image: the ghost must exist wherever the particle covers a cell
// or ends a link of the block, that is within radius + 1.5 dx of the block's
// face, which lies up to dx / 2 beyond the subdomain's.
void FixLbMbb::check_ghost_cutoff() const
{
  double rmin, rmax;
  group_radius_range(rmin, rmax);
  if (rmax <= 0.0) return;
  for (int a = 0; a < geometry_.dimension; ++a) {
    const bool split = comm->procgrid[a] > 1;
    if (geometry_.faces[2 * a].kind != lbm::FaceBoundary::Periodic && !split) continue;
    const double needed = rmax + (split ? 2.0 : 1.5) * geometry_.dx;
    if (comm->cutghost[a] < needed)
      fail(format("the ghost-atom cut-off along %c is %g m, but images of particles are needed within "
                  "radius + %s dx = %g m of the %s: raise it with '%s'",
                  "xyz"[a], comm->cutghost[a], split ? "2" : "1.5", needed,
                  split ? "subdomain faces" : "periodic faces", lbdem::engine::ghost_cutoff_command(needed).c_str()));
  }
}

/* ----------------------------------------------------------------------
   LBM step
------------------------------------------------------------------------- */

void FixLbMbb::map_particles_to_lattice()
{
  comm->forward_comm_fix(this);  // ghost_motion_ <- owners' v, omega
  const int nlocal = atom->nlocal, nall = atom->nlocal + atom->nghost;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double dx = geometry_.dx, dt = units_->dt();
  particles_.clear();
  particle_atom_.clear();
  for (int i = 0; i < nall; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    lbm::Particle p;
    p.tag = atom->tag[i];
    p.radius = atom->radius[i] / dx;
    const double *vi = i < nlocal ? v[i] : ghost_motion_[i];
    const double *wi = i < nlocal ? omega[i] : ghost_motion_[i] + 3;
    for (int a = 0; a < 3; ++a) {
      const bool in_plane = a < geometry_.dimension;
      // lattice coordinates of this rank's block
      p.x[a] = in_plane ? (x[i][a] - geometry_.origin[a]) / dx - block_.offset[a] : 0.0;
      p.v[a] = in_plane ? vi[a] * dt / dx : 0.0;
      p.omega[a] = wi[a] * dt;
    }
    if (geometry_.dimension == 2) p.omega[0] = p.omega[1] = 0.0;
    particles_.push_back(p);
    particle_atom_.push_back(i);
  }
  if (frame_.moving()) move_particles_to_lattice_frame();
  check_particle_speeds();
  coupling_->map(particles_);
}

// A particle surface that crosses a large part of a cell per LBM step
// covers and uncovers cells faster than the fluid can follow (the moving
// boundary's velocity enters the links as a Mach number, like the fluid's):
// above the fluid's mach_limit the run stops, naming the particle.
void FixLbMbb::check_particle_speeds() const
{
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    const lbm::Particle &p = particles_[k];
    const double u = std::sqrt(p.v[0] * p.v[0] + p.v[1] * p.v[1] + p.v[2] * p.v[2]);
    if (!(lbdem::lattice_mach(u) <= options_.mach_limit)) {
      const int i = particle_atom_[k];
      fail_here(format("atom %ld moves %.4g cells per LBM step on the lattice (Mach %.3g > mach_limit %g) at "
                       "(%g, %g, %g) m before LBM step %ld: the moving boundary cannot follow; a shorter dt_LBM "
                       "(smaller tau or dt) or a slower particle",
                       long(atom->tag[i]), u, lbdem::lattice_mach(u), options_.mach_limit, atom->x[i][0],
                       atom->x[i][1], atom->x[i][2], lattice_->time() + 1));
    }
  }
}

// frame_velocity (lattice_frame.h): each particle once, moved onto the
// lattice, plus its images across the moving lattice's faces along the
// frame's axes (a block spans those axes); an image's load goes to its atom
// like a ghost's.
void FixLbMbb::move_particles_to_lattice_frame()
{
  // The particles are one sub-cycle ahead of the fluid: mapped before LBM
  // step n + 1, they stand where the DEM has taken them at time (n + 1)
  // dt_LBM, as the coming step's boundary.
  // A block spans the frame's axes (check_lattice_frame), so along them its
  // coordinates are the global ones that to_lattice wraps.
  const long step = lattice_->time() + 1;
  for (lbm::Particle &p : particles_) frame_.to_lattice(p, step);
  std::vector<lbm::Particle> once;
  std::vector<int> atom_of_once;
  for (std::size_t k : lbdem::one_copy_along_frame(particles_, frame_)) {
    once.push_back(particles_[k]);
    atom_of_once.push_back(particle_atom_[k]);
  }
  std::vector<std::size_t> source;
  particles_ = lbm::periodic_images(once, *lattice_, frame_.axes(), &source);
  particle_atom_.resize(particles_.size());
  for (std::size_t k = 0; k < particles_.size(); ++k) particle_atom_[k] = atom_of_once[source[k]];
}

void FixLbMbb::collect_link_forces()
{
  const std::vector<lbm::HydroLoad> &loads = coupling_->collect();
  const int nlocal = atom->nlocal, nall = atom->nlocal + atom->nghost;
  // The newest load of the previous LBM step (zero before the first) stays
  // in the held columns as the partner of the average.
  if (options_.force_average)
    for (int i = 0; i < nlocal; ++i)
      for (int c = 0; c < 6; ++c) hydro_[i][c] = hydro_[i][6 + c];
  for (int i = 0; i < nall; ++i)
    for (int c = 6; c < 12; ++c) hydro_[i][c] = 0.0;
  for (std::size_t k = 0; k < loads.size(); ++k) {
    double *h = hydro_[particle_atom_[k]];
    for (int a = 0; a < 3; ++a) {
      h[6 + a] += units_->force_to_si(loads[k].force[a]);
      h[9 + a] += units_->torque_to_si(loads[k].torque[a]);
    }
  }
  comm->reverse_comm_fix(this);
}

void FixLbMbb::hand_forces_to_dem()
{
  const bool average = options_.force_average;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    double *h = hydro_[i];
    for (int c = 0; c < 6; ++c) h[c] = average ? 0.5 * (h[c] + h[6 + c]) : h[6 + c];
    if (geometry_.dimension == 2) h[2] = h[3] = h[4] = 0.0;  // in-plane force, torque about z
  }
}

bool FixLbMbb::channel_positions(double &mean_abs_yr, double &p_f) const
{
  if (walls_.size() != 2 || walls_[0].axis != walls_[1].axis) return false;
  const int a = walls_[0].axis;
  const double lo = box_.lo[a], height = box_.hi[a] - box_.lo[a];
  double sums[3] = {0.0, 0.0, 0.0};  // count, sum |y_r|, count |y_r| >= 1/2
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double yr = std::fabs(2.0 * (atom->x[i][a] - lo) - height) / height;
    sums[0] += 1.0;
    sums[1] += yr;
    sums[2] += yr >= 0.5 ? 1.0 : 0.0;
  }
  MPI_Allreduce(MPI_IN_PLACE, sums, 3, MPI_DOUBLE, MPI_SUM, world);
  if (sums[0] == 0.0) return false;
  mean_abs_yr = sums[1] / sums[0];
  p_f = sums[2] / sums[0];
  return true;
}

// The group's sum of one column of the per-atom loads (0-2: held force,
// 6-8: the newest LBM step's force) [N].
double FixLbMbb::load_total(int column) const
{
  double sum = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) sum += hydro_[i][column];
  MPI_Allreduce(MPI_IN_PLACE, &sum, 1, MPI_DOUBLE, MPI_SUM, world);
  return sum;
}

/* ----------------------------------------------------------------------
   DEM step
------------------------------------------------------------------------- */

void FixLbMbb::post_force(int)
{
  double **f = atom->f, **torque = atom->torque;
  // The body force stands for a driving pressure gradient, -grad p = G,
  // which pushes on the particles' volume as well: F = G V (the lattice's
  // own pressure field has no mean gradient, so the momentum exchange
  // cannot deliver this part). Buoyancy: the deck's fix gravity applies
  // m g, the fluid pushes back with -rho_f V g along periodic axes.
  const std::array<double, 3> per_volume = force_per_particle_volume();
  const bool on_volume = per_volume != std::array<double, 3>{0.0, 0.0, 0.0};
  // Every DEM step, for every particle: the rows are taken once (through
  // double** the compiler must otherwise reload them after each store).
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double *h = hydro_[i];
    double *fi = f[i], *ti = torque[i];
    const double h0 = h[0], h1 = h[1], h2 = h[2], h3 = h[3], h4 = h[4], h5 = h[5];
    fi[0] += h0;
    fi[1] += h1;
    fi[2] += h2;
    ti[0] += h3;
    ti[1] += h4;
    ti[2] += h5;
    if (!on_volume) continue;
    const double volume = fluid_volume_of(i);
    fi[0] += per_volume[0] * volume;
    fi[1] += per_volume[1] * volume;
    fi[2] += per_volume[2] * volume;
  }
  // Last: the implicit lubrication takes every other force of the step
  // into the velocity it damps (fix_lb_mbb_lubrication.cpp).
  lubrication_meter_.start();
  add_lubrication();
  lubrication_meter_.stop(0);
}

// The force per volume of particle that the fix adds besides the fluid's
// load: the drive G and the buoyancy -rho_f g (buoyancy_gravity_) [N/m^3].
std::array<double, 3> FixLbMbb::force_per_particle_volume() const
{
  std::array<double, 3> per_volume{0.0, 0.0, 0.0};
  for (int a = 0; a < 3; ++a) {
    if (options_.drive != lbdem::LbMbbOptions::Drive::None && a < geometry_.dimension)
      per_volume[std::size_t(a)] += options_.force[std::size_t(a)];
    per_volume[std::size_t(a)] -= options_.rho * buoyancy_gravity_[std::size_t(a)];
  }
  return per_volume;
}

double FixLbMbb::fluid_volume_of(int i) const
{
  const double r = atom->radius[i];
  return geometry_.dimension == 3 ? 4.0 / 3.0 * M_PI * r * r * r : M_PI * r * r * geometry_.dx;
}

// Along periodic axes nothing holds the fluid's weight, so gravity there is
// balanced: the fluid carries the opposite of the particles' net weight
// (m - rho_f V) g, spread over its cells, and the box's total momentum stays
// zero: the zero-volume-flux frame of a periodic suspension (Ladd 1994).
void FixLbMbb::balance_gravity()
{
  if (balanced_gravity_ == std::array<double, 3>{0.0, 0.0, 0.0}) return;
  double net_mass = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) net_mass += atom->rmass[i] - options_.rho * fluid_volume_of(i);
  MPI_Allreduce(MPI_IN_PLACE, &net_mass, 1, MPI_DOUBLE, MPI_SUM, world);
  const double fluid_volume = double(global_fluid_cells()) * std::pow(geometry_.dx, 3);
  std::array<double, 3> force = lattice_force_;
  for (int a = 0; a < 3; ++a)
    force[a] -= units_->force_density_to_lattice(net_mass * balanced_gravity_[a] / fluid_volume);
  lattice_->set_body_force(force);
}

// Covering a cell removes its fluid and uncovering one refills it at its
// neighbours' mean density, so the fluid mass drifts (+1.4 % over 1e5 LBM
// steps of the paper's 10 % channel), and with it the viscosity mu = rho nu
// and the channel's Reynolds number. Every mass_correction LBM steps the
// same density shift, at rest (no momentum), brings the mean fluid density
// back to rho_0; it depends on the current state only, so restarts and rank
// grids agree.
void FixLbMbb::correct_fluid_mass()
{
  if (options_.mass_correction <= 0 || lattice_->time() % options_.mass_correction != 0) return;
  if (group->count(igroup) == 0) return;  // no particles: nothing changes the mass
  const std::array<double, 2> m = global_fluid_mass_and_cells();
  if (m[1] > 0.0) lattice_->add_uniform_density(1.0 - m[0] / m[1]);
}

