// Resolved particles as partially saturated cells (Noble & Torczynski 1998),
// the coupling of LBDEMcoupling and waLBerla's PSM, beside the bounce-back
// coupling of particles.h.
//
// No cell changes state: every cell stays fluid, and a cell that particles
// overlap collides with the blended operator of psm_collision.h, weighted by
// B(eps, tau) of its solid fraction eps (solid_fraction.h: exact in 2D, a
// Gauss-Legendre quadrature of exact sections in 3D). As a particle moves across the lattice its
// weights change continuously, so there are no covered or uncovered cells
// and no momentum jumps with them; the fluid inside a particle stays and is
// driven towards the particle's motion.
//
// Each LBM step:
//   coupling.map(particles);   // the cells each particle overlaps, their
//                              // weights and the particles' velocities there
//   lattice.step();
//   coupling.collect();        // per particle, sum over its cells of
//                              //   F_s = B_s (sum_i f_i c_i - rho u_s)
//                              // (the solid term's momentum, reversed),
//                              // torque about its centre with the cell centre
//                              // as lever point
//
// Particles are passed as to ParticleCoupling: lattice units, once per
// periodic image (or ghost atom across a rank face); each entry gets its own
// load. Only interior cells are covered: an image covers the cells on its
// side of the face.
//
// A cell shared by particles s with fractions eps_s: eps = sum_s eps_s
// (capped at 1 where overlapping particles claim more than the cell),
// B = B(eps, tau) and B_s = B eps_s / sum_s eps_s, so two particles touching
// within a cell share its weight in proportion to what each covers. (Adding
// B(eps_s, tau) per particle instead, as some codes do, gives a fully covered
// cell B < 1 when two particles share it.)
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "lbm/lattice.h"
#include "lbm/particles.h"
#include "lbm/solid_fraction.h"

namespace lbm {

struct PartialCouplingStats {
  long partial_cells = 0;  // cells with 0 < eps, this step
  long full_cells = 0;     // of them, cells with eps = 1
  double solid_volume = 0.0;  // sum of eps over the block's cells
};

class PartiallySaturatedCoupling final : public ResolvedCoupling {
 public:
  explicit PartiallySaturatedCoupling(Lattice& lattice);
  ~PartiallySaturatedCoupling() override;

  void map(const std::vector<Particle>& particles) override;
  const std::vector<HydroLoad>& collect() override;

  const PartialCouplingStats& stats() const { return stats_; }
  // The cells of the last map(), as handed to the lattice.
  const PartialCells& cells() const { return cells_; }

 private:
  // One particle's part of one cell.
  struct Share {
    std::int64_t padded;    // the cell's padded index
    std::int32_t cell;      // its entry in cells_ (set once the list is in index order)
    std::int32_t particle;  // index into particles_
    double eps;             // its solid fraction, then (after map) its weight B_s
    std::array<double, 3> velocity;  // the particle's velocity at the cell centre
    std::array<double, 3> arm;       // cell centre minus particle centre
  };

  void list_cells_in_index_order();

  Lattice& lattice_;
  const PaddedGrid& grid_;
  int dim_;
  double tau_;
  std::vector<Particle> particles_;
  PartialCells cells_;
  std::vector<Share> shares_;
  std::vector<double> cell_eps_;          // per entry of cells_: sum of eps_s
  std::vector<std::int32_t> cell_slot_;   // per padded cell: its entry in cells_, or -1
  std::vector<HydroLoad> loads_;
  PartialCouplingStats stats_;
  // Per particle and row (y + ny z) the x range of its cells, and per
  // padded cell the fractions summed over the particles (zero again once
  // listed); the spans sorted by row, and where each row's begin.
  struct RowSpan {
    std::int32_t row;
    int lo, hi;
  };
  std::vector<RowSpan> spans_, sorted_spans_;
  std::vector<std::size_t> span_start_, span_next_;
  std::vector<double> eps_sum_;
  DiskCellFractions disk_;  // 2D: the box's corner areas, shared between cells
};

}  // namespace lbm
