// fix lb/mbb: output: fluid fields (HDF5 files with an XDMF index, through
// lbm::FieldWriter) every `fields` LBM steps, the progress lines and the
// figures summed over the ranks, messages, warnings and errors.
#include <sys/stat.h>

#include <chrono>
#include <cinttypes>
#include <cstdio>

#include "comm.h"
#include "engine/engine.h"
#include "fix_lb_mbb.h"
#include "lbm/field_writer.h"
#include "lbm/lattice.h"
#include "text_format.h"
#include "update.h"

using namespace LAMMPS_NS;
using lbdem::format;

void FixLbMbb::setup_field_output()
{
  if (options_.fields_every <= 0) return;
  lbm::FieldWriterConfig out;
  out.folder = options_.fields_dir;
  out.basename = "fluid";
  out.lattice_size = {geometry_.cells[0], geometry_.cells[1], geometry_.cells[2]};
  out.block.offset = block_.offset;  // each rank writes its own block
  out.block.size = block_.size;
  out.scale.dx = geometry_.dx;
  out.scale.dt = units_->dt();
  out.scale.rho_f = units_->rho_f();
  out.scale.origin = geometry_.origin;
  out.units = options_.fields_units == "si"        ? lbm::OutputUnits::SI
              : options_.fields_units == "lattice" ? lbm::OutputUnits::Lattice
                                                   : lbm::OutputUnits::Both;
  try {
    field_writer_ = std::make_unique<lbm::FieldWriter>(out, world);
  } catch (const std::exception &e) {
    fail(lbdem::format("cannot set up the field output in '%s': %s", options_.fields_dir.c_str(), e.what()));
  }
  message(lbdem::format("fluid fields every %ld LBM steps to %s/fluid_*.h5, index %s", options_.fields_every,
                        options_.fields_dir.c_str(), field_writer_->xdmf_path().c_str()));
}

void FixLbMbb::write_fields()
{
  if (!field_writer_ || lattice_->time() % options_.fields_every != 0) return;
  const double time = options_.fields_units == "lattice" ? double(lattice_->time())
                                                         : units_->time_to_si(double(lattice_->time()));
  check_fluid_now();  // no garbage in the files
  try {
    if (frame_.moving()) {
      // In the deck's frame (lattice_frame.h): velocities plus U_f, cells
      // placed to the nearest cell of where the moving lattice has taken them.
      lbm::Fields fields = lattice_->fields();
      std::vector<lbm::CellFlag> flags = lbm::interior_flags(*lattice_);
      lbdem::fields_to_deck_frame(fields, flags, frame_, lattice_->time());
      field_writer_->write(lattice_->time(), time, fields, flags);
    } else {
      field_writer_->write(lattice_->time(), time, *lattice_);
    }
  } catch (const std::exception &e) {
    fail(lbdem::format("writing the fluid fields at LBM step %ld failed: %s", lattice_->time(), e.what()));
  }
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

