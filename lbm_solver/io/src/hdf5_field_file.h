// Writes one output step into one HDF5 file with parallel HDF5 (MPI-IO):
// the root attributes, then each dataset of the layout, every rank its block
// through a hyperslab selection in one collective write per dataset.
#pragma once

#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

#include "lbm/field_writer.h"
#include "output_layout.h"

namespace lbm::io {

// This rank's data for one step; arrays cover the block, index x + nx*(y + ny*z).
struct BlockData {
  const Fields& fields;
  const std::vector<CellFlag>& flags;
  const std::vector<std::int32_t>* particle_ids;
};

// Collective over `comm`; creates (or truncates) `path`.
void write_field_file(const std::string& path, MPI_Comm comm, const FieldWriterConfig& config,
                      const std::vector<DatasetSpec>& datasets, long step, double time,
                      const BlockData& data);

}  // namespace lbm::io
