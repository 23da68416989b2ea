/* ----------------------------------------------------------------------
   fix lb/mbb: a fully resolved lattice Boltzmann fluid for the particles of
   a LIGGGHTS or LAMMPS simulation, coupled by Ladd's modified bounce-back
   (MBB). The same class compiles against either engine's Fix
   (engine/engine.h says what differs and where).

   The fix owns the lattice. It is built from the engine's box (one cell of
   size dx per lattice site, periodic or wall faces from `boundary`) and runs
   one LBM step every `subcycle` DEM steps (end_of_step). Parameters are SI
   and converted by lbdem::UnitConverter. Documentation:
   fix_lbm_coupling/doc/fix_lb_mbb.md.

   The atoms of the fix group are resolved particles: each LBM step maps
   them (owned and ghost atoms, so periodic images count) onto the lattice
   through lbm::ParticleCoupling, and the force and torque of that step,
   summed onto the owners by reverse communication, are held and added at
   every DEM step (post_force) with the particle-wall lubrication
   correction.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS

FixStyle(lb/mbb,FixLbMbb)

#else

#ifndef LBDEM_FIX_LB_MBB_H
#define LBDEM_FIX_LB_MBB_H

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "channel_flow_estimate.h"
#include "fix.h"
#include "implicit_lubrication.h"
#include "lbm/lubrication.h"
#include "lbm/particles.h"
#include "wall_lubrication.h"
#include "fluid_progress.h"
#include "lattice_frame.h"
#include "lattice_geometry.h"
#include "lb_mbb_options.h"
#include "lubrication_pair_list.h"
#include "unit_converter.h"

namespace lbm {
class Lattice;
class FieldWriter;
}

namespace LAMMPS_NS {

class FixLbMbb : public Fix {
 public:
  FixLbMbb(class LAMMPS *, int, char **);
  ~FixLbMbb() override;

  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void post_run() override;
  void post_force(int) override;

  // Per-atom storage of the held loads (see fix_lb_mbb_atoms.cpp).
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  // Restart (fix_lb_mbb_restart.cpp): the fluid checkpoint with every
  // LIGGGHTS restart file; the LBM step as global state (checked against
  // the checkpoint), the held loads as per-atom state of the restart file.
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  // Forward: velocities of ghost atoms; reverse: their loads to the owners.
  // The engines name the forward callbacks differently and count what the
  // packers return differently (engine/*/: per atom or in all).
#ifdef LBDEM_ENGINE_LAMMPS
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
#else
  int pack_comm(int, int *, double *, int, int *) override;
  void unpack_comm(int, int, double *) override;
#endif
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  // 1: LBM steps done, 2: fluid time [s], 3: largest lattice speed,
  // 4: expected centre-line speed of the particle-free channel (lattice; 0 if
  // the geometry is not a planar channel), 5-7: total fluid momentum [kg m/s],
  // 8-10: total held hydrodynamic force on the particles [N] (the momentum
  // the coming sub-cycle hands over is dt_LBM times it), 11: total fluid
  // mass [kg], 12: mean fluid density [kg/m^3], 13-15: total force of the
  // newest LBM step [N] (with force_average, half of it is still to come
  // beyond the held load: the momentum in transit is dt_LBM (held + newest/2).
  double compute_vector(int) override;

 private:
  // Set-up, in the constructor (fix_lb_mbb_setup.cpp).
  void require_supported_run() const;
  void parse_arguments(int narg, char **arg);
  lbdem::BoxDescription describe_box() const;
  void build_lattice();
  void check_hydrostatic_density() const;
  void check_boundary_speeds() const;
  void setup_particle_coupling();
  void report_setup();
  void report_expected_channel_flow();

  // Checks at the start of every run.
  void check_box_unchanged() const;
  void check_timestep() const;
  void check_particles() const;
  void group_radius_range(double &rmin, double &rmax) const;
  void resolve_contact_time();  // reports t_c / dt_DEM; subcycle auto picks lambda
  void set_subcycle(int lambda);
  void set_timestep(double dt);   // as fix dt/reset: elapsed time kept, integrators told
  void choose_next_cycle();       // adaptive: one DEM step or lambda for the next LBM step
  double cycle_timestep() const;
  int cycle_steps_ = 1;           // DEM steps in the current LBM step
  int cycle_done_ = 0;
  bool cycle_continues_ = false;  // a later run (or a restart) goes on with the cycle above
  long cycles_single_ = 0, cycles_subcycled_ = 0;
  void check_ghost_cutoff() const;
  // Atoms of the group must not vanish (fix_lb_mbb_checks.cpp).
  long global_group_count() const;
  void remember_group_atoms();
  void check_no_atoms_lost();
  void check_start_overlaps() const;
  void check_gravity_matches_deck() const;
  struct SeenAtom {
    long tag;
    double x[3];  // [m], at the last LBM step
  };
  std::vector<SeenAtom> last_seen_;
  long group_atoms_ = 0;
  bool first_run_ = true;

  // One LBM step (ARCHITECTURE.md, "One LBM step"): the particle pieces live in
  // fix_lb_mbb_particles.cpp, the sub-cycle in fix_lb_mbb_subcycle.cpp, the
  // lattice and coupling in lbm_solver.
  void advance_fluid_one_step();
  void map_particles_to_lattice();  // 1-2: solid cells, transitions, boundary links
  void check_particle_speeds() const;
  void step_lattice();              // 3-4: collide, stream, bounce back (lbm::Lattice)
  void collect_link_forces();       // 4: momentum exchange on the links (Ladd 1994)
  void hand_forces_to_dem();        // 5: force and torque held over the sub-cycle
  void remember_held_load();
  void start_single_step_with_new_load();
  std::vector<std::array<double, 6>> held_before_;  // per owned atom, the load held until this LBM step
  double load_total(int column) const;  // summed over the group, one column of hydro_
  // Every DEM step: Eq. 21-22 at the walls and, with lub_pairs, between
  // particles, implicit (fix_lb_mbb_lubrication.cpp).
  void add_lubrication();
  void add_wall_lubrication();  // add_lubrication without lub_pairs
  void check_force_order() const;
  void setup_pair_list();
  void update_pair_list();
  std::unique_ptr<lbdem::LubricationPairList> pair_list_;  // lub_pairs only
  std::vector<lbdem::PairPoint> pair_points_;
  struct LubricationState {  // per owned and ghost atom
    double w[3] = {0.0, 0.0, 0.0};  // end-of-kick velocity without lubrication [m/s]
    double rate = 0.0;              // damping rate dt S / m
  };
  struct PairDamper {
    int i, j;
    lbdem::Damper damper;
  };
  std::vector<LubricationState> lub_state_;
  std::vector<std::array<double, 3>> lub_walls_;  // per owned atom: the walls' K per axis
  std::vector<PairDamper> lub_pairs_;
  // What pack_comm sends: ghost motion before an LBM step, the
  // contact-free acceleration for the adaptive decision after it, or the
  // lubrication state in a DEM step.
  enum class CommMode { Motion, Acceleration, Lubrication };
  std::array<double, 3> contact_free_acceleration(int i) const;  // owned atom i [m/s^2]
  CommMode comm_mode_ = CommMode::Motion;
  // The packers behind the engines' callbacks; each returns the values per atom.
  int pack_ghost_state(int n, const int *list, double *buf);
  void unpack_ghost_state(int n, int first, const double *buf);
  int pack_ghost_loads(int n, int first, double *buf);
  void unpack_ghost_loads(int n, const int *list, const double *buf);
  void balance_gravity();           // fluid force opposing the particles' net weight
  void correct_fluid_mass();        // mass_correction: mean fluid density back to rho_0
  double fluid_volume_of(int i) const;  // volume of fluid atom i displaces [m^3]
  std::array<double, 3> force_per_particle_volume() const;  // drive and buoyancy [N/m^3]

  // Output.
  void print_progress_header();
  void print_progress();
  void message(const std::string &text) const;
  void warning(const std::string &text) const;
  [[noreturn]] void fail(const std::string &text) const;
  void also_on_stderr(const std::string &text) const;
  // For errors only this rank sees (a blow-up in its block): stops all ranks.
  [[noreturn]] void fail_here(const std::string &text) const;
  [[noreturn]] void fail_unstable(const lbm::StabilityError &e) const;
  void check_fluid_now() const;  // the watchdog outside its interval
  bool fluid_checked_at_start_ = false;  // the last run ended with a check

  lbdem::LbMbbOptions options_;
  std::optional<lbdem::UnitConverter> units_;
  lbdem::BoxDescription box_;
  lbdem::LatticeGeometry geometry_;      // the whole lattice
  lbdem::LatticeBlockRange block_;       // this rank's cells of it
  // Sums and maxima of the blocks' fluid figures over the ranks.
  long global_fluid_cells() const;
  std::array<double, 2> global_fluid_mass_and_cells() const;
  double global_max_lattice_speed() const;
  double global_mlups(const lbdem::ThroughputMeter &meter) const;
  std::array<double, 3> lattice_force_{0.0, 0.0, 0.0};
  lbdem::LatticeFrame frame_;  // frame_velocity: the lattice's frame in the deck's (lattice units)
  void move_particles_to_lattice_frame();
  std::optional<lbdem::ChannelAxes> channel_;
  double expected_u_max_lattice_ = 0.0;
  std::unique_ptr<lbm::Lattice> lattice_;
  std::unique_ptr<lbm::FieldWriter> field_writer_;
  void setup_field_output();
  void write_fields();

  // Checkpoint and restart (fix_lb_mbb_restart.cpp).
  void setup_restart();
  void read_fluid_checkpoint(const std::string &path);
  void write_fluid_checkpoint();
  void write_checkpoint_if_due();
  std::string checkpoint_path() const;
  long restored_lbm_step_ = -1;         // of the checkpoint read at set-up
  long long last_checkpoint_step_ = -1;  // DEM step and file of the last one written
  std::string last_checkpoint_path_;

  // Particles.
  // coupling mbb (lbm::ParticleCoupling) or psm (lbm::PartiallySaturatedCoupling)
  std::unique_ptr<lbm::ResolvedCoupling> coupling_;
  // The bounce-back coupling's memory between steps, for checkpoints; null with psm.
  const lbm::ParticleCoupling *bounce_back_coupling() const;
  lbm::ParticleCoupling *bounce_back_coupling();
  std::vector<lbm::Particle> particles_;  // this LBM step's list, owned and ghost atoms
  std::vector<int> particle_atom_;        // the atom index of each entry
  // Per atom [SI]: 0-2 held force, 3-5 held torque, 6-8 / 9-11 force and
  // torque of the newest LBM step (kept for force averaging).
  static constexpr int hydro_columns = 12;
  double **hydro_ = nullptr;
  // Per atom: velocity and angular velocity of ghost atoms, copied from
  // their owners just before an LBM step (LIGGGHTS' ghost velocities, if
  // communicated at all, lag half a step); with `adaptive`, columns 6-8 the
  // owner's contact-free acceleration after it.
  double **ghost_motion_ = nullptr;
  std::vector<lbdem::WallPlane> walls_;
  lbm::LubricationLaw lubrication_;
  double mu_ = 0.0;  // dynamic viscosity [Pa s]
  // Gravity components along periodic axes are balanced (buoyancy on the
  // particles, the opposite net weight on the fluid); the others act on
  // the fluid as rho_f g.
  std::array<double, 3> balanced_gravity_{0.0, 0.0, 0.0};
  // Gravity whose buoyancy -rho_f V g the fix adds to each particle: the
  // periodic axes' and, with fluid_weight no, the walled axes' too.
  std::array<double, 3> buoyancy_gravity_{0.0, 0.0, 0.0};

  lbdem::ThroughputMeter interval_meter_;  // since the last progress line
  lbdem::ThroughputMeter run_meter_;       // since the start of the run
  lbdem::ThroughputMeter mapping_meter_;      // particle mapping, cell transitions, links
  lbdem::ThroughputMeter forces_meter_;       // link forces, hand-over to the DEM, mass correction
  lbdem::ThroughputMeter lubrication_meter_;  // particle-wall and pair lubrication (every DEM step)
  std::chrono::steady_clock::time_point run_started_{};
  // Mean |y_r| = |2 y - D| / D of the particles and P_f, the fraction with
  // |y_r| >= 1/2 (Eq. 24), when the walls form one channel; false otherwise.
  bool channel_positions(double &mean_abs_yr, double &p_f) const;
  long run_first_lbm_step_ = 0;
  long long run_first_dem_step_ = 0;
};

}  // namespace LAMMPS_NS

#endif
#endif
