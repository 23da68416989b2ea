// Prototype of a change to the library's AA kernel, kept here to measure it
// against the library kernel (bench_kernel_variants): the same kernel asking
// GCC for 512-bit vectors. -march=native on this AVX-512 CPU makes GCC prefer
// 256-bit ones (-mprefer-vector-width=256), for fear of the clock drop that
// wide vectors cost on some Intel parts.
//
// The per-interval work is the library's own lbm::detail::aa_interval
// (always_inline, so it is compiled with the options of the function it is
// inlined into); only this thread loop around it is a copy of the library's
// aa_stream_collide, with the target attribute added.
#pragma once

#include <cstdint>
#include <vector>

#include "aa_kernel.h"
#include "lbm/collision.h"

namespace bench {

#if defined(__x86_64__) || defined(__i386__)
#define BENCH_PREFER_512_BIT_VECTORS [[gnu::target("prefer-vector-width=512")]]
#else
#define BENCH_PREFER_512_BIT_VECTORS
#endif

template <class L, class R, class Coll, bool Odd>
BENCH_PREFER_512_BIT_VECTORS void aa_stream_collide_zmm(
    R* __restrict pops, std::int64_t stride, const std::int64_t* offset,
    const std::vector<lbm::detail::Interval>& intervals, const lbm::CollisionParams<R>& params,
    int threads) {
  const std::int64_t n = std::int64_t(intervals.size());
  const bool big = n > 0 && n * intervals[0].length > 16384;  // as the library
  const lbm::CollisionParams<R> p = params;
#pragma omp parallel for schedule(static) num_threads(threads) if (big)
  for (std::int64_t k = 0; k < n; ++k)
    lbm::detail::aa_interval<L, R, Coll, Odd>(pops, stride, offset, intervals[k].start,
                                              intervals[k].length, p);
}

}  // namespace bench
