#include "hdf5_field_file.h"

#include "hdf5_checked.h"

namespace lbm::io {
namespace {

// A file being written: its identifier and name, for error messages.
struct OpenFile {
  hid_t id;
  const std::string& path;
};

void write_attribute(const OpenFile& f, hid_t object, const std::string& object_name, const char* name,
                     hid_t file_type, hid_t memory_type, hsize_t count, const void* value) {
  const std::string what = "attribute '" + std::string(name) + "' of " + object_name;
  // One value is a scalar attribute (h5py reads a number, not an array).
  Handle space(count == 1 ? checked(H5Screate(H5S_SCALAR), "H5Screate", what, f.path)
                          : checked(H5Screate_simple(1, &count, nullptr), "H5Screate_simple", what, f.path),
               H5Sclose);
  Handle a(checked(H5Acreate2(object, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                   "H5Acreate2", what, f.path),
           H5Aclose);
  check(H5Awrite(a.get(), memory_type, value), "H5Awrite", what, f.path);
  a.close("H5Aclose", what, f.path);
}

void write_string_attribute(const OpenFile& f, hid_t object, const std::string& object_name,
                            const char* name, const std::string& value) {
  const std::string what = "attribute '" + std::string(name) + "' of " + object_name;
  // A fixed-length, NUL-terminated ASCII string: what h5py and ParaView read.
  Handle type(checked(H5Tcopy(H5T_C_S1), "H5Tcopy", what, f.path), H5Tclose);
  check(H5Tset_size(type.get(), value.size() + 1), "H5Tset_size", what, f.path);
  check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), "H5Tset_strpad", what, f.path);
  Handle space(checked(H5Screate(H5S_SCALAR), "H5Screate", what, f.path), H5Sclose);
  Handle a(checked(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                   "H5Acreate2", what, f.path),
           H5Aclose);
  check(H5Awrite(a.get(), type.get(), value.c_str()), "H5Awrite", what, f.path);
  a.close("H5Aclose", what, f.path);
}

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
  const std::string what = "dataset '/" + d.name + "'";
  const auto& n = c.lattice_size;
  const auto& b = c.block;
  const int rank = d.components == 1 ? 3 : 4;
  const hsize_t global[4] = {hsize_t(n[2]), hsize_t(n[1]), hsize_t(n[0]), hsize_t(d.components)};
  const hsize_t start[4] = {hsize_t(b.offset[2]), hsize_t(b.offset[1]), hsize_t(b.offset[0]), 0};
  const hsize_t count[4] = {hsize_t(b.size[2]), hsize_t(b.size[1]), hsize_t(b.size[0]),
                            hsize_t(d.components)};

  Handle file_space(checked(H5Screate_simple(rank, global, nullptr), "H5Screate_simple", what, f.path),
                    H5Sclose);
  Handle creation(checked(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate", what, f.path), H5Pclose);
  // Every cell is written: skip HDF5's fill pass, which would write the file twice.
  check(H5Pset_fill_time(creation.get(), H5D_FILL_TIME_NEVER), "H5Pset_fill_time", what, f.path);
  // No modification times in the object headers: the same fields give the same file.
  check(H5Pset_obj_track_times(creation.get(), 0), "H5Pset_obj_track_times", what, f.path);
  Handle dataset(checked(H5Dcreate2(f.id, d.name.c_str(), file_type, file_space.get(), H5P_DEFAULT,
                                    creation.get(), H5P_DEFAULT),
                         "H5Dcreate2", what, f.path),
                 H5Dclose);
  Handle memory_space(checked(H5Screate_simple(rank, count, nullptr), "H5Screate_simple", what, f.path),
                      H5Sclose);
  if (b.cells() == 0) {
    // A rank without cells still takes part in the collective write.
    check(H5Sselect_none(file_space.get()), "H5Sselect_none", what, f.path);
    check(H5Sselect_none(memory_space.get()), "H5Sselect_none", what, f.path);
  } else {
    check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
          "H5Sselect_hyperslab", what, f.path);
  }
  check(H5Dwrite(dataset.get(), memory_type, memory_space.get(), file_space.get(), transfer,
                 values.data()),
        "H5Dwrite", what, f.path);
  write_string_attribute(f, dataset.get(), what, "units", d.units);
  if (d.quantity == Quantity::Flag)
    write_string_attribute(f, dataset.get(), what, "values", "0 Fluid, 1 Wall, 2 MovingWall, 3 Obstacle");
  dataset.close("H5Dclose", what, f.path);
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

}  // namespace

void write_field_file(const std::string& path, MPI_Comm comm, const FieldWriterConfig& config,
                      const std::vector<DatasetSpec>& datasets, long step, double time,
                      const BlockData& data) {
  Handle access(checked(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate", "file access list", path), H5Pclose);
  check(H5Pset_fapl_mpio(access.get(), comm, MPI_INFO_NULL), "H5Pset_fapl_mpio", "", path);
  Handle file(checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), "H5Fcreate",
                      "", path),
              H5Fclose);
  Handle transfer(checked(H5Pcreate(H5P_DATASET_XFER), "H5Pcreate", "transfer list", path), H5Pclose);
  check(H5Pset_dxpl_mpio(transfer.get(), H5FD_MPIO_COLLECTIVE), "H5Pset_dxpl_mpio", "", path);

  const OpenFile f{file.get(), path};
  write_root_attributes(f, config, output_geometry(config), step, time);
  for (const DatasetSpec& d : datasets) write_dataset(f, transfer.get(), d, config, data);
  file.close("H5Fclose", "", path);
}

}  // namespace lbm::io
