// fix lb/mbb: set-up in the constructor: options and units, the lattice from
// the engine's box (faces, walls, the lattice frame, body force and gravity),
// and the set-up report (the lattice, the collision, the time steps, the
// expected particle-free channel flow).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "comm.h"
#include "domain.h"
#include "fix_lb_mbb.h"
#include "input_error.h"
#include "lbm/lattice.h"
#include "text_format.h"
#include "update.h"

using namespace LAMMPS_NS;

using lbdem::format;

namespace {

const char axis_name[3] = {'x', 'y', 'z'};

// tau - 1/2 below this is warned about (nu_lattice below 3e-3).
constexpr double kTauMarginWarning = 0.01;

}  // namespace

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
      // With partially saturated cells the fluid inside a particle moves
      // with it and cannot stratify, so the resolved hydrostatic pressure
      // does not push on the particle: it would settle without buoyancy.
      if (options_.coupling == lbdem::LbMbbOptions::Coupling::PartiallySaturated)
        fail(format("coupling psm with gravity (%g m/s^2 along %c, a walled axis) and fluid_weight yes: the fluid "
                    "inside a partially saturated particle cannot stratify, so the fluid's hydrostatic pressure "
                    "gives the particle no buoyancy and it would settle far too fast; use fluid_weight no (the "
                    "fluid weightless and the particles' buoyancy given them, exact for the hydrostatic part)",
                    options_.gravity[a], "xyz"[a]));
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
  if (options_.coupling == lbdem::LbMbbOptions::Coupling::PartiallySaturated)
    message("coupling psm: particles are partially saturated cells (Noble & Torczynski), weight B(eps, tau) of "
            "each cell's solid fraction");
  else
    message(format("coupling mbb: modified bounce-back on the particles' links, %s surface, refill %s, %s exchange",
                   options_.particle_boundary == lbm::ParticleBoundary::Linear ? "linear" : "half-way",
                   options_.refill == lbm::RefillMethod::Equilibrium ? "eq" : "eq_neq",
                   options_.exchange == lbm::MomentumExchange::Standard ? "standard" : "galilean"));
  if (options_.lattice_speed)
    message(format("lattice_speed %g at %g m/s: dt_LBM = u dx / U = %.10g s, subcycle %d -> the fix sets the "
                   "timestep to dt_LBM / %d = %.10g s",
                   (*options_.lattice_speed)[0], (*options_.lattice_speed)[1], units_->dt(), options_.subcycle,
                   options_.subcycle, units_->dt() / options_.subcycle));
  else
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

