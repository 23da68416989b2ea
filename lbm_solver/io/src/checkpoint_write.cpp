// write_checkpoint (lbm/checkpoint.h): the lattice's parameters as root
// attributes, then its block of each global array with the array's checksum
// (block_checksum.h), into <path>.tmp, renamed when complete.
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "atomic_file.h"
#include "block_checksum.h"
#include "checkpoint_layout.h"
#include "collective_errors.h"
#include "hdf5_checked.h"
#include "lbm/checkpoint.h"

namespace lbm {

namespace {

void write_header(const io::OpenFile& f, const Lattice& lattice, const io::BlockShape& shape,
                  const std::map<std::string, std::int64_t>& counters) {
  const Config& c = lattice.config();
  const int version = io::checkpoint_version, q = lattice.q();
  const long long time = lattice.time();
  io::write_string_attribute(f, f.id, "/", "format", io::checkpoint_format);
  io::write_attribute(f, f.id, "/", "format_version", H5T_STD_I32LE, H5T_NATIVE_INT, 1, &version);
  io::write_attribute(f, f.id, "/", "lattice_size", H5T_STD_I32LE, H5T_NATIVE_INT, 3, shape.lattice_size.data());
  io::write_string_attribute(f, f.id, "/", "stencil", to_string(c.stencil));
  io::write_attribute(f, f.id, "/", "q", H5T_STD_I32LE, H5T_NATIVE_INT, 1, &q);
  io::write_string_attribute(f, f.id, "/", "collision", to_string(c.collision));
  io::write_attribute(f, f.id, "/", "tau", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 1, &c.tau);
  io::write_attribute(f, f.id, "/", "magic", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 1, &c.magic);
  io::write_attribute(f, f.id, "/", "body_force", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, c.body_force.data());
  io::write_string_attribute(f, f.id, "/", "precision", to_string(c.precision));
  io::write_attribute(f, f.id, "/", "time", H5T_STD_I64LE, H5T_NATIVE_LLONG, 1, &time);

  const std::string what = "group '/" + std::string(io::counters_group) + "'";
  io::Handle group(io::checked(H5Gcreate2(f.id, io::counters_group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                               "H5Gcreate2", what, f.path),
                   H5Gclose);
  for (const auto& [name, value] : counters) {
    const long long v = value;
    io::write_attribute(f, group.get(), what, name.c_str(), H5T_STD_I64LE, H5T_NATIVE_LLONG, 1, &v);
  }
  group.close("H5Gclose", what, f.path);
}

bool any_moving_wall(const Lattice& lattice, MPI_Comm comm) {
  int any = 0;
  io::for_each_block_cell(lattice, [&](int x, int y, int z, std::size_t) {
    any |= lattice.flag(x, y, z) == CellFlag::MovingWall ? 1 : 0;
  });
  MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_LOR, comm);
  return any != 0;
}

// Writes one dataset and its checksum (block_checksum.h), the sum of every
// rank's share: the attribute is the same on every rank, as parallel HDF5
// requires of what all ranks write.
template <class T>
void write_dataset_with_checksum(const io::OpenFile& f, MPI_Comm comm, hid_t transfer, const char* name,
                                 const io::BlockShape& shape, hid_t file_type, hid_t memory_type,
                                 const std::vector<T>& values, const char* attribute = nullptr,
                                 const char* text = nullptr) {
  const std::uint64_t checksum = io::sum_over_ranks(comm, io::block_checksum(shape, values.data()));
  io::write_block_dataset(f, transfer, name, shape, file_type, memory_type, values.data(),
                          [&](hid_t dataset, const std::string& what) {
                            io::write_attribute(f, dataset, what, io::checksum_attribute, H5T_STD_U64LE,
                                                H5T_NATIVE_UINT64, 1, &checksum);
                            if (attribute) io::write_string_attribute(f, dataset, what, attribute, text);
                          });
}

void write_datasets(const io::OpenFile& f, MPI_Comm comm, hid_t transfer, const Lattice& lattice,
                    const ParticleCoupling* coupling, bool moving_walls) {
  const int q = lattice.q();
  const io::BlockShape cells = io::lattice_block(lattice, 1);
  const std::size_t n = cells.block.cells();
  {
    std::vector<double> g(n * std::size_t(q));
    io::for_each_block_cell(lattice, [&](int x, int y, int z, std::size_t k) {
      lattice.read_shifted_cell(x, y, z, &g[k * std::size_t(q)]);
    });
    write_dataset_with_checksum(f, comm, transfer, io::populations_dataset, io::lattice_block(lattice, q),
                                H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, g, "meaning",
                                "f_i - w_i: each cell's populations of its next collision minus the rest weights");
  }
  std::vector<std::uint8_t> flags(n);
  io::for_each_block_cell(lattice, [&](int x, int y, int z, std::size_t k) {
    flags[k] = std::uint8_t(lattice.flag(x, y, z));
  });
  write_dataset_with_checksum(f, comm, transfer, io::flag_dataset, cells, H5T_STD_U8LE, H5T_NATIVE_UINT8, flags,
                              "values", "0 Fluid, 1 Wall, 2 MovingWall, 3 Obstacle");
  if (moving_walls) {
    std::vector<double> u(3 * n, 0.0);
    io::for_each_block_cell(lattice, [&](int x, int y, int z, std::size_t k) {
      if (flags[k] != std::uint8_t(CellFlag::MovingWall)) return;
      const std::array<double, 3> w = lattice.wall_velocity(x, y, z);
      for (int a = 0; a < 3; ++a) u[3 * k + std::size_t(a)] = w[std::size_t(a)];
    });
    write_dataset_with_checksum(f, comm, transfer, io::wall_velocity_dataset, io::lattice_block(lattice, 3),
                                H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, u);
  }
  if (coupling) {
    const std::vector<std::int64_t> tags = coupling->previous_cover_tags();
    write_dataset_with_checksum(f, comm, transfer, io::cover_tag_dataset, cells, H5T_STD_I64LE, H5T_NATIVE_INT64,
                                tags);
  }
}

}  // namespace

void write_checkpoint(const std::string& path, const Lattice& lattice, const ParticleCoupling* coupling,
                      const std::map<std::string, std::int64_t>& counters) {
  const MPI_Comm comm = io::lattice_comm(lattice);
  // Every rank must pass the same coupling choice, or the collective
  // dataset creation would differ between ranks.
  int with_coupling = coupling ? 1 : 0, all = 0;
  MPI_Allreduce(&with_coupling, &all, 1, MPI_INT, MPI_MIN, comm);
  io::run_on_all(comm, [&] {
    if (all != with_coupling) throw std::invalid_argument("lbm::write_checkpoint: some ranks pass a coupling, some not");
  });
  const bool moving_walls = any_moving_wall(lattice, comm);
  const std::string temporary = io::temporary_path(path);
  const std::array<int, 3> n = io::lattice_block(lattice, 1).lattice_size;
  const std::uint64_t cells = std::uint64_t(n[0]) * std::uint64_t(n[1]) * std::uint64_t(n[2]);
  const std::uint64_t reserve = io::reserve_bytes(
      cells * (8 * std::uint64_t(lattice.q()) + 1 + (moving_walls ? 24 : 0) + (all ? 8 : 0)));
  try {
    {
      // A full disk must fail before HDF5 holds the file (atomic_file.h).
      io::reserve_space(comm, temporary, reserve);
      io::Handle access(io::checked(io::mpio_file_access(comm, temporary), "H5Pcopy", "file access list", temporary),
                        H5Pclose);
      io::Handle file(io::checked(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()),
                                  "H5Fcreate", "", temporary),
                      H5Fclose);
      io::reserve_space(comm, temporary, reserve);  // again: H5Fcreate truncated the file
      io::Handle transfer(io::checked(io::collective_transfer(temporary), "H5Pcopy", "transfer list", temporary),
                          H5Pclose);
      const io::OpenFile f{file.get(), temporary};
      write_header(f, lattice, io::lattice_block(lattice, 1), counters);
      write_datasets(f, comm, transfer.get(), lattice, coupling, moving_walls);
      file.close("H5Fclose", "", temporary);
    }
    io::commit_file(comm, temporary, path);
  } catch (...) {
    io::discard_temporary(comm, temporary);  // the checkpoint under `path`, if any, stays as it was
    throw;
  }
}

}  // namespace lbm
