#include "lbm/field_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "atomic_file.h"
#include "block_tiling.h"
#include "collective_errors.h"
#include "hdf5_field_file.h"
#include "output_layout.h"
#include "xdmf_index.h"

namespace lbm {
namespace {

[[noreturn]] void reject(const std::string& what) {
  throw std::invalid_argument("lbm::FieldWriter: " + what);
}

// %g, not std::to_string's fixed six decimals (1e-9 would read 0.000000).
std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

void check_scale_value(const std::optional<double>& v, const char* name) {
  if (v && !(std::isfinite(*v) && *v > 0.0))
    reject(std::string("scale.") + name + " = " + number(*v) + " must be positive");
}

void check_config(const FieldWriterConfig& c) {
  const auto& n = c.lattice_size;
  if (n[0] < 1 || n[1] < 1 || n[2] < 1)
    reject("lattice_size " + std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " +
           std::to_string(n[2]) + " must be at least 1 in every direction");
  if (c.basename.empty() || c.basename.find('/') != std::string::npos)
    reject("basename '" + c.basename + "' must be a plain, non-empty file name");
  if (c.folder.empty()) reject("folder must not be empty (use \".\")");
  check_scale_value(c.scale.dx, "dx");
  check_scale_value(c.scale.dt, "dt");
  check_scale_value(c.scale.rho_f, "rho_f");
  if (c.units != OutputUnits::Lattice && !(c.scale.dx && c.scale.dt && c.scale.rho_f))
    reject(std::string("units '") + to_string(c.units) +
           "' need scale.dx, scale.dt and scale.rho_f; missing:" + (c.scale.dx ? "" : " dx") +
           (c.scale.dt ? "" : " dt") + (c.scale.rho_f ? "" : " rho_f"));
  if (!(c.density || c.velocity || c.flag || c.particle_id)) reject("no dataset selected");
}

std::string size_text(int nx, int ny, int nz) {
  return std::to_string(nx) + " x " + std::to_string(ny) + " x " + std::to_string(nz);
}

}  // namespace

FieldWriter::FieldWriter(const FieldWriterConfig& config, MPI_Comm comm) : config_(config) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) reject("MPI is not initialised (call MPI_Init first)");
  if (config_.block.size == std::array<int, 3>{0, 0, 0})
    config_.block.size = config_.lattice_size;

  MPI_Comm_dup(comm, &comm_);  // our collectives never mix with the caller's messages
  MPI_Comm_rank(comm_, &rank_);
  try {
    io::run_on_all(comm_, [&] { check_config(config_); });
    io::check_blocks_tile(comm_, config_.lattice_size, config_.block);
    io::run_on_root(comm_, [&] {
      std::error_code error;
      std::filesystem::create_directories(config_.folder, error);
      if (error) reject("cannot create folder '" + config_.folder + "': " + error.message());
    });
  } catch (...) {
    MPI_Comm_free(&comm_);
    throw;
  }
}

FieldWriter::~FieldWriter() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (!finalised && comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

std::string FieldWriter::file_name(long step) const {
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "_%08ld.h5", step);
  return config_.basename + suffix;
}

std::string FieldWriter::file_path(long step) const { return config_.folder + "/" + file_name(step); }

std::string FieldWriter::xdmf_path() const { return config_.folder + "/" + config_.basename + ".xdmf"; }

void FieldWriter::check_write_arguments(long step, double time, const Fields& fields,
                                        const std::vector<CellFlag>& flags,
                                        const std::vector<std::int32_t>* particle_ids) const {
  // Every rank must write the same step: compare with rank 0's.
  long root_step = step;
  double root_time = time;
  MPI_Bcast(&root_step, 1, MPI_LONG, 0, comm_);
  MPI_Bcast(&root_time, 1, MPI_DOUBLE, 0, comm_);
  io::run_on_all(comm_, [&] {
    if (step < 0) reject("step " + std::to_string(step) + " is negative");
    if (!std::isfinite(time)) reject("time of step " + std::to_string(step) + " is not finite");
    if (step != root_step || time != root_time)
      reject("rank " + std::to_string(rank_) + " writes step " + std::to_string(step) + " at time " +
             number(time) + ", rank 0 step " + std::to_string(root_step) + " at time " +
             number(root_time));
    const auto& s = config_.block.size;
    const std::size_t cells = config_.block.cells();
    if (fields.nx != s[0] || fields.ny != s[1] || fields.nz != s[2])
      reject("rank " + std::to_string(rank_) + " passes fields of " +
             size_text(fields.nx, fields.ny, fields.nz) + " cells for its block of " +
             size_text(s[0], s[1], s[2]));
    if (fields.rho.size() != cells || fields.ux.size() != cells || fields.uy.size() != cells ||
        fields.uz.size() != cells)
      reject("rank " + std::to_string(rank_) + ": the field arrays do not hold " +
             std::to_string(cells) + " values each");
    if (flags.size() != cells)
      reject("rank " + std::to_string(rank_) + " passes " + std::to_string(flags.size()) +
             " cell flags for " + std::to_string(cells) + " cells");
    if (config_.particle_id && !particle_ids)
      reject("particle_id output is on but write() got no particle ids");
    if (!config_.particle_id && particle_ids)
      reject("write() got particle ids but particle_id output is off");
    if (particle_ids && particle_ids->size() != cells)
      reject("rank " + std::to_string(rank_) + " passes " + std::to_string(particle_ids->size()) +
             " particle ids for " + std::to_string(cells) + " cells");
  });
}

void FieldWriter::write(long step, double time, const Fields& fields, const std::vector<CellFlag>& flags,
                        const std::vector<std::int32_t>* particle_ids) {
  check_write_arguments(step, time, fields, flags, particle_ids);
  const std::string path = file_path(step);
  const std::string temporary = io::temporary_path(path);
  try {
    io::write_field_file(temporary, comm_, config_, io::dataset_specs(config_), step, time,
                         {fields, flags, particle_ids});
    io::commit_file(comm_, temporary, path);
  } catch (...) {
    io::discard_temporary(comm_, temporary);  // the file under `path`, if any, stays as it was
    throw;
  }

  const auto at = std::lower_bound(entries_.begin(), entries_.end(), step,
                                   [](const Entry& e, long s) { return e.step < s; });
  if (at != entries_.end() && at->step == step)
    at->time = time;
  else
    entries_.insert(at, Entry{step, time});
  // The index is rewritten only once the file it adds is in place.
  write_index();
}

void FieldWriter::write(long step, double time, const Lattice& lattice,
                        const std::vector<std::int32_t>* particle_ids) {
  write(step, time, lattice.fields(), interior_flags(lattice), particle_ids);
}

void FieldWriter::write_index() {
  std::string text;
  if (rank_ == 0) {
    std::vector<io::IndexedStep> steps;
    // Names relative to the index, so the folder can be moved as a whole.
    for (const Entry& e : entries_) steps.push_back({e.step, e.time, file_name(e.step)});
    text = io::xdmf_text(config_.lattice_size, io::output_geometry(config_), io::dataset_specs(config_),
                         steps);
  }
  io::write_text_atomically(comm_, xdmf_path(), text);
}

std::vector<CellFlag> interior_flags(const Lattice& lattice) {
  const Config& c = lattice.config();
  const PaddedGrid& grid = lattice.grid();
  const CellFlag* flags = lattice.flag_data();
  std::vector<CellFlag> out;
  out.reserve(std::size_t(c.nx) * std::size_t(c.ny) * std::size_t(c.nz));
  for (int z = 0; z < c.nz; ++z)
    for (int y = 0; y < c.ny; ++y)
      for (int x = 0; x < c.nx; ++x) out.push_back(flags[grid.index(x, y, z)]);
  return out;
}

const char* to_string(OutputUnits units) {
  switch (units) {
    case OutputUnits::Lattice: return "lattice";
    case OutputUnits::SI: return "si";
    case OutputUnits::Both: return "both";
  }
  return "?";
}

}  // namespace lbm
