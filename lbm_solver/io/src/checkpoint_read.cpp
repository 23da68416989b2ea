// read_checkpoint (lbm/checkpoint.h): the header is read and compared with
// the lattice first (a mismatch names every parameter that differs), then
// every dataset is read and checked against its checksum, and only then is
// the lattice touched: the time first, because where write_cell puts a
// cell's populations depends on the parity of the time (AA pattern), then
// the cells.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "block_checksum.h"
#include "checkpoint_layout.h"
#include "collective_errors.h"
#include "hdf5_checked.h"
#include "lbm/checkpoint.h"

namespace lbm {

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw std::runtime_error("lbm::read_checkpoint: '" + path + "' " + why);
}

std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string size_text(const std::array<int, 3>& n) {
  return std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " + std::to_string(n[2]);
}

template <class E>
E parse_name(const io::OpenFile& f, const char* attribute, std::initializer_list<E> values) {
  const std::string text = io::read_string_attribute(f, f.id, "/", attribute);
  for (E e : values)
    if (text == to_string(e)) return e;
  refuse(f.path, "is corrupt: attribute '" + std::string(attribute) + "' is '" + text + "'");
}

CheckpointHeader read_header(const io::OpenFile& f) {
  if (!io::has_attribute(f, f.id, "format") ||
      io::read_string_attribute(f, f.id, "/", "format") != io::checkpoint_format)
    refuse(f.path, "is not an lbm_solver checkpoint (no format attribute '" + std::string(io::checkpoint_format) + "')");
  int version = 0;
  io::read_attribute(f, f.id, "/", "format_version", H5T_NATIVE_INT, 1, &version);
  // Version 1 had no checksums: refused rather than read unverified, since a
  // damaged file would resume the run into a wrong state without a word.
  if (version == 1)
    refuse(f.path, "has checkpoint format version 1, written before checkpoints carried checksums; this build "
                   "reads version " + std::to_string(io::checkpoint_version) +
                   " only, so that a damaged file cannot resume a run: resume it with the build that wrote it, "
                   "or start the run again");
  if (version != io::checkpoint_version)
    refuse(f.path, "has checkpoint format version " + std::to_string(version) + "; this build reads version " +
                       std::to_string(io::checkpoint_version));
  CheckpointHeader h;
  io::read_attribute(f, f.id, "/", "lattice_size", H5T_NATIVE_INT, 3, h.lattice_size.data());
  h.stencil = parse_name(f, "stencil", {Stencil::D2Q9, Stencil::D3Q19});
  io::read_attribute(f, f.id, "/", "q", H5T_NATIVE_INT, 1, &h.q);
  h.collision = parse_name(f, "collision", {Collision::BGK, Collision::TRT});
  io::read_attribute(f, f.id, "/", "tau", H5T_NATIVE_DOUBLE, 1, &h.tau);
  io::read_attribute(f, f.id, "/", "magic", H5T_NATIVE_DOUBLE, 1, &h.magic);
  io::read_attribute(f, f.id, "/", "body_force", H5T_NATIVE_DOUBLE, 3, h.body_force.data());
  h.precision = parse_name(f, "precision", {Precision::Double, Precision::Single});
  long long time = 0;
  io::read_attribute(f, f.id, "/", "time", H5T_NATIVE_LLONG, 1, &time);
  if (time < 0) refuse(f.path, "is corrupt: time " + std::to_string(time) + " is negative");
  h.time = long(time);

  const std::string what = "group '/" + std::string(io::counters_group) + "'";
  io::Handle group(io::checked(H5Gopen2(f.id, io::counters_group, H5P_DEFAULT), "H5Gopen2", what, f.path), H5Gclose);
  H5O_info_t info;
  io::check(H5Oget_info(group.get(), &info), "H5Oget_info", what, f.path);
  for (hsize_t i = 0; i < info.num_attrs; ++i) {
    char name[256];
    if (H5Aget_name_by_idx(group.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT) < 0)
      io::throw_hdf5_error("H5Aget_name_by_idx", what, f.path);
    long long v = 0;
    io::read_attribute(f, group.get(), what, name, H5T_NATIVE_LLONG, 1, &v);
    h.counters[name] = v;
  }
  return h;
}

bool same_parameter(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

// Every difference at once, so a user fixes the deck in one go.
void check_matches(const std::string& path, const CheckpointHeader& h, const Lattice& lattice,
                   const io::BlockShape& shape) {
  const Config& c = lattice.config();
  std::string diff;
  auto differs = [&](const std::string& what, const std::string& file, const std::string& here) {
    diff += (diff.empty() ? "" : "; ") + what + " " + file + " (this lattice: " + here + ")";
  };
  if (h.lattice_size != shape.lattice_size) differs("lattice size", size_text(h.lattice_size), size_text(shape.lattice_size));
  if (h.stencil != c.stencil) differs("stencil", to_string(h.stencil), to_string(c.stencil));
  if (h.q != lattice.q()) differs("Q", std::to_string(h.q), std::to_string(lattice.q()));
  if (h.collision != c.collision) differs("collision", to_string(h.collision), to_string(c.collision));
  if (!same_parameter(h.tau, c.tau)) differs("tau", number(h.tau), number(c.tau));
  if (c.collision == Collision::TRT && h.collision == Collision::TRT && !same_parameter(h.magic, c.magic))
    differs("TRT magic parameter", number(h.magic), number(c.magic));
  if (h.precision != c.precision) differs("precision", to_string(h.precision), to_string(c.precision));
  if (!diff.empty()) refuse(path, "was written by another lattice: " + diff);
}

// A dataset's block, read and verified against the dataset's checksum
// (block_checksum.h): a file damaged anywhere in the data is refused here,
// by every rank alike, as the ranks' shares are summed before comparing.
template <class T>
std::vector<T> read_verified(const io::OpenFile& f, MPI_Comm comm, hid_t transfer, const char* name,
                             const io::BlockShape& shape, hid_t memory_type) {
  std::vector<T> values(shape.block.cells() * std::size_t(shape.components));
  io::read_block_dataset(f, transfer, name, shape, memory_type, values.data());
  const std::string what = "dataset '/" + std::string(name) + "'";
  io::Handle dataset(io::checked(H5Dopen2(f.id, name, H5P_DEFAULT), "H5Dopen2", what, f.path), H5Dclose);
  if (!io::has_attribute(f, dataset.get(), io::checksum_attribute))
    throw std::runtime_error("lbm::read_checkpoint: '" + f.path + "', " + what +
                             ": no checksum attribute: the checkpoint is damaged");
  std::uint64_t stored = 0;
  io::read_attribute(f, dataset.get(), what, io::checksum_attribute, H5T_NATIVE_UINT64, 1, &stored);
  const std::uint64_t computed = io::sum_over_ranks(comm, io::block_checksum(shape, values.data()));
  if (computed != stored) {
    char numbers[96];
    std::snprintf(numbers, sizeof numbers, "its data sum to %016llx, its checksum says %016llx",
                  static_cast<unsigned long long>(computed), static_cast<unsigned long long>(stored));
    throw std::runtime_error("lbm::read_checkpoint: '" + f.path + "', " + what +
                             ": checksum mismatch: the checkpoint is damaged (" + numbers + ")");
  }
  return values;
}

// The cells of this rank's block, every dataset verified before any of it
// reaches the lattice.
struct CellData {
  std::vector<std::uint8_t> flags;
  std::vector<double> wall_velocity;  // empty: the file has none
  std::vector<double> populations;
  std::vector<std::int64_t> cover_tags;  // empty: the file has none, or no coupling is restored
};

CellData read_cells(const io::OpenFile& f, hid_t transfer, const Lattice& lattice, bool with_coupling) {
  const MPI_Comm comm = io::lattice_comm(lattice);
  const io::BlockShape cells = io::lattice_block(lattice, 1);
  CellData d;
  d.flags = read_verified<std::uint8_t>(f, comm, transfer, io::flag_dataset, cells, H5T_NATIVE_UINT8);
  // After the checksum, a flag out of range is a writer's fault, not damage.
  for (std::uint8_t v : d.flags)
    if (v > std::uint8_t(CellFlag::Obstacle)) refuse(f.path, "is corrupt: cell flag " + std::to_string(v) + " in /flag");
  if (io::has_dataset(f, io::wall_velocity_dataset))
    d.wall_velocity = read_verified<double>(f, comm, transfer, io::wall_velocity_dataset,
                                            io::lattice_block(lattice, 3), H5T_NATIVE_DOUBLE);
  d.populations = read_verified<double>(f, comm, transfer, io::populations_dataset,
                                        io::lattice_block(lattice, lattice.q()), H5T_NATIVE_DOUBLE);
  if (with_coupling && io::has_dataset(f, io::cover_tag_dataset))
    d.cover_tags = read_verified<std::int64_t>(f, comm, transfer, io::cover_tag_dataset, cells, H5T_NATIVE_INT64);
  return d;
}

void restore_cells(const CellData& d, Lattice& lattice, ParticleCoupling* coupling) {
  const std::size_t q = std::size_t(lattice.q());
  io::for_each_block_cell(lattice, [&](int x, int y, int z, std::size_t k) {
    lattice.set_flag(x, y, z, CellFlag(d.flags[k]));
  });
  if (!d.wall_velocity.empty())
    io::for_each_block_cell(lattice, [&](int x, int y, int z, std::size_t k) {
      const double* u = &d.wall_velocity[3 * k];
      if (d.flags[k] == std::uint8_t(CellFlag::MovingWall)) lattice.set_wall_velocity(x, y, z, {u[0], u[1], u[2]});
    });
  io::for_each_block_cell(lattice, [&](int x, int y, int z, std::size_t k) {
    lattice.write_shifted_cell(x, y, z, &d.populations[k * q]);
  });
  if (!coupling) return;
  if (d.cover_tags.empty())
    coupling->restore_previous_cover(std::vector<std::int64_t>(d.flags.size(), -1));  // none covered
  else
    coupling->restore_previous_cover(d.cover_tags);
}

}  // namespace

CheckpointHeader read_checkpoint(const std::string& path, Lattice& lattice, ParticleCoupling* coupling) {
  const MPI_Comm comm = io::lattice_comm(lattice);
  io::run_on_root(comm, [&] {
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) refuse(path, "does not exist (no checkpoint file there)");
  });
  const io::BlockShape shape = io::lattice_block(lattice, 1);
  CheckpointHeader header;
  // The ranks read the same file and metadata, so they fail alike; failures
  // of HDF5 calls (a truncated or damaged file) are reported as unreadable.
  try {
    io::Handle access(io::checked(io::mpio_file_access(comm, path), "H5Pcopy", "file access list", path), H5Pclose);
    // A damaged file is an expected failure here: our message says why, so
    // HDF5's own stack print to stderr is suppressed for the open.
    hid_t opened = -1;
    H5E_BEGIN_TRY { opened = H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.get()); }
    H5E_END_TRY;
    io::Handle file(io::checked(opened, "H5Fopen", "", path), H5Fclose);
    io::Handle transfer(io::checked(io::collective_transfer(path), "H5Pcopy", "transfer list", path), H5Pclose);
    const io::OpenFile f{file.get(), path};
    header = read_header(f);
    check_matches(path, header, lattice, shape);
    const CellData cells = read_cells(f, transfer.get(), lattice, coupling != nullptr);
    file.close("H5Fclose", "", path);
    lattice.restore_time(header.time);  // first: the cells' slots follow its parity
    restore_cells(cells, lattice, coupling);
  } catch (const std::runtime_error& e) {
    const std::string text = e.what();
    if (text.rfind("lbm::read_checkpoint:", 0) == 0) throw;
    refuse(path, "cannot be read (corrupt or truncated?): " + text);
  }
  return header;
}

}  // namespace lbm
