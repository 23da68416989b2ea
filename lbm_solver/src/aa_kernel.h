// The fused stream-collide kernel, AA pattern (Bailey et al. 2009): one
// population array, updated in place, with two kinds of step.
//
//   even step: read g_i from slot i of the cell itself, collide, write the
//              result to slot opp(i) of the same cell;
//   odd step:  read g_i from slot opp(i) of the neighbour x - c_i, collide,
//              write the result to slot i of the neighbour x + c_i.
//
// After an odd step the array holds the streamed populations in their
// natural slots; after an even step it holds the post-collision populations
// of each cell, reversed and not yet streamed (the next odd step streams them
// as it reads). Each cell reads exactly the memory locations it writes, so
// cells are independent: the loops vectorise and thread without races, and
// no second lattice (nor its write-allocate traffic) is needed.
//
// The kernel runs over runs of consecutive fluid cells ("intervals"), so
// solid cells never collide and the inner loop has no branch. Walls,
// moving bodies and periodic faces are handled after the kernel by link and
// halo passes over short lists (see link_passes.h, periodic_halo.h).
#pragma once

#include <cstdint>
#include <vector>

#include "lbm/collision.h"
#include "lbm/descriptors.h"

namespace lbm::detail {

struct Interval {
  std::int64_t start;  // padded index of the first cell
  std::int32_t length;
};

template <class L, class R, class Coll, bool Odd>
void aa_stream_collide(R* __restrict pops, std::int64_t stride, const std::int64_t* offset,
                       const std::vector<Interval>& intervals, const CollisionParams<R>& params,
                       int threads) {
  constexpr int Q = L::Q;
  const std::int64_t n_intervals = std::int64_t(intervals.size());
  (void)threads;
  // Threads only pay off above a few tens of thousands of cells.
  const bool big = n_intervals > 0 && n_intervals * intervals[0].length > 16384;
#pragma omp parallel for schedule(static) num_threads(threads) if (big)
  for (std::int64_t k = 0; k < n_intervals; ++k) {
    const std::int64_t start = intervals[k].start;
    const int length = intervals[k].length;
    const R* rd[Q];
    R* wr[Q];
#pragma GCC unroll 32
    for (int i = 0; i < Q; ++i) {
      if constexpr (Odd) {
        rd[i] = pops + opposite(i) * stride + start - offset[i];
        wr[i] = pops + i * stride + start + offset[i];
      } else {
        rd[i] = pops + i * stride + start;
        wr[i] = pops + opposite(i) * stride + start;
      }
    }
    const CollisionParams<R> p = params;
#pragma omp simd
    for (int x = 0; x < length; ++x) {
      R g[Q];
#pragma GCC unroll 32
      for (int i = 0; i < Q; ++i) g[i] = rd[i][x];
      Coll::collide(g, p);
#pragma GCC unroll 32
      for (int i = 0; i < Q; ++i) wr[i][x] = g[i];
    }
  }
}

}  // namespace lbm::detail
