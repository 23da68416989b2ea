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
inline void LatticeImpl<L, R>::set_partial_cells(PartialCells* cells) {
  constexpr std::uint8_t kListed = 1, kListedAgain = 2;
  if (cells) {
    const std::size_t n = cells->size();
    bool sized = cells->solid.size() == n && cells->rho.size() == n;
    for (int a = 0; a < 3; ++a)
      sized = sized && cells->solid_velocity[std::size_t(a)].size() == n && cells->momentum[std::size_t(a)].size() == n;
    for (int a = 0; a < 6; ++a) sized = sized && cells->solid_velocity2[std::size_t(a)].size() == n;
    if (!sized)
      throw std::invalid_argument("lbm::Lattice::set_partial_cells: the arrays are not all " + std::to_string(n) +
                                  " long, as the cell list is");
  }
  if (cells)
    for (const std::int64_t c : cells->cell) {
      if (c < 0 || c >= grid_.cells || flags_[std::size_t(c)] != CellFlag::Fluid) throw_not_partial_cell(c);
      std::uint8_t& m = partial_mask_[std::size_t(c)];
      if (m == kListedAgain)
        throw std::invalid_argument("lbm::Lattice::set_partial_cells: cell " + std::to_string(c) +
                                    " is listed twice");
      if (m == 0) {  // new in the list: checked and its row marked (a cell kept was checked before)
        int x, y, z;
        grid_.coords(c, x, y, z);
        if (!grid_.interior(x, y, z)) throw_not_partial_cell(c);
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
  if (cells) {
    partial_marked_ = cells->cell;
    for (const std::int64_t c : partial_marked_) partial_mask_[std::size_t(c)] = kListed;
  } else {
    partial_marked_.clear();
  }
  partial_ = cells;
  if (cells) partial_arrays_.build_runs(*cells);
}

}  // namespace lbm::detail
