// Fluid field output: one HDF5 file per output step plus an XDMF index of
// the whole time series, so that ParaView opens the series at once.
//
//   lbm::FieldWriterConfig out;
//   out.folder = "out";  out.basename = "fluid";
//   out.lattice_size = {500, 100, 1};
//   out.scale.dx = 1e-5; out.scale.dt = 1e-6; out.scale.rho_f = 1000;  // optional
//   out.units = lbm::OutputUnits::Both;
//   lbm::FieldWriter writer(out);                  // MPI_COMM_WORLD, whole lattice
//   ...
//   writer.write(lat->time(), lat->time() * 1e-6, *lat);
//
// writes out/fluid_00000000.h5, out/fluid_00000100.h5, ... and rewrites
// out/fluid.xdmf after each file. Both are written under a temporary name and
// renamed, so a run killed mid-write leaves the previous files whole.
//
// Parallel: every rank of the communicator constructs the writer with its own
// block (the cells it owns, interior only) and calls write() with the fields
// of that block; the blocks must tile the global lattice. Each rank writes its
// block with collective MPI-IO hyperslab writes into the shared file.
// Constructor and write() are collective.
//
// Layout of one file (C order, z slowest; 2D lattices have nz = 1):
//   /density      (nz, ny, nx)     float64 (float32 with single_precision)
//   /velocity     (nz, ny, nx, 3)  float64 (float32 with single_precision)
//   /flag         (nz, ny, nx)     uint8, the CellFlag values
//   /particle_id  (nz, ny, nx)     int32, as the caller gives them
//   with units = Both also /density_si and /velocity_si (the plain names
//   then hold lattice units). Every dataset has a string attribute "units":
//   "lattice", "kg/m^3", "m/s" or "none". Root attributes: step, time,
//   time_units, lattice_size (nx, ny, nz), units, and dx [m], dt [s],
//   rho_f [kg/m^3], origin [m] when the scale is given.
//
// The writer writes what it is given. lbm::Lattice::fields() reports rho = 1
// and u = 0 in solid cells (Wall, MovingWall, Obstacle); mask them with
// /flag when averaging.
#pragma once

#include <mpi.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lbm/lattice.h"

namespace lbm {

enum class OutputUnits { Lattice, SI, Both };

// Lattice-to-SI conversion. Leave all unset for lattice units only; SI and
// Both output need dx, dt and rho_f.
struct UnitScale {
  std::optional<double> dx;     // lattice spacing [m]
  std::optional<double> dt;     // time step [s]
  std::optional<double> rho_f;  // fluid density [kg/m^3] that lattice density 1 stands for
  std::array<double, 3> origin{0.0, 0.0, 0.0};  // corner of cell (0,0,0) [m], SI geometry only
};

// The cells a rank writes: offset <= (x, y, z) < offset + size in the global
// lattice. A size of {0, 0, 0} stands for the whole lattice (one rank); a
// rank without cells gives a size with a zero in it, e.g. {0, ny, nz}.
struct LatticeBlock {
  std::array<int, 3> offset{0, 0, 0};
  std::array<int, 3> size{0, 0, 0};
  std::size_t cells() const { return std::size_t(size[0]) * std::size_t(size[1]) * std::size_t(size[2]); }
};

struct FieldWriterConfig {
  std::string folder = ".";      // created if missing
  std::string basename = "fluid";
  std::array<int, 3> lattice_size{1, 1, 1};  // global nx, ny, nz (nz = 1 in 2D)
  LatticeBlock block;            // this rank's cells; default: the whole lattice
  UnitScale scale;
  OutputUnits units = OutputUnits::Lattice;
  // Which datasets to write.
  bool density = true;
  bool velocity = true;
  bool flag = true;
  bool particle_id = false;      // then write() needs the per-cell ids
  bool single_precision = false;  // store density and velocity as float32
};

class FieldWriter {
 public:
  // Collective over `comm` (duplicated; MPI must be initialised and stay so
  // until the writer is destroyed). Checks the configuration and that the
  // ranks' blocks tile the lattice, and creates the folder.
  explicit FieldWriter(const FieldWriterConfig& config, MPI_Comm comm = MPI_COMM_WORLD);
  ~FieldWriter();
  FieldWriter(const FieldWriter&) = delete;
  FieldWriter& operator=(const FieldWriter&) = delete;

  // Writes <basename>_<step>.h5 and rewrites <basename>.xdmf. `fields` and
  // `flags` (and `particle_ids`) cover this rank's block, index
  // x + nx * (y + ny * z) of the block. `time` is in seconds for SI and Both
  // output, in lattice time steps otherwise. All ranks pass the same step and
  // time. Writing a step again replaces its file and index entry.
  void write(long step, double time, const Fields& fields, const std::vector<CellFlag>& flags,
             const std::vector<std::int32_t>* particle_ids = nullptr);
  // The same with the fields and flags of `lattice`, whose size is the block.
  void write(long step, double time, const Lattice& lattice,
             const std::vector<std::int32_t>* particle_ids = nullptr);

  std::string file_name(long step) const;  // <basename>_<step, 8 digits>.h5
  std::string file_path(long step) const;  // <folder>/<file_name>
  std::string xdmf_path() const;
  const FieldWriterConfig& config() const { return config_; }

 private:
  struct Entry {
    long step;
    double time;
  };
  void check_write_arguments(long step, double time, const Fields& fields,
                             const std::vector<CellFlag>& flags,
                             const std::vector<std::int32_t>* particle_ids) const;
  void write_index();

  FieldWriterConfig config_;
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0;
  std::vector<Entry> entries_;  // written steps, ascending
};

// The flag of every interior cell of `lattice`, index x + nx * (y + ny * z).
std::vector<CellFlag> interior_flags(const Lattice& lattice);

const char* to_string(OutputUnits units);

}  // namespace lbm
