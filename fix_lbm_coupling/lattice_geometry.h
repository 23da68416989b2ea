// The lattice a LIGGGHTS simulation box holds: cells per direction, the
// boundary of each face and where cell centres lie in SI coordinates.
//
// The box must be a whole number of cells of size dx in every lattice
// direction. A periodic box direction becomes a periodic lattice direction; a
// fixed ("f") one becomes a half-way bounce-back wall lying exactly on the box
// face (lbm::FaceBoundary::Wall), so a box of height D holds D/dx fluid rows
// with centres at lo + (j + 1/2) dx. Shrink-wrapped faces ("s", "m") move
// with the particles and have no fixed lattice: they are refused.
//
// D2Q9 is a slab one cell deep (ARCHITECTURE.md, "Units, 2D and the channel"): it needs LIGGGHTS'
// `dimension 2`, whose z direction is periodic and of arbitrary thickness;
// the lattice ignores it. D3Q19 needs `dimension 3`.
#pragma once

#include <array>

#include "lbm/lattice.h"

namespace lbdem {

enum class BoxFaceKind { Periodic, Fixed, ShrinkWrapped };

// What the geometry needs to know of a LIGGGHTS box, in SI units.
struct BoxDescription {
  int dimension = 3;
  std::array<double, 3> lo{0.0, 0.0, 0.0};
  std::array<double, 3> hi{0.0, 0.0, 0.0};
  std::array<BoxFaceKind, 6> faces{};  // x-, x+, y-, y+, z-, z+ (as lbm::Faces)
  bool triclinic = false;
};

struct LatticeGeometry {
  lbm::Stencil stencil = lbm::Stencil::D2Q9;
  int dimension = 2;
  double dx = 0.0;
  std::array<int, 3> cells{1, 1, 1};  // nz = 1 for D2Q9
  lbm::Faces faces{};
  std::array<double, 3> origin{0.0, 0.0, 0.0};  // box lo; cell (i, j, k) is centred
                                                 // at origin + (i + 1/2, j + 1/2, k + 1/2) dx
};

// The lattice stencil of a LIGGGHTS dimension: D2Q9 for 2, D3Q19 for 3.
lbm::Stencil default_stencil(int dimension);

// Relative tolerance for "a whole number of cells": |L/dx - n| <= tol * L/dx.
inline constexpr double whole_cells_tolerance = 1e-9;

// Throws InputError naming the box length, dx and their ratio (or the
// dimension, boundary) when the box does not fit a lattice.
LatticeGeometry lattice_geometry_for_box(const BoxDescription& box, lbm::Stencil stencil,
                                         double dx);

// The cells of one MPI rank: those whose centres lie in its LIGGGHTS
// subdomain [sublo, subhi) (ARCHITECTURE.md, "Parallel"), as an offset and size in
// the global lattice. Neighbouring subdomains share their bounds, so the
// blocks tile the lattice whatever the bounds are. Throws InputError when
// the subdomain holds no cell centre along some axis.
struct LatticeBlockRange {
  std::array<int, 3> offset{0, 0, 0};
  std::array<int, 3> size{1, 1, 1};
};
LatticeBlockRange lattice_block_of_subdomain(const LatticeGeometry& lattice, const std::array<double, 3>& sublo,
                                             const std::array<double, 3>& subhi);

// "periodic", "walls" or "moving walls", for the set-up report.
const char* face_kind_name(lbm::FaceBoundary::Kind kind);

}  // namespace lbdem
