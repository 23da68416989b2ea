// The keywords of `fix ID group-ID lb/mbb keyword value ...`, parsed and
// checked one by one. Every error names the keyword and the value it got
// (STYLE.md: never a bare "Illegal fix command"). Keywords, units, defaults:
//
//   dx V          lattice spacing [m]                         required
//   rho V         fluid density rho_f [kg/m^3]                required
//   nu V          fluid kinematic viscosity [m^2/s]           required
//   tau V         relaxation time (> 1/2)                     one of tau, dt, lattice_speed
//   dt V          LBM time step [s]                           one of tau, dt, lattice_speed
//   lattice_speed u U  dt_LBM = u dx / U: the velocity scale U [m/s]
//                 (e.g. the flow's largest speed) runs at u cells per
//                 step (0 < u, u / c_s <= mach_limit); the fix then sets
//                 the timestep                            one of tau, dt, lattice_speed
//   gradP G       pressure drop per length -dP/dx along +x [Pa/m]: a body
//                 force density G in +x                       default: no force
//   force fx fy fz body force density [N/m^3]                 (not with gradP)
//   lattice D2Q9|D3Q19                                         default: from `dimension`
//   collision bgk|trt                                          default: bgk (as Liu & Wu)
//   magic L       TRT magic parameter Lambda (> 0)             default: 3/16 (trt only)
//   subcycle N|auto  DEM steps per LBM step, lambda (>= 1), or auto:
//                 lambda such that a Hertz contact (time t_c of the deck's
//                 material at contact_velocity) spans contact_steps DEM
//                 steps; the fix then sets the timestep   default: 1
//   contact_steps N  DEM steps per contact for subcycle auto   default: 10
//   adaptive yes|no  an LBM step's DEM part is one step of dt_LBM when no
//                 Hertz contact can start within it, lambda steps
//                 otherwise (adaptive_subcycle.h)             default: no
//   contact_velocity V  impact velocity of t_c [m/s]          default: U_max of
//                 the particle-free channel (required otherwise)
//   contact_material E nu  the particles' Young's modulus [Pa] and
//                 Poisson's ratio for t_c    default: the deck's (LIGGGHTS:
//                 fix property/global; LAMMPS: required, its pair granular
//                 keeps them to itself)
//   mach_limit M  largest lattice Mach number |u|/c_s (> 0)    default: 0.5
//   thermo N      progress line every N LBM steps, 0 = none    default: 1000
//   coupling mbb|psm  how particles meet the fluid: mbb, modified bounce-back
//                 on the links of the cells a particle covers (Ladd), or psm,
//                 partially saturated cells (Noble & Torczynski; lbm/
//                 psm_coupling.h); with psm, refill, exchange,
//                 particle_boundary and gauge_pressure have no effect
//                 (warned about)                                default: mbb
//   refill eq|eq_neq  how uncovered cells are refilled (mbb)     default: eq
//   exchange standard|galilean  momentum exchange on links (mbb) default: standard
//   particle_boundary halfway|linear  particle surface on its links: half-way
//                 (staircase) or where the surface crosses them, linear
//                 interpolated bounce-back (lbm/particles.h; mbb) default: halfway
//   force_average yes|no  average the force over two LBM steps default: yes
//   lubrication yes|no  particle-wall lubrication (Eq. 21-22)  default: yes
//   lub_cutoff H  lubrication cut-off gap h_c [dx]             default: 1
//   lub_min_gap H smallest gap the lubrication law sees [dx]   default: 0.01
//   lub_pairs yes|no  particle-particle lubrication as well (both
//                 integrated implicitly, implicit_lubrication.h) default: no
//   threads N     OpenMP threads of the fluid, 0 = OMP default default: 1
//   mass_correction N  every N LBM steps with particles, shift every fluid
//                 cell's density by the same amount so that the mean is rho_0
//                 again (cell transitions create and destroy fluid); 0: never
//                                                              default: 100
//   gravity gx gy gz  the gravity the deck applies to the particles
//                 (fix gravity) [m/s^2], so the fluid can match it: along
//                 periodic axes each particle gets its buoyancy -rho_f V g
//                 and the fluid the opposite of the particles' net weight
//                 (zero total force); along walled axes the fluid carries
//                 rho_f g and builds its hydrostatic pressure   default: none
//   fluid_weight yes|no  with `gravity`, along walled axes: yes, the fluid
//                 carries its weight rho_f g and holds it by a hydrostatic
//                 density gradient (3 g L of rho_f, which limits dt_LBM);
//                 no, the fluid is weightless and each particle gets the
//                 buoyancy -rho_f V g instead (exact for the hydrostatic
//                 part; the pressure field then lacks it) default: yes
//   frame_velocity vx vy vz  the lattice runs in the frame moving at
//                 (vx, vy, vz) [m/s] through the deck's (LIGGGHTS') frame,
//                 along periodic axes only: walls, particles, initial flow
//                 and field output stay in the deck's frame, the fix
//                 translates. Particles moving with the lattice frame are
//                 nearly at rest on it, where the moving-boundary error of
//                 a body crossing the lattice (a spurious lift growing with
//                 its lattice speed) is smallest       default: 0 0 0
//   wall_velocity F vx vy vz  the wall on box face F (xlo, xhi, ylo, yhi,
//                 zlo, zhi) moves tangentially at (vx, vy, vz) [m/s]
//                 (Couette, simple shear); repeat for more faces default: at rest
//   init_flow rest|couette|poiseuille  initial fluid: at rest, the linear
//                 profile between the moving walls, or the developed channel
//                 flow of the body force (initial_flow.h)     default: rest
//   gauge_pressure yes|no  link forces measured against the reference
//                 pressure: without the rest state's share, which pulls
//                 bodies together where their solid cells touch
//                 (lbm::CouplingOptions; mbb)                  default: yes
//   fields N      write the fluid fields (HDF5 + XDMF) every N LBM steps default: 0 (none)
//   fields_dir D  folder of the field files                   default: fields
//   fields_units si|lattice|both                              default: si
//   checkpoint N  write the fluid checkpoint (HDF5) every N LBM steps as
//                 well; it is always written with each LIGGGHTS restart
//                 file                                        default: 0 (only with restarts)
//   checkpoint_file P  the checkpoint's file name; a '*' becomes the DEM
//                 step                                        default: lbm_checkpoint.h5
//   restart_from P  resume the fluid from checkpoint P at set-up
//                 (after read_restart of the file written with it) default: none
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "lbm/lattice.h"
#include "lbm/particles.h"
#include "hertz_contact.h"
#include "initial_flow.h"

namespace lbdem {

struct LbMbbOptions {
  enum class Drive { None, PressureGradient, ForceDensity };
  enum class Coupling { BounceBack, PartiallySaturated };

  double dx = 0.0;
  double rho = 0.0;
  double nu = 0.0;
  std::optional<double> tau;
  std::optional<double> dt;
  // lattice_speed: the target lattice speed u and the velocity scale U
  // [m/s] it stands for; dt (above) is then u dx / U.
  std::optional<std::array<double, 2>> lattice_speed;
  Drive drive = Drive::None;
  std::array<double, 3> force{0.0, 0.0, 0.0};  // body force density [N/m^3]
  std::optional<lbm::Stencil> stencil;         // unset: follow the box dimension
  lbm::Collision collision = lbm::Collision::BGK;
  double magic = 3.0 / 16.0;
  int subcycle = 1;
  bool subcycle_auto = false;
  int contact_steps = 10;
  bool adaptive = false;
  std::optional<double> contact_velocity;  // [m/s]
  std::optional<HertzMaterial> contact_material;
  double mach_limit = 0.5;
  long thermo = 1000;
  Coupling coupling = Coupling::BounceBack;
  std::vector<std::string> bounce_back_keywords;  // those of refill, exchange, particle_boundary, gauge_pressure given
  lbm::RefillMethod refill = lbm::RefillMethod::Equilibrium;
  lbm::MomentumExchange exchange = lbm::MomentumExchange::Standard;
  lbm::ParticleBoundary particle_boundary = lbm::ParticleBoundary::HalfWay;
  bool force_average = true;  // removes the step-to-step force noise that destabilises neutrally buoyant particles
  bool lubrication = true;
  double lub_cutoff = 1.0;   // [dx]
  double lub_min_gap = 0.01; // [dx]
  bool lub_pairs = false;
  int threads = 1;  // the fix runs one rank per core; threads are opt-in
  long mass_correction = 100;  // LBM steps between restorations of the mean fluid density
  std::array<double, 3> gravity{0.0, 0.0, 0.0};  // [m/s^2]
  bool fluid_weight = true;  // along walled axes the fluid carries rho_f g (no: the particles get buoyancy)
  std::array<std::optional<std::array<double, 3>>, 6> wall_velocity;  // [m/s], per face
  std::array<double, 3> frame_velocity{0.0, 0.0, 0.0};  // [m/s], of the lattice through the deck's frame
  InitialFlow init_flow = InitialFlow::Rest;
  bool gauge_pressure = true;  // lbm::CouplingOptions::gauge_pressure: no spurious attraction
  long fields_every = 0;
  std::string fields_dir = "fields";
  std::string fields_units = "si";
  long checkpoint_every = 0;
  std::string checkpoint_file = "lbm_checkpoint.h5";
  std::optional<std::string> restart_from;
};

// Every keyword the parser accepts, in the order of the doc page's table
// (fix_lbm_coupling/doc/fix_lb_mbb.md; test lb_mbb_doc_keywords).
std::vector<std::string> lb_mbb_keywords();

// Parses the words after "lb/mbb". Throws InputError.
LbMbbOptions parse_lb_mbb_options(const std::vector<std::string>& words);

}  // namespace lbdem
