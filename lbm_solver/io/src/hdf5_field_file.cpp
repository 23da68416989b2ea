#include "hdf5_field_file.h"

#include "atomic_file.h"
#include "hdf5_blocks.h"
#include "hdf5_checked.h"

namespace lbm::io {
namespace {

void write_root_attribute(const OpenFile& f, const char* name, double value) {
  write_attribute(f, f.id, "/", name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 1, &value);
}

void write_root_attributes(const OpenFile& f, const FieldWriterConfig& c, const Geometry& g,
                           long step, double time) {
  const long long step_value = step;
  write_attribute(f, f.id, "/", "step", H5T_STD_I64LE, H5T_NATIVE_LLONG, 1, &step_value);
  write_root_attribute(f, "time", time);
  write_string_attribute(f, f.id, "/", "time_units", g.time_units);
  write_string_attribute(f, f.id, "/", "units", to_string(c.units));
  write_attribute(f, f.id, "/", "lattice_size", H5T_STD_I32LE, H5T_NATIVE_INT, 3, c.lattice_size.data());
  if (c.scale.dx) write_root_attribute(f, "dx", *c.scale.dx);
  if (c.scale.dt) write_root_attribute(f, "dt", *c.scale.dt);
  if (c.scale.rho_f) write_root_attribute(f, "rho_f", *c.scale.rho_f);
  if (c.scale.dx)
    write_attribute(f, f.id, "/", "origin", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3, c.scale.origin.data());
}

// The values of one dataset for this rank's block, in storage type T.
template <class T>
std::vector<T> block_values(const DatasetSpec& d, const BlockData& data) {
  const Fields& f = data.fields;
  const std::size_t n = f.rho.size();
  std::vector<T> out(n * std::size_t(d.components));
  switch (d.quantity) {
    case Quantity::Density:
      for (std::size_t i = 0; i < n; ++i) out[i] = T(f.rho[i] * d.scale);
      break;
    case Quantity::Velocity:
      for (std::size_t i = 0; i < n; ++i) {
        out[3 * i + 0] = T(f.ux[i] * d.scale);
        out[3 * i + 1] = T(f.uy[i] * d.scale);
        out[3 * i + 2] = T(f.uz[i] * d.scale);
      }
      break;
    case Quantity::Flag:
      for (std::size_t i = 0; i < n; ++i) out[i] = T(static_cast<int>(data.flags[i]));
      break;
    case Quantity::ParticleId:
      for (std::size_t i = 0; i < n; ++i) out[i] = T((*data.particle_ids)[i]);
      break;
  }
  return out;
}

// Creates dataset d over the whole lattice and writes this rank's block into it.
template <class T>
void write_dataset(const OpenFile& f, hid_t transfer, const DatasetSpec& d, const FieldWriterConfig& c,
                   hid_t file_type, hid_t memory_type, const BlockData& data) {
  const std::vector<T> values = block_values<T>(d, data);
  write_block_dataset(f, transfer, d.name, {c.lattice_size, c.block, d.components}, file_type, memory_type,
                      values.data(), [&](hid_t dataset, const std::string& what) {
                        write_string_attribute(f, dataset, what, "units", d.units);
                        if (d.quantity == Quantity::Flag)
                          write_string_attribute(f, dataset, what, "values",
                                                 "0 Fluid, 1 Wall, 2 MovingWall, 3 Obstacle");
                      });
}

void write_dataset(const OpenFile& f, hid_t transfer, const DatasetSpec& d, const FieldWriterConfig& c,
                   const BlockData& data) {
  switch (d.storage) {
    case Storage::Float64:
      return write_dataset<double>(f, transfer, d, c, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data);
    case Storage::Float32:
      return write_dataset<float>(f, transfer, d, c, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, data);
    case Storage::UInt8:
      return write_dataset<std::uint8_t>(f, transfer, d, c, H5T_STD_U8LE, H5T_NATIVE_UINT8, data);
    case Storage::Int32:
      return write_dataset<std::int32_t>(f, transfer, d, c, H5T_STD_I32LE, H5T_NATIVE_INT32, data);
  }
}

std::uint64_t data_bytes(const FieldWriterConfig& c, const std::vector<DatasetSpec>& datasets) {
  const std::uint64_t cells = std::uint64_t(c.lattice_size[0]) * std::uint64_t(c.lattice_size[1]) *
                              std::uint64_t(c.lattice_size[2]);
  std::uint64_t bytes = 0;
  for (const DatasetSpec& d : datasets) {
    const std::uint64_t size = d.storage == Storage::Float64 ? 8 : d.storage == Storage::UInt8 ? 1 : 4;
    bytes += cells * std::uint64_t(d.components) * size;
  }
  return bytes;
}

}  // namespace

void write_field_file(const std::string& path, MPI_Comm comm, const FieldWriterConfig& config,
                      const std::vector<DatasetSpec>& datasets, long step, double time,
                      const BlockData& data) {
  // A full disk must fail before HDF5 holds the file (atomic_file.h).
  const std::uint64_t reserve = reserve_bytes(data_bytes(config, datasets));
  reserve_space(comm, path, reserve);
  Handle access(checked(mpio_file_access(comm, path), "H5Pcopy", "file access list", path), H5Pclose);
  Handle file(checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), "H5Fcreate",
                      "", path),
              H5Fclose);
  reserve_space(comm, path, reserve);  // again: H5Fcreate truncated the file
  Handle transfer(checked(collective_transfer(path), "H5Pcopy", "transfer list", path), H5Pclose);

  const OpenFile f{file.get(), path};
  write_root_attributes(f, config, output_geometry(config), step, time);
  for (const DatasetSpec& d : datasets) write_dataset(f, transfer.get(), d, config, data);
  file.close("H5Fclose", "", path);
}

}  // namespace lbm::io
