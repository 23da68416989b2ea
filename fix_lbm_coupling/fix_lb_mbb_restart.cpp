// fix lb/mbb: checkpoint and restart.
//
// A resumable state has two halves written at the same DEM step: LIGGGHTS'
// restart file (atoms, contact history, and this fix's global and per-atom
// state) and the fluid checkpoint (lbm/checkpoint.h: populations, flags,
// the coupling's cover memory, the LBM and DEM step). The fix writes the
// checkpoint from write_restart(), which LIGGGHTS calls on every rank for
// every restart file it writes (write_restart command, restart command,
// signals), so the two halves always belong together; `checkpoint N` adds
// checkpoints every N LBM steps. The fluid is always at an LBM step
// boundary. A resumed run continues as a second `run` command in the same
// process would: LIGGGHTS recomputes the forces at its set-up, the fix adds
// the held loads (restored per atom) and goes on with the sub-cycle under
// way, as every run does (a restart file may be written inside one).
//
// Reading: the deck does read_restart, then defines the fix with
// restart_from; the constructor reads the checkpoint (refusing one of another
// DEM step), LIGGGHTS then hands over the global state (refused if its LBM
// step differs) and the per-atom loads.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>

#include "atom.h"
#include "comm.h"
#include "fix_lb_mbb.h"
#include "lbm/checkpoint.h"
#include "lbm/lattice.h"
#include "text_format.h"
#include "update.h"

using namespace LAMMPS_NS;
using lbdem::format;

namespace {

// Layout of the global state in the restart file (doubles, exact for these
// integers). Version first, so that a later layout can be told apart.
enum GlobalSlot { Version, LbmStep, CycleDone, CycleSteps, GlobalSlots };
constexpr double global_version = 1.0;

// Checkpoint counters holding the IEEE bits of the lattice frame's velocity
// (lattice units) per axis; written only for a moving frame.
std::string frame_counter_name(int axis) { return std::string("frame_velocity_") + "xyz"[axis] + "_bits"; }

}  // namespace

void FixLbMbb::setup_restart()
{
  restart_global = 1;
  restart_peratom = 1;
  atom->add_callback(1);
  if (options_.restart_from) read_fluid_checkpoint(*options_.restart_from);
}

std::string FixLbMbb::checkpoint_path() const
{
  std::string path = options_.checkpoint_file;
  const std::size_t star = path.find('*');
  if (star != std::string::npos) path.replace(star, 1, std::to_string(static_cast<long long>(update->ntimestep)));
  return path;
}

void FixLbMbb::read_fluid_checkpoint(const std::string &path)
{
  lbm::CheckpointHeader header;
  try {
    header = lbm::read_checkpoint(path, *lattice_, bounce_back_coupling());
  } catch (const std::exception &e) {
    fail(format("restart_from %s: %s", path.c_str(), e.what()));
  }
  // The lattice's frame (frame_velocity) is part of the fluid's state: its
  // walls slide at -U_f and its particles sit at x - U_f n.
  std::array<double, 3> stored{0.0, 0.0, 0.0};  // checkpoints without it: a lattice at rest
  for (int a = 0; a < 3; ++a) {
    const auto it = header.counters.find(frame_counter_name(a));
    if (it != header.counters.end()) std::memcpy(&stored[a], &it->second, sizeof(double));
  }
  if (stored != frame_.velocity()) {
    const std::array<double, 3> &u = frame_.velocity();
    fail(format("restart_from %s: the checkpoint's lattice moves at frame_velocity (%g, %g, %g) m/s, but this "
                "deck gives (%g, %g, %g) m/s: give the frame_velocity it was written with",
                path.c_str(), units_->velocity_to_si(stored[0]), units_->velocity_to_si(stored[1]),
                units_->velocity_to_si(stored[2]), units_->velocity_to_si(u[0]), units_->velocity_to_si(u[1]),
                units_->velocity_to_si(u[2])));
  }
  // A bounce-back checkpoint holds solid cells and the cover's memory; a
  // partially saturated one, fluid everywhere: neither continues the other.
  const auto method = header.counters.find("coupling_psm");
  const bool stored_psm = method != header.counters.end() && method->second == 1;
  const bool psm = options_.coupling == lbdem::LbMbbOptions::Coupling::PartiallySaturated;
  if (stored_psm != psm)
    fail(format("restart_from %s: the checkpoint was written with coupling %s, but this deck gives coupling %s: "
                "give the coupling it was written with",
                path.c_str(), stored_psm ? "psm" : "mbb", psm ? "psm" : "mbb"));
  const auto dem = header.counters.find("dem_step");
  if (dem == header.counters.end())
    fail(format("restart_from %s: the checkpoint holds no DEM step (it was not written by fix lb/mbb)", path.c_str()));
  if (dem->second != static_cast<long long>(update->ntimestep))
    fail(format("restart_from %s: the checkpoint was written at DEM step %lld, but the simulation is at DEM "
                "step %lld: read_restart the restart file written with it (or reset_timestep %lld for a "
                "fluid-only deck)",
                path.c_str(), static_cast<long long>(dem->second), static_cast<long long>(update->ntimestep),
                static_cast<long long>(dem->second)));
  restored_lbm_step_ = header.time;
  message(format("fluid restored from %s: LBM step %ld, DEM step %lld", path.c_str(), header.time,
                 static_cast<long long>(dem->second)));
}

void FixLbMbb::write_checkpoint_if_due()
{
  if (options_.checkpoint_every > 0 && lattice_->time() % options_.checkpoint_every == 0) write_fluid_checkpoint();
}

void FixLbMbb::write_fluid_checkpoint()
{
  const std::string path = checkpoint_path();
  const long long step = update->ntimestep;
  if (step == last_checkpoint_step_ && path == last_checkpoint_path_) return;  // checkpoint N and a restart at one step
  const double start = MPI_Wtime();
  try {
    std::map<std::string, std::int64_t> counters{{"dem_step", step}};
    for (int a = 0; a < 3; ++a) {  // the frame's velocity, bit for bit (the counters are integers)
      std::int64_t bits;
      std::memcpy(&bits, &frame_.velocity()[std::size_t(a)], sizeof(double));
      if (frame_.moving()) counters[frame_counter_name(a)] = bits;
    }
    if (options_.coupling == lbdem::LbMbbOptions::Coupling::PartiallySaturated) counters["coupling_psm"] = 1;
    lbm::write_checkpoint(path, *lattice_, bounce_back_coupling(), counters);
  } catch (const std::exception &e) {
    fail(format("writing the checkpoint at LBM step %ld failed: %s", lattice_->time(), e.what()));
  }
  last_checkpoint_step_ = step;
  last_checkpoint_path_ = path;
  if (comm->me != 0) return;
  std::error_code error;
  const double mb = double(std::filesystem::file_size(path, error)) / 1e6;
  message(format("checkpoint of LBM step %ld, DEM step %lld written to %s (%.3g MB, %.3g s)", lattice_->time(),
                 step, path.c_str(), error ? 0.0 : mb, MPI_Wtime() - start));
}

/* ----------------------------------------------------------------------
   LIGGGHTS restart files
------------------------------------------------------------------------- */

// Called on every rank (fp is rank 0's file), so the collective checkpoint
// can be written here.
void FixLbMbb::write_restart(FILE *fp)
{
  write_fluid_checkpoint();
  if (comm->me != 0) return;
  double state[GlobalSlots];
  state[Version] = global_version;
  state[LbmStep] = double(lattice_->time());
  state[CycleDone] = cycle_done_;
  state[CycleSteps] = cycle_steps_;
  const int size = GlobalSlots * sizeof(double);
  std::fwrite(&size, sizeof(int), 1, fp);
  std::fwrite(state, sizeof(double), GlobalSlots, fp);
}

void FixLbMbb::restart(char *buf)
{
  double state[GlobalSlots];
  std::memcpy(state, buf, sizeof state);
  if (state[Version] != global_version)
    fail(format("the restart file holds fix lb/mbb state of layout %g; this build reads layout %g", state[Version],
                global_version));
  const long lbm_step = long(state[LbmStep]);
  if (!options_.restart_from) {
    if (lbm_step > 0)
      warning(format("the restart file was written at LBM step %ld, but without restart_from the fluid starts "
                     "again from rest; give 'restart_from %s' (the checkpoint written with it)",
                     lbm_step, options_.checkpoint_file.c_str()));
    return;
  }
  if (lbm_step != restored_lbm_step_)
    fail(format("restart_from %s holds LBM step %ld, but the restart file was written at LBM step %ld: give the "
                "checkpoint written with that restart file",
                options_.restart_from->c_str(), restored_lbm_step_, lbm_step));
  // The sub-cycle under way goes on, as after a run command, if this deck
  // sub-cycles as the written one did.
  const int done = int(state[CycleDone]), steps = int(state[CycleSteps]);
  const bool same = steps == options_.subcycle || (options_.adaptive && steps == 1);
  if (same) {
    cycle_done_ = done;
    cycle_steps_ = steps;
    cycle_continues_ = true;
  }
  if (done != 0)
    message(format("the restart file was written %d DEM steps into a sub-cycle of %d: %s", done, steps,
                   same ? "this run completes it" : "subcycle differs, this run starts a fresh one"));
}

int FixLbMbb::pack_restart(int i, double *buf)
{
  buf[0] = hydro_columns + 1;  // LIGGGHTS' convention: the count, itself included
  for (int c = 0; c < hydro_columns; ++c) buf[1 + c] = hydro_[i][c];
  return hydro_columns + 1;
}

// The values of the nth fix with per-atom restart data follow those of the
// fixes before it, each led by its count.
void FixLbMbb::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
  ++m;
  for (int c = 0; c < hydro_columns; ++c) hydro_[nlocal][c] = extra[nlocal][m++];
}

int FixLbMbb::size_restart(int) { return hydro_columns + 1; }

int FixLbMbb::maxsize_restart() { return hydro_columns + 1; }
