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
// halo passes over short lists (see link_passes.h, ghost_exchange.h).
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

// One interval of consecutive fluid cells. The cells are independent (see
// above), which "#pragma GCC ivdep" tells the vectoriser. ("#pragma omp
// simd" does not work here: GCC 12 turns g[] into a per-lane array and gives
// up on the scatter, leaving the loop scalar.) The direction loops and the
// collision must be fully unrolled and inlined for g[] to live in
// registers: collide() is always_inline and every direction loop carries
// "#pragma GCC unroll".
// Where the populations of the cell at padded index `start` are read from
// and written to, on an even or an odd step (the rule above).
template <class L, class R, bool Odd>
[[gnu::always_inline]] inline void aa_slots(R* __restrict pops, std::int64_t stride, const std::int64_t* offset,
                                            std::int64_t start, const R* rd[], R* wr[]) {
#pragma GCC unroll 32
  for (int i = 0; i < L::Q; ++i) {
    if constexpr (Odd) {
      rd[i] = pops + opposite(i) * stride + start - offset[i];
      wr[i] = pops + i * stride + start + offset[i];
    } else {
      rd[i] = pops + i * stride + start;
      wr[i] = pops + opposite(i) * stride + start;
    }
  }
}

template <class L, class R, class Coll, bool Odd>
[[gnu::always_inline]] inline void aa_interval(R* __restrict pops, std::int64_t stride,
                                               const std::int64_t* offset, std::int64_t start,
                                               int length, const CollisionParams<R>& p) {
  constexpr int Q = L::Q;
  const R* rd[Q];
  R* wr[Q];
  aa_slots<L, R, Odd>(pops, stride, offset, start, rd, wr);
#pragma GCC ivdep
  for (int x = 0; x < length; ++x) {
    R g[Q];
#pragma GCC unroll 32
    for (int i = 0; i < Q; ++i) g[i] = rd[i][x];
    Coll::collide(g, p);
#pragma GCC unroll 32
    for (int i = 0; i < Q; ++i) wr[i][x] = g[i];
  }
}

// The same step over runs of consecutive partially saturated cells, each
// cell k of a run with its own entry first + k of the cell arrays
// (partial_cells.h; psm_collision.h). The cells are independent as in an
// interval, and disjoint from the intervals' cells.
template <class L, class R, class CellColl, bool Odd, class Run, class View>
void aa_partial_runs(R* __restrict pops, std::int64_t stride, const std::int64_t* offset, const std::vector<Run>& runs,
                     const CollisionParams<R>& params, const View& view, [[maybe_unused]] int threads) {
  constexpr int Q = L::Q;
  const std::int64_t n = std::int64_t(runs.size());
  const CollisionParams<R> p = params;
  const View v = view;
#pragma omp parallel for schedule(static) num_threads(threads) if (n > 512)
  for (std::int64_t r = 0; r < n; ++r) {
    const R* rd[Q];
    R* wr[Q];
    aa_slots<L, R, Odd>(pops, stride, offset, runs[std::size_t(r)].start, rd, wr);
    const std::int64_t first = runs[std::size_t(r)].first;
    const int length = runs[std::size_t(r)].length;
#pragma GCC ivdep
    for (int x = 0; x < length; ++x) {
      R g[Q];
#pragma GCC unroll 32
      for (int i = 0; i < Q; ++i) g[i] = rd[i][x];
      CellColl::collide(g, p, v, first + x);
#pragma GCC unroll 32
      for (int i = 0; i < Q; ++i) wr[i][x] = g[i];
    }
  }
}

template <class L, class R, class Coll, bool Odd>
void aa_stream_collide(R* __restrict pops, std::int64_t stride, const std::int64_t* offset,
                       const std::vector<Interval>& intervals, const CollisionParams<R>& params,
                       [[maybe_unused]] int threads) {
  const std::int64_t n_intervals = std::int64_t(intervals.size());
  // Threads only pay off above a few tens of thousands of cells (both
  // unused in a build without OpenMP).
  [[maybe_unused]] const bool big = n_intervals > 0 && n_intervals * intervals[0].length > 16384;
  const CollisionParams<R> p = params;
#pragma omp parallel for schedule(static) num_threads(threads) if (big)
  for (std::int64_t k = 0; k < n_intervals; ++k)
    aa_interval<L, R, Coll, Odd>(pops, stride, offset, intervals[k].start, intervals[k].length, p);
}

}  // namespace lbm::detail
