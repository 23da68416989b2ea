// The lattice's side of the partially saturated cells (lattice.h,
// PartialCells; psm_collision.h): the caller's arrays (in single precision
// a converted copy of them), and the list cut into runs of consecutive
// cells, which the kernel sweeps like the fluid intervals (aa_kernel.h,
// aa_partial_runs). The coupling lists its cells in
// index order (psm_coupling.cpp), so a particle's cells in one row make one
// run; any order is correct, only slower.
#pragma once

#include <cstdint>
#include <type_traits>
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
  // Runs of entries whose cells follow each other in memory.
  void build_runs(const PartialCells& cells) {
    runs_.clear();
    const std::int64_t* c = cells.cell.data();
    const std::size_t n = cells.size();
    for (std::size_t k = 0; k < n;) {  // entries k to e - 1 are one run
      std::size_t e = k + 1;
      while (e < n && c[e] == c[e - 1] + 1) ++e;
      runs_.push_back({c[k], std::int32_t(e - k), std::int32_t(k)});
      k = e;
    }
  }
  const std::vector<PartialRun>& runs() const { return runs_; }

  // The arrays the kernel reads and writes: the caller's own in double
  // precision; in single precision a copy, converted before the step
  // (load) and back after it (store).
  PartialCellView<R> view(PartialCells& c) {
    if constexpr (std::is_same_v<R, double>) {
      return {c.solid.data(), {c.solid_velocity[0].data(), c.solid_velocity[1].data(), c.solid_velocity[2].data()},
              {c.solid_velocity2[0].data(), c.solid_velocity2[1].data(), c.solid_velocity2[2].data(),
               c.solid_velocity2[3].data(), c.solid_velocity2[4].data(), c.solid_velocity2[5].data()},
              c.rho.data(), {c.momentum[0].data(), c.momentum[1].data(), c.momentum[2].data()}};
    } else {
      return {solid_.data(), {u1_[0].data(), u1_[1].data(), u1_[2].data()},
              {u2_[0].data(), u2_[1].data(), u2_[2].data(), u2_[3].data(), u2_[4].data(), u2_[5].data()},
              rho_.data(), {j_[0].data(), j_[1].data(), j_[2].data()}};
    }
  }
  void load(const PartialCells& c) {
    if constexpr (!std::is_same_v<R, double>) {
      const std::size_t n = c.size();
      for (std::vector<R>* a : all()) a->resize(n);
      for (std::size_t k = 0; k < n; ++k) solid_[k] = R(c.solid[k]);
      for (int a = 0; a < 3; ++a)
        for (std::size_t k = 0; k < n; ++k) u1_[a][k] = R(c.solid_velocity[std::size_t(a)][k]);
      for (int a = 0; a < 6; ++a)
        for (std::size_t k = 0; k < n; ++k) u2_[a][k] = R(c.solid_velocity2[std::size_t(a)][k]);
    }
  }
  void store(PartialCells& c) const {
    if constexpr (!std::is_same_v<R, double>) {
      for (std::size_t k = 0; k < c.size(); ++k) c.rho[k] = double(rho_[k]);
      for (int a = 0; a < 3; ++a)
        for (std::size_t k = 0; k < c.size(); ++k) c.momentum[std::size_t(a)][k] = double(j_[a][k]);
    }
  }

 private:
  std::vector<std::vector<R>*> all() {
    return {&solid_, &u1_[0], &u1_[1], &u1_[2], &u2_[0], &u2_[1], &u2_[2], &u2_[3], &u2_[4], &u2_[5],
            &rho_, &j_[0], &j_[1], &j_[2]};
  }
  std::vector<PartialRun> runs_;
  std::vector<R> solid_, u1_[3], u2_[6], rho_, j_[3];  // single precision only
};

}  // namespace lbm::detail
