// The partially saturated cells of LatticeImpl (lattice_impl.h): the list
// of the coming steps, marked in partial_mask_ so that the fluid intervals
// skip its cells, and cut into runs for the kernel (partial_cells.h).
#pragma once

#include <stdexcept>
#include <string>

namespace lbm::detail {

[[noreturn]] inline void throw_not_partial_cell(std::int64_t cell) {
  throw std::invalid_argument("lbm::Lattice::set_partial_cells: cell " + std::to_string(cell) +
                              " is not an interior fluid cell");
}

// partial_mask_ marks the listed cells (1), so that the intervals skip
// them; only the rows where a cell joined or left the list are rebuilt.
template <class L, class R>
inline void LatticeImpl<L, R>::set_partial_cells(std::vector<PartialCell>* cells) {
  constexpr std::uint8_t kListed = 1, kListedAgain = 2;
  if (cells)
    for (const PartialCell& pc : *cells) {
      if (pc.cell < 0 || pc.cell >= grid_.cells || flags_[std::size_t(pc.cell)] != CellFlag::Fluid)
        throw_not_partial_cell(pc.cell);
      std::uint8_t& m = partial_mask_[std::size_t(pc.cell)];
      if (m == kListedAgain)
        throw std::invalid_argument("lbm::Lattice::set_partial_cells: cell " + std::to_string(pc.cell) +
                                    " is listed twice");
      if (m == 0) {  // new in the list: checked and its row marked (a cell kept was checked before)
        int x, y, z;
        grid_.coords(pc.cell, x, y, z);
        if (!grid_.interior(x, y, z)) throw_not_partial_cell(pc.cell);
        mark_row_dirty(y, z);
      }
      m = kListedAgain;
    }
  for (std::int64_t c : partial_marked_) {
    std::uint8_t& m = partial_mask_[std::size_t(c)];
    if (m != kListed) continue;
    m = 0;
    int x, y, z;
    grid_.coords(c, x, y, z);
    mark_row_dirty(y, z);
  }
  partial_marked_.clear();
  if (cells)
    for (const PartialCell& pc : *cells) {
      partial_mask_[std::size_t(pc.cell)] = kListed;
      partial_marked_.push_back(pc.cell);
    }
  partial_ = cells;
  if (cells) partial_arrays_.build_runs(*cells);
}

}  // namespace lbm::detail
