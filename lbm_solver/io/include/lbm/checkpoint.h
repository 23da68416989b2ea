// Checkpoints of a lattice (and of the particle coupling's memory of the
// last step), so a run can stop and resume exactly where it was:
//
//   lbm::write_checkpoint("run.h5", *lattice, &coupling, {{"dem_step", 4500}});
//   ...                                    // later, in a new process:
//   auto lattice = lbm::make_lattice(cfg);  // the same Config (any block layout)
//   lbm::ParticleCoupling coupling(*lattice, options);
//   lbm::CheckpointHeader h = lbm::read_checkpoint("run.h5", *lattice, &coupling);
//   // lattice->time() == h.time; coupling.map(particles) continues the run
//
// The file holds the global lattice: every rank writes and reads its own
// block (Config::decomposition) through hyperslabs of global arrays, so a
// checkpoint written on N ranks can be read on M. A restored lattice steps
// bit for bit like the one that was written. Layout: lbm_solver/io/README.md.
//
// Both calls are collective over the lattice's communicator (MPI_COMM_SELF
// for a lattice without decomposition); MPI must be initialised. Writes go to
// <path>.tmp and are renamed when complete, so a run killed mid-write leaves
// the previous checkpoint whole. Errors throw std::runtime_error on every
// rank, naming the file and what is wrong: reading refuses a file of another
// lattice size, stencil, Q, collision, tau, TRT magic parameter or storage
// precision, a corrupt or truncated file, and one whose data do not match
// their checksums (every dataset carries one: "checksum mismatch: the
// checkpoint is damaged", naming the dataset), before touching the lattice.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>

#include "lbm/lattice.h"
#include "lbm/particles.h"

namespace lbm {

struct CheckpointHeader {
  std::array<int, 3> lattice_size{0, 0, 0};  // global nx, ny, nz
  Stencil stencil = Stencil::D2Q9;
  int q = 0;
  Collision collision = Collision::BGK;
  double tau = 0.0;
  double magic = 0.0;
  // The body force when written. Not checked on reading: the lattice keeps
  // its own, so a run may resume with another forcing.
  std::array<double, 3> body_force{0.0, 0.0, 0.0};
  Precision precision = Precision::Double;
  long time = 0;  // LBM steps done
  // The caller's own integers, stored with the lattice (for example the
  // step count of the program driving it).
  std::map<std::string, std::int64_t> counters;
};

// `coupling` (optional): its memory of the last map(), see
// ParticleCoupling::previous_cover_tags().
void write_checkpoint(const std::string& path, const Lattice& lattice, const ParticleCoupling* coupling = nullptr,
                      const std::map<std::string, std::int64_t>& counters = {});

// Restores time, cell flags, moving-wall velocities and populations of the
// lattice's block, and, when `coupling` is given, its memory of the last
// map() (none if the file holds none). The lattice must have been made from
// the same Config (block layout aside); `coupling` must belong to it.
CheckpointHeader read_checkpoint(const std::string& path, Lattice& lattice, ParticleCoupling* coupling = nullptr);

}  // namespace lbm
