// The XDMF (version 2) index of a time series: a Temporal Collection with one
// uniform grid per output step, each a 3DCoRectMesh whose nodes are the cell
// corners and whose attributes are cell-centred and point into that step's
// HDF5 file. 2D lattices are a slab one cell deep (nz = 1): VTK's readers put
// a 2DCoRectMesh in the y-z plane, so a slab keeps x and y where they belong.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "output_layout.h"

namespace lbm::io {

struct IndexedStep {
  long step;
  double time;
  std::string file;  // HDF5 file name, relative to the XDMF file's folder
};

std::string xdmf_text(const std::array<int, 3>& lattice_size, const Geometry& geometry,
                      const std::vector<DatasetSpec>& datasets, const std::vector<IndexedStep>& steps);

}  // namespace lbm::io
