#include "fix_lb_mbb.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <sys/stat.h>

#include "comm.h"
#include "domain.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "atom.h"
#include "engine/engine.h"
#include "input_error.h"
#include "text_format.h"
#include "lbm/field_writer.h"
#include "lbm/lattice.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

using lbdem::format;

namespace {

const char axis_name[3] = {'x', 'y', 'z'};

// tau - 1/2 below this is warned about (nu_lattice below 3e-3).
constexpr double kTauMarginWarning = 0.01;

bool relative_match(double a, double b, double tolerance) {
  return std::abs(a - b) <= tolerance * std::max(std::abs(a), std::abs(b));
}

}  // namespace

/* ---------------------------------------------------------------------- */

FixLbMbb::FixLbMbb(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  require_supported_run();
  // One lattice per box: a second fix would hand the particles a second
  // fluid force.
  for (int i = 0; i < modify->nfix; ++i)
    if (modify->fix[i] && std::strcmp(modify->fix[i]->style, style) == 0 && std::strcmp(modify->fix[i]->id, id) != 0)
      fail(format("a second fix lb/mbb (%s) beside fix %s: one lattice per box; unfix %s first", id,
                  modify->fix[i]->id, modify->fix[i]->id));
  parse_arguments(narg, arg);
  box_ = describe_box();
  build_lattice();
  // init_flow couette / poiseuille: the steady channel profile (initial_flow.h).
  if (options_.init_flow == lbdem::InitialFlow::Rest && frame_.moving()) {
    const std::array<double, 3> &u = frame_.velocity();
    lbdem::initialise_uniform_flow(*lattice_, {-u[0], -u[1], -u[2]});  // at rest in the deck's frame
  } else if (options_.init_flow != lbdem::InitialFlow::Rest) {
    try {
      const bool couette = options_.init_flow == lbdem::InitialFlow::Couette;
      const int axis = lbdem::initialise_channel_profile(*lattice_, options_.init_flow);
      message(format("init_flow %s: the fluid starts with the %s profile between the %c walls",
                     couette ? "couette" : "poiseuille", couette ? "linear" : "steady channel", axis_name[axis]));
    } catch (const lbdem::InputError &e) {
      fail(e.what());
    }
  }

  // One LBM step every `subcycle` DEM steps. end_of_step() is called every
  // DEM step and counts itself: `subcycle auto` fixes lambda only in init(),
  // after Modify has read nevery.
  nevery = 1;

  setup_particle_coupling();
  setup_field_output();
  setup_restart();

  vector_flag = 1;
  size_vector = 15;
  global_freq = 1;
  extvector = 0;

  report_setup();
}

FixLbMbb::~FixLbMbb()
{
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(hydro_);
  memory->destroy(ghost_motion_);
}

int FixLbMbb::setmask()
{
  return END_OF_STEP | POST_FORCE;
}

/* ----------------------------------------------------------------------
   set-up
------------------------------------------------------------------------- */

void FixLbMbb::require_supported_run() const
{
  if (std::strcmp(update->unit_style, "si") != 0)
    fail(format("needs 'units si' (its keywords are SI), the deck has units %s", update->unit_style));
}

void FixLbMbb::parse_arguments(int narg, char **arg)
{
  std::vector<std::string> words(arg + 3, arg + narg);
  try {
    options_ = lbdem::parse_lb_mbb_options(words);
    units_ = options_.tau ? lbdem::UnitConverter::from_tau(options_.dx, options_.rho, options_.nu, *options_.tau)
                          : lbdem::UnitConverter::from_dt(options_.dx, options_.rho, options_.nu, *options_.dt);
  } catch (const std::invalid_argument &e) {
    fail(e.what());
  }
}

lbdem::BoxDescription FixLbMbb::describe_box() const
{
  lbdem::BoxDescription box;
  box.dimension = domain->dimension;
  box.triclinic = domain->triclinic != 0;
  for (int a = 0; a < 3; ++a) {
    box.lo[a] = domain->boxlo[a];
    box.hi[a] = domain->boxhi[a];
    for (int side = 0; side < 2; ++side) {
      // Domain::boundary: 0 = p, 1 = f, 2 = s, 3 = m
      const int b = domain->boundary[a][side];
      box.faces[2 * a + side] = b == 0   ? lbdem::BoxFaceKind::Periodic
                                : b == 1 ? lbdem::BoxFaceKind::Fixed
                                         : lbdem::BoxFaceKind::ShrinkWrapped;
    }
  }
  return box;
}

void FixLbMbb::build_lattice()
{
  const lbm::Stencil stencil = options_.stencil.value_or(lbdem::default_stencil(domain->dimension));
  try {
    geometry_ = lbdem::lattice_geometry_for_box(box_, stencil, options_.dx);
  } catch (const lbdem::InputError &e) {
    fail(e.what());
  }

  // Body force density: G [N/m^3] -> G dt^2 / (rho_f dx) (unit_converter.h).
  for (int a = 0; a < 3; ++a) lattice_force_[a] = units_->force_density_to_lattice(options_.force[a]);
  // Gravity along walled axes: the fluid's weight, held by its hydrostatic
  // pressure (or, with fluid_weight no, a weightless fluid and the
  // particles' buoyancy in its place: the hydrostatic pressure's push on a
  // particle is exactly rho_f V g); along periodic axes it is balanced per
  // LBM step instead.
  for (int a = 0; a < 3; ++a) {
    if (options_.gravity[a] == 0.0) continue;
    const bool walled = a < geometry_.dimension && geometry_.faces[2 * a].kind != lbm::FaceBoundary::Periodic;
    if (walled && !options_.fluid_weight) {
      buoyancy_gravity_[a] = options_.gravity[a];
    } else if (walled) {
      lattice_force_[a] += units_->force_density_to_lattice(options_.rho * options_.gravity[a]);
    } else {
      balanced_gravity_[a] = buoyancy_gravity_[a] = options_.gravity[a];
    }
  }
  check_hydrostatic_density();
  if (geometry_.dimension == 2 && lattice_force_[2] != 0.0)
    fail(format("force has a z component (%g N/m^3) in a 2D (D2Q9) simulation", options_.force[2]));

  for (int f = 0; f < 6; ++f) {
    if (!options_.wall_velocity[std::size_t(f)]) continue;
    lbm::FaceBoundary &face = geometry_.faces[std::size_t(f)];
    static const char *const names[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
    if (face.kind == lbm::FaceBoundary::Periodic)
      fail(format("wall_velocity %s: that face is periodic, not a wall (use 'boundary f' there)", names[f]));
    face.kind = lbm::FaceBoundary::MovingWall;
    for (int a = 0; a < 3; ++a) face.velocity[a] = units_->velocity_to_lattice((*options_.wall_velocity[std::size_t(f)])[a]);
  }

  check_boundary_speeds();
  // frame_velocity (lattice_frame.h): every wall slides at its own velocity
  // minus the frame's on the moving lattice.
  try {
    lbdem::check_lattice_frame(options_.frame_velocity, geometry_.faces, geometry_.dimension,
                               {comm->procgrid[0], comm->procgrid[1], comm->procgrid[2]});
  } catch (const lbdem::InputError &e) {
    fail(e.what());
  }
  std::array<double, 3> frame_lattice;
  for (int a = 0; a < 3; ++a) frame_lattice[a] = units_->velocity_to_lattice(options_.frame_velocity[a]);
  frame_ = lbdem::LatticeFrame(frame_lattice, geometry_.cells);
  if (frame_.moving())
    for (lbm::FaceBoundary &face : geometry_.faces) {
      if (face.kind == lbm::FaceBoundary::Periodic) continue;
      face.kind = lbm::FaceBoundary::MovingWall;
      for (int a = 0; a < 3; ++a) face.velocity[a] -= frame_lattice[a];
    }

  // One block per LIGGGHTS subdomain: the cells whose centres lie in it.
  block_ = lbdem::LatticeBlockRange{{0, 0, 0}, geometry_.cells};
  lbm::Config cfg;
  if (comm->nprocs > 1) {
    try {
      block_ = lbdem::lattice_block_of_subdomain(geometry_, {domain->sublo[0], domain->sublo[1], domain->sublo[2]},
                                                 {domain->subhi[0], domain->subhi[1], domain->subhi[2]});
    } catch (const lbdem::InputError &e) {
      fail_here(e.what());
    }
    cfg.decomposition.comm = world;
    cfg.decomposition.global = geometry_.cells;
    cfg.decomposition.offset = block_.offset;
  }
  cfg.stencil = geometry_.stencil;
  cfg.nx = block_.size[0];
  cfg.ny = block_.size[1];
  cfg.nz = block_.size[2];
  cfg.faces = geometry_.faces;
  cfg.tau = units_->tau();
  cfg.collision = options_.collision;
  cfg.magic = options_.magic;
  cfg.body_force = lattice_force_;
  cfg.watchdog.mach_limit = options_.mach_limit;
  cfg.threads = options_.threads;
  try {
    lattice_ = lbm::make_lattice(cfg);
  } catch (const std::exception &e) {
    fail(format("cannot build the lattice: %s", e.what()));
  }
}

// A body force (the drive or the fluid's weight) along a walled axis is held
// by a density gradient: the weakly compressible fluid's density varies by
// 3 F L across the axis (lattice units, c_s^2 = 1/3). Beyond a few per cent
// the pressure is no longer incompressible, beyond one the density goes
// negative.
void FixLbMbb::check_hydrostatic_density() const
{
  for (int a = 0; a < geometry_.dimension; ++a) {
    if (geometry_.faces[2 * a].kind == lbm::FaceBoundary::Periodic || lattice_force_[a] == 0.0) continue;
    const int cells = geometry_.cells[std::size_t(a)];
    const double variation = 3.0 * std::abs(lattice_force_[a]) * cells;
    const std::string what =
        options_.gravity[a] != 0.0 && options_.fluid_weight
            ? format("gravity %g m/s^2", options_.gravity[a])
            : format("force %g %g %g N/m^3", options_.force[0], options_.force[1], options_.force[2]);
    if (variation > 0.1)
      fail(format("%s along the walled %c axis is %.3g lattice units: the fluid's hydrostatic density would "
                  "vary by 3 F L = %.3g of rho_f across its %d cells (at most 0.1): drive along a periodic axis, "
                  "use a shorter dt_LBM (smaller tau or dt) or a weaker force%s",
                  what.c_str(), axis_name[a], lattice_force_[a], variation, cells,
                  options_.gravity[a] != 0.0 ? " (or fluid_weight no)" : ""));
    if (variation > 0.01)
      warning(format("%s along the %c axis: the fluid's hydrostatic density varies by %.3g of rho_f across the "
                     "box (compressibility error of that order)",
                     what.c_str(), axis_name[a], variation));
  }
}

// Walls and the lattice frame move at a speed the lattice must carry: on
// the lattice their velocity enters the links like the fluid's.
void FixLbMbb::check_boundary_speeds() const
{
  static const char *const names[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
  for (int f = 0; f < 6; ++f) {
    if (!options_.wall_velocity[std::size_t(f)]) continue;
    const std::array<double, 3> &u = *options_.wall_velocity[std::size_t(f)];
    const double speed = units_->velocity_to_lattice(std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]));
    if (!(lbdem::lattice_mach(speed) <= options_.mach_limit))
      fail(format("wall_velocity %s %g %g %g m/s is %.4g cells per LBM step on the lattice (Mach %.4g > "
                  "mach_limit %g): a slower wall or a shorter dt_LBM (smaller tau or dt)",
                  names[f], u[0], u[1], u[2], speed, lbdem::lattice_mach(speed), options_.mach_limit));
  }
  const std::array<double, 3> &U = options_.frame_velocity;
  const double speed = units_->velocity_to_lattice(std::sqrt(U[0] * U[0] + U[1] * U[1] + U[2] * U[2]));
  if (!(lbdem::lattice_mach(speed) <= options_.mach_limit))
    fail(format("frame_velocity %g %g %g m/s is %.4g cells per LBM step on the lattice (Mach %.4g > mach_limit "
                "%g): the fluid at rest in the deck's frame would move that fast on the lattice; a slower frame "
                "or a shorter dt_LBM",
                U[0], U[1], U[2], speed, lbdem::lattice_mach(speed), options_.mach_limit));
}

/* ---------------------------------------------------------------------- */

void FixLbMbb::report_setup()
{
  const lbdem::LatticeGeometry &g = geometry_;
  std::string size = format("%d x %d", g.cells[0], g.cells[1]);
  if (g.dimension == 3) size += format(" x %d", g.cells[2]);
  std::string origin = format("(%g, %g", g.origin[0], g.origin[1]);
  origin += g.dimension == 3 ? format(", %g) m", g.origin[2]) : std::string(") m");
  message(format("%s lattice of %s cells, dx = %g m, first cell's corner at %s", lbm::to_string(g.stencil),
                 size.c_str(), g.dx, origin.c_str()));

  std::string faces;
  for (int a = 0; a < g.dimension; ++a)
    faces += format("%s%c %s", a ? ", " : "", axis_name[a], lbdem::face_kind_name(g.faces[2 * a].kind));
  message("faces: " + faces + " (walls are half-way bounce-back on the box faces)");

  std::string collision = lbm::to_string(options_.collision);
  if (options_.collision == lbm::Collision::TRT) collision += format(" (magic %g)", options_.magic);
  message(format("collision %s, tau = %.10g, nu = %g m^2/s -> nu_lattice = %.10g", collision.c_str(),
                 units_->tau(), units_->nu(), units_->nu_lattice()));
  message(format("dt_LBM = %.10g s, subcycle %d -> the deck's timestep must be dt_LBM / %d = %.10g s",
                 units_->dt(), options_.subcycle, options_.subcycle, units_->dt() / options_.subcycle));
  // The weakly compressible LBM is accurate well below Mach 1 and means
  // nothing above it: a limit above 1 turns the check off (a deck may want
  // that to see what a blow-up does), which is said.
  if (options_.mach_limit > 1.0)
    warning(format("mach_limit = %g is above 1: the Mach check is off (compressibility errors grow like Ma^2; "
                   "the lattice cannot carry flow at Ma > 1)",
                   options_.mach_limit));
  // Near tau = 1/2 the lattice viscosity vanishes: BGK's non-equilibrium
  // part hardly relaxes and the smallest disturbance grows.
  if (units_->tau() - 0.5 < kTauMarginWarning)
    warning(format("tau = %.10g is within %g of 1/2 (nu_lattice = %.3g): BGK is at the edge of stability and "
                   "under-resolves the viscous layer; a longer dt_LBM or a smaller dx raises tau",
                   units_->tau(), kTauMarginWarning, units_->nu_lattice()));

  const std::array<double, 3> &G = options_.force;
  std::string drive = "no body force";
  if (options_.drive == lbdem::LbMbbOptions::Drive::PressureGradient)
    drive = format("gradP %g Pa/m: body force density (%g, 0, 0) N/m^3", G[0], G[0]);
  else if (options_.drive == lbdem::LbMbbOptions::Drive::ForceDensity)
    drive = format("body force density (%g, %g, %g) N/m^3", G[0], G[1], G[2]);
  if (options_.drive != lbdem::LbMbbOptions::Drive::None)
    drive += format(" -> (%.6g, %.6g, %.6g) lattice units", lattice_force_[0], lattice_force_[1],
                    lattice_force_[2]);
  message(drive);
  const std::array<double, 3> &grav = options_.gravity;
  if (grav != std::array<double, 3>{0.0, 0.0, 0.0})
    message(format("gravity (%g, %g, %g) m/s^2: %s (now (%.6g, %.6g, %.6g) lattice units); along periodic axes "
                   "the particles get their buoyancy and the fluid the opposite of their net weight",
                   grav[0], grav[1], grav[2],
                   options_.fluid_weight ? "the fluid's weight rho_f g along walled axes is in the lattice force"
                                         : "fluid_weight no: the fluid is weightless along walled axes and the "
                                           "particles get their buoyancy -rho_f V g there; the pressure field "
                                           "has no hydrostatic part",
                   lattice_force_[0], lattice_force_[1], lattice_force_[2]));

  if (frame_.moving()) {
    const std::array<double, 3> &U = options_.frame_velocity, &u = frame_.velocity();
    message(format("frame_velocity (%g, %g, %g) m/s = (%.6g, %.6g, %.6g) lattice: the lattice moves with it; walls, "
                   "particles, initial flow and field output are in the deck's frame",
                   U[0], U[1], U[2], u[0], u[1], u[2]));
  }
  report_expected_channel_flow();
}

void FixLbMbb::report_expected_channel_flow()
{
  if (options_.drive == lbdem::LbMbbOptions::Drive::None) return;
  channel_ = lbdem::find_planar_channel(geometry_.faces, lattice_force_, geometry_.dimension);
  if (!channel_) {
    bool any_wall = false;
    for (const lbm::FaceBoundary &f : geometry_.faces) any_wall |= f.kind != lbm::FaceBoundary::Periodic;
    if (!any_wall)
      warning("all faces are periodic: nothing balances the body force, so the fluid accelerates "
              "until the Mach limit stops the run");
    else
      message("expected flow not estimated: the geometry is not a planar channel (force along one "
              "periodic axis, walls on exactly one other axis)");
    return;
  }

  const int flow = channel_->flow_axis, wall = channel_->wall_axis;
  const int cells = geometry_.cells[wall];
  const double D = units_->length_to_si(cells);
  const double G = std::abs(options_.force[flow]);
  const lbdem::PlanarPoiseuille si = lbdem::planar_poiseuille(G, D, units_->rho_f(), units_->nu());
  const lbdem::PlanarPoiseuille lattice =
      lbdem::planar_poiseuille(std::abs(lattice_force_[flow]), cells, 1.0, units_->nu_lattice());
  expected_u_max_lattice_ = lattice.u_max;
  // On a moving lattice the fluid runs from -U_f (walls) to U_max - U_f.
  const double frame_u = frame_.velocity()[std::size_t(flow)];
  const double peak = std::max(std::abs(lattice.u_max - frame_u), std::abs(frame_u));
  const double mach = lbdem::lattice_mach(peak);

  message(format("particle-free channel (Liu & Wu Eq. A1), flow along %c, walls on %c, D = %g m = %d cells:",
                 axis_name[flow], axis_name[wall], D, cells));
  message(format("  U_max = G D^2 / (8 rho nu) = %.6g m/s = %.6g lattice (Mach %.4g)", si.u_max,
                 lattice.u_max, lbdem::lattice_mach(lattice.u_max)));
  message(format("  U_mean = (2/3) U_max = %.6g m/s = %.6g lattice, Re_0 = U_mean D / nu = %.6g",
                 si.u_mean, lattice.u_mean, si.reynolds));
  if (frame_.moving())
    message(format("  on the moving lattice the fluid's speed is at most %.6g lattice (Mach %.4g)", peak, mach));
  // Start-up from rest: the slowest mode decays like exp(-pi^2 nu t / D^2)
  // with amplitude 32/pi^3 at the centre line, so the centre line is 0.1 %
  // short of U_max at t = ln(1000 * 32 / pi^3) / pi^2 * D^2 / nu = 0.70 D^2 / nu.
  const double viscous_time = D * D / units_->nu();
  message(format("  viscous time D^2/nu = %.6g s = %.6g LBM steps (from rest, the centre line is 0.1%% "
                 "short of U_max after 0.70 D^2/nu)",
                 viscous_time, units_->time_to_lattice(viscous_time)));
  if (mach > options_.mach_limit)
    // u_lattice = u dt / dx with dt = (tau - 1/2) dx^2 / (3 nu): a smaller tau
    // or dx lowers the lattice speed of the same flow.
    warning(format("the particle-free channel would reach lattice Mach number %.4g > mach_limit %g; "
                   "the stability check stops the run when the fluid gets there. Lower tau or dx "
                   "(both shorten dt_LBM), lower gradP/force, or raise mach_limit (compressibility "
                   "errors grow like Ma^2)",
                   mach, options_.mach_limit));
}

/* ----------------------------------------------------------------------
   checks at the start of every run
------------------------------------------------------------------------- */

void FixLbMbb::init()
{
  check_box_unchanged();
  resolve_contact_time();
  check_timestep();
  check_particles();
  check_force_order();
  check_gravity_matches_deck();
}

void FixLbMbb::check_box_unchanged() const
{
  const lbdem::BoxDescription now = describe_box();
  for (int a = 0; a < 3; ++a)
    if (!relative_match(now.lo[a], box_.lo[a], 1e-12) || !relative_match(now.hi[a], box_.hi[a], 1e-12))
      fail(format("the box changed in %c since the fix was defined (%g..%g m, now %g..%g m); the "
                  "lattice cannot follow: unfix and define the fix again",
                  axis_name[a], box_.lo[a], box_.hi[a], now.lo[a], now.hi[a]));
}

void FixLbMbb::check_timestep() const
{
  // ARCHITECTURE.md, "Units, 2D and the channel": the timestep is dt_LBM / lambda (or the cycle's).
  const double wanted = cycle_timestep();
  if (!relative_match(update->dt, wanted, 1e-6))
    fail(format("the timestep is %.10g s, but with dt_LBM = %.10g s and subcycle %d it must be "
                "dt_LBM / subcycle = %.10g s: use 'timestep %.10g'",
                update->dt, units_->dt(), options_.subcycle, wanted, wanted));
}

/* ----------------------------------------------------------------------
   time stepping
------------------------------------------------------------------------- */

void FixLbMbb::setup(int vflag)
{
  check_ghost_cutoff();
  if (first_run_ && restored_lbm_step_ < 0) check_start_overlaps();
  first_run_ = false;
  group_atoms_ = global_group_count();
  remember_group_atoms();
  post_force(vflag);
  run_first_lbm_step_ = lattice_->time();
  run_meter_.reset();
  lattice_->reset_timings();
  interval_meter_.reset();
  mapping_meter_.reset();
  forces_meter_.reset();
  lubrication_meter_.reset();
  run_started_ = std::chrono::steady_clock::now();
  run_first_dem_step_ = update->ntimestep;
  // A sub-cycle under way goes on across run commands and restarts, so that
  // a run split into pieces (adaptive runs go in chunks) is the same run.
  if (!cycle_continues_) {
    cycle_steps_ = options_.subcycle;  // init() left the timestep at dt_LBM / lambda
    cycle_done_ = 0;
  }
  cycle_continues_ = true;
  cycles_single_ = cycles_subcycled_ = 0;
  if (options_.thermo > 0) print_progress_header();
}

void FixLbMbb::end_of_step()
{
  if (++cycle_done_ < cycle_steps_) return;
  cycle_done_ = 0;
  advance_fluid_one_step();
  if (options_.adaptive) choose_next_cycle();
  if (cycle_steps_ == 1) start_single_step_with_new_load();
  if (options_.thermo > 0 && lattice_->time() % options_.thermo == 0) print_progress();
}

void FixLbMbb::advance_fluid_one_step()
{
  // Without particles the coupling maps an empty list: no links, no passes.
  mapping_meter_.start();
  check_no_atoms_lost();
  map_particles_to_lattice();
  balance_gravity();
  mapping_meter_.stop(0);
  step_lattice();
  // A run continuing the last one starts from a fluid checked at its end.
  if (lattice_->time() == run_first_lbm_step_ + 1 && !fluid_checked_at_start_) check_fluid_now();
  forces_meter_.start();
  remember_held_load();
  collect_link_forces();
  hand_forces_to_dem();
  correct_fluid_mass();
  forces_meter_.stop(0);
  write_fields();
  write_checkpoint_if_due();
}

void FixLbMbb::step_lattice()
{
  const long cells = lattice_->fluid_cells();  // this block's
  interval_meter_.start();
  run_meter_.start();
  try {
    lattice_->step(1);
  } catch (const lbm::StabilityError &e) {
    fail_unstable(e);
  } catch (const std::exception &e) {
    fail_here(format("LBM step failed at DEM step " BIGINT_FORMAT ": %s", update->ntimestep, e.what()));
  }
  interval_meter_.stop(cells);
  run_meter_.stop(cells);
}

// The watchdog's full check outside its interval (every 100 LBM steps):
// before fields are written, at every progress line, after a run's first
// LBM step and at the end of every run, so that a blow-up in a short run
// or after the last periodic check is never handed on as a result.
void FixLbMbb::check_fluid_now() const
{
  try {
    lattice_->check_stability();
  } catch (const lbm::StabilityError &e) {
    fail_unstable(e);
  }
}

// A blow-up caught by the lattice's watchdog: step, cell, position, advice.
void FixLbMbb::fail_unstable(const lbm::StabilityError &e) const
{
  const double x = geometry_.origin[0] + (e.x + 0.5) * geometry_.dx;
  const double y = geometry_.origin[1] + (e.y + 0.5) * geometry_.dx;
  const double z = geometry_.dimension == 3 ? geometry_.origin[2] + (e.z + 0.5) * geometry_.dx : 0.0;
  // The lattice's advice is in lattice units (at a fixed lattice force a
  // larger tau slows the fluid); at a fixed SI force the lattice force is
  // G dt^2 / (rho dx), so a shorter dt_LBM is what helps.
  const std::string advice =
      e.quantity == "mach"
          ? "; in the deck's terms: lower gradP/force, or lower tau or dx (a shorter dt_LBM), or raise mach_limit"
          : "; in the deck's terms: the fluid blew up (a force, wall or particle too fast for the lattice, or tau "
            "too near 1/2): a shorter dt_LBM (lower tau or dx), a weaker drive, or particles that start at rest";
  fail_here(format("%s [DEM step " BIGINT_FORMAT ", cell centre at (%g, %g, %g) m]%s", e.what(),
                   update->ntimestep, x, y, z, advice.c_str()));
}

void FixLbMbb::post_run()
{
  check_fluid_now();
  fluid_checked_at_start_ = true;  // for the next run
  const long steps = lattice_->time() - run_first_lbm_step_;
  const double mlups = global_mlups(run_meter_);
  message(format("run done: %ld LBM steps (%ld in total, fluid time %.6g s), fluid kernel %.4g s, %.4g MLUPS",
                 steps, lattice_->time(), units_->time_to_si(double(lattice_->time())),
                 run_meter_.seconds(), mlups));
  // Each part's largest share over the ranks: the slowest rank sets the pace.
  const lbm::StepTimings &t = lattice_->timings();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - run_started_).count();
  // kernel, exchange, links, mapping, forces, lubrication, rest
  double parts[7] = {t.kernel, t.exchange, run_meter_.seconds() - t.kernel - t.exchange, mapping_meter_.seconds(),
                     forces_meter_.seconds(), lubrication_meter_.seconds(), 0.0};
  parts[6] = wall - run_meter_.seconds() - parts[3] - parts[4] - parts[5];
  MPI_Allreduce(MPI_IN_PLACE, parts, 7, MPI_DOUBLE, MPI_MAX, world);
  double longest = wall;
  MPI_Allreduce(MPI_IN_PLACE, &longest, 1, MPI_DOUBLE, MPI_MAX, world);
  const double share = longest > 0.0 ? 100.0 / longest : 0.0;
  if (options_.adaptive)
    message(format("adaptive sub-cycle: %ld LBM steps ran one DEM step of dt_LBM, %ld ran %d DEM steps",
                   cycles_single_, cycles_subcycled_, options_.subcycle));
  message(format("time split: %.4g s in all; fluid %.1f %% (kernel %.1f, ghost exchange %.1f, links %.1f), "
                 "particle coupling %.1f %% (mapping %.1f, forces %.1f), lubrication %.1f %%, DEM and the "
                 "rest %.1f %%%s",
                 longest, (parts[0] + parts[1] + parts[2]) * share, parts[0] * share, parts[1] * share,
                 parts[2] * share, (parts[3] + parts[4]) * share, parts[3] * share, parts[4] * share,
                 parts[5] * share, parts[6] * share, comm->nprocs > 1 ? " (each part: the slowest rank)" : ""));
}

double FixLbMbb::compute_vector(int n)
{
  switch (n) {
    case 0: return double(lattice_->time());
    case 1: return units_->time_to_si(double(lattice_->time()));
    case 2: return global_max_lattice_speed();
    case 3: return expected_u_max_lattice_;
    case 4:
    case 5:
    case 6: {
      // total fluid momentum [kg m/s]: one lattice unit is rho_f dx^3 * dx/dt
      const double unit = units_->mass_unit() * units_->velocity_to_si(1.0);
      // in the deck's frame: the lattice's own plus the fluid mass times U_f
      double p[2] = {lattice_->total_momentum()[std::size_t(n - 4)], 0.0};
      if (frame_.moving()) p[1] = lattice_->total_mass();
      MPI_Allreduce(MPI_IN_PLACE, p, 2, MPI_DOUBLE, MPI_SUM, world);
      return unit * (p[0] + p[1] * frame_.velocity()[std::size_t(n - 4)]);
    }
    case 7:
    case 8:
    case 9: return load_total(n - 7);
    case 10:  // total fluid mass [kg]: one lattice unit is rho_f dx^3
      return units_->mass_unit() * global_fluid_mass_and_cells()[0];
    case 12:
    case 13:
    case 14: return load_total(6 + n - 12);  // the newest LBM step's load [N]
    case 11: {  // mean fluid density [kg/m^3]
      const std::array<double, 2> m = global_fluid_mass_and_cells();
      return m[1] > 0.0 ? units_->rho_f() * m[0] / m[1] : 0.0;
    }
  }
  return 0.0;
}

/* ----------------------------------------------------------------------
   output
------------------------------------------------------------------------- */

void FixLbMbb::print_progress_header()
{
  message(format("%10s %12s %14s %14s %10s %10s %9s %7s %9s %9s", "LBM step", "DEM step", "time [s]",
                 "max|u| [lat]", "Mach", "MLUPS", "<|y_r|>", "P_f", "elapsed", "left"));
}

void FixLbMbb::print_progress()
{
  check_fluid_now();
  const double u = global_max_lattice_speed();
  const double mlups = global_mlups(interval_meter_);
  double yr = 0.0, pf = 0.0;
  const bool channel = channel_positions(yr, pf);
  // Wall time of this run command so far and, at its pace so far, to its
  // last DEM step (an adaptive deck that runs in chunks: to the chunk's end).
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_started_).count();
  const double done = double(update->ntimestep - run_first_dem_step_);
  const double left = done > 0.0 ? elapsed * double(update->laststep - update->ntimestep) / done : 0.0;
  message(format("%10ld %12" PRId64 " %14.6g %14.6g %10.4g %10.4g %9s %7s %9s %9s", lattice_->time(),
                 int64_t(update->ntimestep), units_->time_to_si(double(lattice_->time())), u,
                 lbdem::lattice_mach(u), mlups,
                 channel ? format("%.4f", yr).c_str() : "-", channel ? format("%.3f", pf).c_str() : "-",
                 lbdem::clock_text(elapsed).c_str(), lbdem::clock_text(left).c_str()));
  interval_meter_.reset();
}

// Fluid mass (lattice units) and fluid cell count over all ranks.
std::array<double, 2> FixLbMbb::global_fluid_mass_and_cells() const
{
  std::array<double, 2> sums{lattice_->total_mass(), double(lattice_->fluid_cells())};
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), 2, MPI_DOUBLE, MPI_SUM, world);
  return sums;
}

long FixLbMbb::global_fluid_cells() const
{
  long cells = lattice_->fluid_cells();
  MPI_Allreduce(MPI_IN_PLACE, &cells, 1, MPI_LONG, MPI_SUM, world);
  return cells;
}

double FixLbMbb::global_max_lattice_speed() const
{
  double u = lbdem::max_lattice_speed(*lattice_);
  MPI_Allreduce(MPI_IN_PLACE, &u, 1, MPI_DOUBLE, MPI_MAX, world);
  return u;
}

// All ranks' cell updates over the slowest rank's kernel time.
double FixLbMbb::global_mlups(const lbdem::ThroughputMeter &meter) const
{
  double figures[2] = {meter.mlups() * meter.seconds(), meter.seconds()};  // [1e6 updates, s]
  MPI_Allreduce(MPI_IN_PLACE, &figures[0], 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(MPI_IN_PLACE, &figures[1], 1, MPI_DOUBLE, MPI_MAX, world);
  return figures[1] > 0.0 ? figures[0] / figures[1] : 0.0;
}

void FixLbMbb::message(const std::string &text) const
{
  if (comm->me != 0) return;
  const std::string line = "fix lb/mbb: " + text + "\n";
  // Flushed, so progress shows while a long run goes on (stdout to a file
  // is block-buffered).
  if (screen) {
    std::fputs(line.c_str(), screen);
    std::fflush(screen);
  }
  if (logfile) {
    std::fputs(line.c_str(), logfile);
    std::fflush(logfile);
  }
}

void FixLbMbb::warning(const std::string &text) const
{
  if (comm->me == 0) lbdem::engine::warn(lmp, "Fix lb/mbb: " + text);
}

// The engines print errors on the screen (stdout) and in the log; a run
// whose stdout goes to a file would show nothing on the terminal, so the
// message goes to stderr too unless stderr is the screen already.
void FixLbMbb::also_on_stderr(const std::string &text) const
{
  struct stat out {}, err {};
  const bool same = screen && fstat(fileno(screen), &out) == 0 && fstat(fileno(stderr), &err) == 0 &&
                    out.st_dev == err.st_dev && out.st_ino == err.st_ino;
  if (!same) std::fprintf(stderr, "ERROR: %s\n", text.c_str());
}

void FixLbMbb::fail(const std::string &text) const
{
  // The engine may print the message again on its way out, after this
  // frame: keep the text alive for the rest of the process.
  static std::string message_text;
  message_text = "Fix lb/mbb: " + text;
  if (comm->me == 0) also_on_stderr(message_text);
  lbdem::engine::stop_all_ranks(lmp, message_text);
}

void FixLbMbb::fail_here(const std::string &text) const
{
  if (comm->nprocs == 1) fail(text);
  static std::string message_text;
  message_text = "Fix lb/mbb: " + text;
  also_on_stderr(message_text);
  lbdem::engine::stop_from_one_rank(lmp, message_text);  // prints and aborts every rank
}
