// fix lb/mbb: the fix's life cycle (constructor, the checks at the start of
// every run, setup) and one LBM step in order (ARCHITECTURE.md, "One LBM
// step"); set-up of the lattice in fix_lb_mbb_setup.cpp, output and
// messages in fix_lb_mbb_output.cpp.
#include "fix_lb_mbb.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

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
                     couette ? "couette" : "poiseuille", couette ? "linear" : "steady channel", "xyz"[axis]));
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
                  "xyz"[a], box_.lo[a], box_.hi[a], now.lo[a], now.hi[a]));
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
  // The kernel's share includes the partially saturated cells' collision.
  const double kernel = t.kernel + t.partial;
  double parts[7] = {kernel, t.exchange, run_meter_.seconds() - kernel - t.exchange, mapping_meter_.seconds(),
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

