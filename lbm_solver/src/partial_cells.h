// The lattice's side of the partially saturated cells (lattice.h,
// PartialCell; psm_collision.h): the caller's list copied into arrays
// before each step and the results copied back after it, and the list cut
// into runs of consecutive cells, which the kernel sweeps like the fluid
// intervals (aa_kernel.h, aa_partial_runs). The coupling lists its cells in
// index order (psm_coupling.cpp), so a particle's cells in one row make one
// run; any order is correct, only slower.
#pragma once

#include <cstdint>
#include <vector>

#include "lbm/lattice.h"
#include "lbm/psm_collision.h"

namespace lbm::detail {

struct PartialRun {
  std::int64_t start;   // padded index of the run's first cell
  std::int32_t length;
  std::int32_t first;   // its index in the list
};

template <class R>
class PartialCellArrays {
 public:
  // Runs of list entries whose cells follow each other in memory.
  void build_runs(const std::vector<PartialCell>& cells) {
    runs_.clear();
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (!runs_.empty() && cells[k].cell == runs_.back().start + runs_.back().length &&
          std::size_t(runs_.back().first) + std::size_t(runs_.back().length) == k)
        ++runs_.back().length;
      else
        runs_.push_back({cells[k].cell, 1, std::int32_t(k)});
    }
  }
  const std::vector<PartialRun>& runs() const { return runs_; }

  void load(const std::vector<PartialCell>& cells) {
    const std::size_t n = cells.size();
    for (std::vector<R>* a : all()) a->resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const PartialCell& c = cells[k];
      solid_[k] = R(c.solid);
      for (int a = 0; a < 3; ++a) u1_[a][k] = R(c.solid_velocity[std::size_t(a)]);
      for (int a = 0; a < 6; ++a) u2_[a][k] = R(c.solid_velocity2[std::size_t(a)]);
    }
  }
  void store(std::vector<PartialCell>& cells) const {
    for (std::size_t k = 0; k < cells.size(); ++k) {
      cells[k].rho = double(rho_[k]);
      for (int a = 0; a < 3; ++a) cells[k].momentum[std::size_t(a)] = double(j_[a][k]);
    }
  }
  PartialCellView<R> view() {
    return {solid_.data(), {u1_[0].data(), u1_[1].data(), u1_[2].data()},
            {u2_[0].data(), u2_[1].data(), u2_[2].data(), u2_[3].data(), u2_[4].data(), u2_[5].data()},
            rho_.data(), {j_[0].data(), j_[1].data(), j_[2].data()}};
  }

 private:
  std::vector<std::vector<R>*> all() {
    return {&solid_, &u1_[0], &u1_[1], &u1_[2], &u2_[0], &u2_[1], &u2_[2], &u2_[3], &u2_[4], &u2_[5],
            &rho_, &j_[0], &j_[1], &j_[2]};
  }
  std::vector<PartialRun> runs_;
  std::vector<R> solid_, u1_[3], u2_[6], rho_, j_[3];
};

}  // namespace lbm::detail
