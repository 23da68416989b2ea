#include "lattice_geometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "input_error.h"

namespace lbdem {

namespace {

const char axis_name[3] = {'x', 'y', 'z'};

bool is_whole(double ratio) {
  const double n = std::round(ratio);
  return n >= 1.0 && std::abs(ratio - n) <= whole_cells_tolerance * ratio && n < 2.0e9;
}

// The dx nearest to `dx`, within 10 %, at which every length is a whole
// number of cells; 0 if there is none (lengths whose ratio needs more cells).
double fitting_dx(const std::vector<double>& lengths, double dx) {
  double best = 0.0;
  const double n0 = lengths[0] / dx;
  for (double n = std::max(1.0, std::floor(0.9 * n0)); n <= std::ceil(1.1 * n0); n += 1.0) {
    const double candidate = lengths[0] / n;
    bool all = true;
    for (double length : lengths) all = all && is_whole(length / candidate);
    if (all && (best == 0.0 || std::abs(candidate - dx) < std::abs(best - dx))) best = candidate;
  }
  return best;
}

int whole_cells(const std::vector<double>& lengths, double dx, int axis) {
  const double length = lengths[std::size_t(axis)];
  const double ratio = length / dx;
  const double n = std::round(ratio);
  if (is_whole(ratio)) return int(n);
  std::ostringstream m;
  m.precision(10);
  m << "box length in " << axis_name[axis] << " is " << length << " m, which is " << ratio
    << " cells of dx = " << dx << " m; it must be a whole number of cells (relative tolerance "
    << whole_cells_tolerance << ")";
  if (n >= 1.0 && n < 2.0e9) m << ": a box length of " << n * dx << " m along " << axis_name[axis];
  const double fit = fitting_dx(lengths, dx);
  if (fit > 0.0) {
    m << ", or dx = " << fit << " m, which fits every axis (";
    for (std::size_t a = 0; a < lengths.size(); ++a) m << (a ? " x " : "") << std::round(lengths[a] / fit);
    m << " cells)";
  } else {
    m << "; no dx within 10 % of it fits every axis: make the box lengths whole multiples of one dx";
  }
  throw InputError(m.str());
}

}  // namespace

lbm::Stencil default_stencil(int dimension) {
  return dimension == 2 ? lbm::Stencil::D2Q9 : lbm::Stencil::D3Q19;
}

const char* face_kind_name(lbm::FaceBoundary::Kind kind) {
  switch (kind) {
    case lbm::FaceBoundary::Periodic: return "periodic";
    case lbm::FaceBoundary::Wall: return "walls";
    case lbm::FaceBoundary::MovingWall: return "moving walls";
  }
  return "?";
}

LatticeGeometry lattice_geometry_for_box(const BoxDescription& box, lbm::Stencil stencil,
                                         double dx) {
  const int needed_dimension = stencil == lbm::Stencil::D2Q9 ? 2 : 3;
  if (box.dimension != needed_dimension) {
    std::ostringstream m;
    m << "lattice " << lbm::to_string(stencil) << " needs 'dimension " << needed_dimension
      << "', but the simulation has dimension " << box.dimension << " (use lattice "
      << lbm::to_string(default_stencil(box.dimension)) << ")";
    throw InputError(m.str());
  }
  if (box.triclinic) throw InputError("the simulation box is triclinic; the lattice needs an orthogonal box");
  if (!(dx > 0.0) || !std::isfinite(dx)) {
    std::ostringstream m;
    m << "dx = " << dx << " must be > 0";
    throw InputError(m.str());
  }

  LatticeGeometry g;
  g.stencil = stencil;
  g.dimension = box.dimension;
  g.dx = dx;
  g.origin = box.lo;
  const int lattice_axes = needed_dimension;
  for (int a = 0; a < 3; ++a) {
    if (a >= lattice_axes) {  // the z of a D2Q9 slab: one cell, periodic
      g.cells[a] = 1;
      g.faces[2 * a].kind = g.faces[2 * a + 1].kind = lbm::FaceBoundary::Periodic;
      continue;
    }
    for (int side = 0; side < 2; ++side) {
      const BoxFaceKind kind = box.faces[2 * a + side];
      if (kind == BoxFaceKind::ShrinkWrapped) {
        std::ostringstream m;
        m << "the " << (side == 0 ? "lower" : "upper") << ' ' << axis_name[a]
          << " face of the box is shrink-wrapped (boundary s or m); the lattice needs a box that "
             "does not move: use boundary p or f";
        throw InputError(m.str());
      }
      g.faces[2 * a + side].kind =
          kind == BoxFaceKind::Periodic ? lbm::FaceBoundary::Periodic : lbm::FaceBoundary::Wall;
    }
    if (g.faces[2 * a].kind != g.faces[2 * a + 1].kind) {
      std::ostringstream m;
      m << "the box is periodic on one " << axis_name[a] << " face only";
      throw InputError(m.str());
    }
  }
  // Cell counts after the faces: LIGGGHTS pads a shrink-wrapped box, which
  // would otherwise be reported as a fractional cell count.
  std::vector<double> lengths;
  for (int a = 0; a < lattice_axes; ++a) lengths.push_back(box.hi[a] - box.lo[a]);
  for (int a = 0; a < lattice_axes; ++a) g.cells[a] = whole_cells(lengths, dx, a);
  return g;
}

LatticeBlockRange lattice_block_of_subdomain(const LatticeGeometry& lattice, const std::array<double, 3>& sublo,
                                             const std::array<double, 3>& subhi) {
  LatticeBlockRange block;
  for (int a = 0; a < lattice.dimension; ++a) {
    // cell i is centred at origin + (i + 1/2) dx: the first centre >= bound
    auto first_cell_from = [&](double bound) {
      const double i = std::ceil((bound - lattice.origin[a]) / lattice.dx - 0.5);
      return std::clamp(int(i), 0, lattice.cells[a]);
    };
    const int lo = first_cell_from(sublo[a]), hi = first_cell_from(subhi[a]);
    if (hi <= lo) {
      std::ostringstream m;
      m << "this MPI rank's subdomain (" << axis_name[a] << " from " << sublo[a] << " to " << subhi[a]
        << " m) holds no lattice cell centre (dx = " << lattice.dx
        << " m): use fewer ranks along " << axis_name[a] << " (processors command)";
      throw InputError(m.str());
    }
    block.offset[a] = lo;
    block.size[a] = hi - lo;
  }
  return block;
}

}  // namespace lbdem
