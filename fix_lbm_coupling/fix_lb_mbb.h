/* ----------------------------------------------------------------------
   fix lb/mbb: a fully resolved lattice Boltzmann fluid for the particles of
   a LIGGGHTS simulation, coupled by Ladd's modified bounce-back (MBB).

   The fix owns the lattice. It is built from the LIGGGHTS box (one cell of
   size dx per lattice site, periodic or wall faces from `boundary`) and runs
   one LBM step every `subcycle` DEM steps (end_of_step). Parameters are SI
   and converted by lbdem::UnitConverter. Documentation:
   fix_lbm_coupling/doc/fix_lb_mbb.md.

   Implemented: the fluid alone (a pure-fluid channel or box). Not yet: the
   particle coupling; a group holding atoms stops the run with an error.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS

FixStyle(lb/mbb,FixLbMbb)

#else

#ifndef LBDEM_FIX_LB_MBB_H
#define LBDEM_FIX_LB_MBB_H

#include <memory>
#include <optional>
#include <string>

#include "channel_flow_estimate.h"
#include "fix.h"
#include "fluid_progress.h"
#include "lattice_geometry.h"
#include "lb_mbb_options.h"
#include "unit_converter.h"

namespace lbm {
class Lattice;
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
  // 1: LBM steps done, 2: fluid time [s], 3: largest lattice speed,
  // 4: expected centre-line speed of the particle-free channel (lattice; 0 if
  // the geometry is not a planar channel).
  double compute_vector(int) override;

 private:
  // Set-up, in the constructor.
  void require_supported_run() const;
  void parse_arguments(int narg, char **arg);
  lbdem::BoxDescription describe_box() const;
  void build_lattice();
  void report_setup();
  void report_expected_channel_flow();

  // Checks at the start of every run.
  void check_box_unchanged() const;
  void check_timestep() const;
  void require_no_coupled_particles() const;

  // One LBM step (DESIGN.md, "One LBM step"). The fluid step exists; the
  // particle steps around it are separate pieces, each in its own file once
  // written, that these methods will call. Until then each of them stops the
  // run: require_no_coupled_particles() refuses a group with atoms before a
  // run starts, and atoms that arrive during a run reach these methods.
  void advance_fluid_one_step();
  bigint coupled_particle_count() const;
  void map_particles_to_lattice();  // 1: solid cells and boundary links
  void apply_cell_transitions();    // 2: covered / uncovered cells (Aidun, Lu & Ding 1998)
  void step_lattice();              // 3-4: collide, stream, bounce back (lbm::Lattice)
  void collect_link_forces();       // 4: momentum exchange on the links (Ladd 1994)
  void hand_forces_to_dem();        // 5: force and torque held over the sub-cycle
  [[noreturn]] void particle_coupling_missing(const char *piece) const;

  // Output.
  void print_progress_header();
  void print_progress();
  void message(const std::string &text) const;
  void warning(const std::string &text) const;
  [[noreturn]] void fail(const std::string &text) const;

  lbdem::LbMbbOptions options_;
  std::optional<lbdem::UnitConverter> units_;
  lbdem::BoxDescription box_;
  lbdem::LatticeGeometry geometry_;
  std::array<double, 3> lattice_force_{0.0, 0.0, 0.0};
  std::optional<lbdem::ChannelAxes> channel_;
  double expected_u_max_lattice_ = 0.0;
  std::unique_ptr<lbm::Lattice> lattice_;

  lbdem::ThroughputMeter interval_meter_;  // since the last progress line
  lbdem::ThroughputMeter run_meter_;       // since the start of the run
  long run_first_lbm_step_ = 0;
};

}  // namespace LAMMPS_NS

#endif
#endif
