// What one output file holds, derived once from the writer's configuration:
// the datasets (name, quantity, storage type, units, scale factor) and the
// mesh geometry. The HDF5 file writer and the XDMF index both read it, so
// the two always describe the same datasets.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "lbm/field_writer.h"

namespace lbm::io {

enum class Quantity { Density, Velocity, Flag, ParticleId };
enum class Storage { Float64, Float32, UInt8, Int32 };

struct DatasetSpec {
  std::string name;    // dataset path without the leading '/'
  Quantity quantity;
  Storage storage;
  int components;      // 1, or 3 for velocity (the last, fastest index)
  double scale;        // stored value = lattice value * scale (1 for lattice units)
  std::string units;   // "lattice", an SI unit string, or "none"
};

// Cell-centred data on a regular mesh: the mesh nodes are the cell corners.
struct Geometry {
  std::array<double, 3> origin;   // x, y, z of the corner of cell (0, 0, 0)
  std::array<double, 3> spacing;  // x, y, z
  std::string units;              // "lattice" or "m"
  std::string time_units;         // "lattice" or "s"
};

std::vector<DatasetSpec> dataset_specs(const FieldWriterConfig& config);
Geometry output_geometry(const FieldWriterConfig& config);

// Geometry and time follow SI units when SI values are written.
inline bool si_geometry(OutputUnits units) { return units != OutputUnits::Lattice; }

}  // namespace lbm::io
