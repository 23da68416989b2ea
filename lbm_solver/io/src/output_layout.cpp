#include "output_layout.h"

namespace lbm::io {
namespace {

void add_real_fields(std::vector<DatasetSpec>& specs, const FieldWriterConfig& c,
                     const std::string& suffix, bool si) {
  const Storage real = c.single_precision ? Storage::Float32 : Storage::Float64;
  // Lattice density 1 is rho_f; lattice velocity 1 is one cell per step.
  if (c.density)
    specs.push_back({"density" + suffix, Quantity::Density, real, 1,
                     si ? *c.scale.rho_f : 1.0, si ? "kg/m^3" : "lattice"});
  if (c.velocity)
    specs.push_back({"velocity" + suffix, Quantity::Velocity, real, 3,
                     si ? *c.scale.dx / *c.scale.dt : 1.0, si ? "m/s" : "lattice"});
}

}  // namespace

std::vector<DatasetSpec> dataset_specs(const FieldWriterConfig& c) {
  std::vector<DatasetSpec> specs;
  switch (c.units) {
    case OutputUnits::Lattice: add_real_fields(specs, c, "", false); break;
    case OutputUnits::SI: add_real_fields(specs, c, "", true); break;
    case OutputUnits::Both:
      add_real_fields(specs, c, "", false);
      add_real_fields(specs, c, "_si", true);
      break;
  }
  if (c.flag) specs.push_back({"flag", Quantity::Flag, Storage::UInt8, 1, 1.0, "none"});
  if (c.particle_id)
    specs.push_back({"particle_id", Quantity::ParticleId, Storage::Int32, 1, 1.0, "none"});
  return specs;
}

Geometry output_geometry(const FieldWriterConfig& c) {
  if (!si_geometry(c.units)) return {{0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, "lattice", "lattice"};
  const double dx = *c.scale.dx;
  return {c.scale.origin, {dx, dx, dx}, "m", "s"};
}

}  // namespace lbm::io
