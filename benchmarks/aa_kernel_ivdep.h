// Prototype of a change to lbm_solver/src/aa_kernel.h, kept here to measure
// it against the library kernel (bench_kernel_variants).
//
// The library's inner loop carries "#pragma omp simd". GCC 12 then turns the
// per-cell array g[Q] into a per-lane "omp simd array" g[lane][i] and gives
// up ("not suitable for scatter store"), so the kernel runs scalar (check
// with -fopt-info-vec-missed or objdump: vmulsd/vfmadd231sd, no ymm/zmm).
// Here the same loop carries "#pragma GCC ivdep" instead (cells are
// independent, as the AA pattern guarantees), g[] is scalarised and the loop
// vectorises. The _zmm version also asks for 512-bit vectors: -march=native
// on this CPU prefers 256-bit ones (-mprefer-vector-width=256).
// Everything else (pointer set-up, collision, traffic) is unchanged. The
// collision code must be fully unrolled and inlined for the loop to
// vectorise: kernel_variant_ivdep.cpp, the only file that includes this
// header, is compiled with GCC parameters that ensure it (see there).
#pragma once

#include <cstdint>
#include <vector>

#include "aa_kernel.h"  // lbm::detail::Interval
#include "lbm/collision.h"
#include "lbm/descriptors.h"

namespace bench {

using lbm::detail::Interval;

// One interval of consecutive fluid cells. always_inline: it is compiled in
// the context (target options) of the function it is inlined into.
template <class L, class R, class Coll, bool Odd>
[[gnu::always_inline]] inline void aa_interval_ivdep(R* __restrict pops, std::int64_t stride,
                                                     const std::int64_t* offset,
                                                     std::int64_t start, int length,
                                                     const lbm::CollisionParams<R>& p) {
  constexpr int Q = L::Q;
  const R* rd[Q];
  R* wr[Q];
#pragma GCC unroll 32
  for (int i = 0; i < Q; ++i) {
    if constexpr (Odd) {
      rd[i] = pops + lbm::opposite(i) * stride + start - offset[i];
      wr[i] = pops + i * stride + start + offset[i];
    } else {
      rd[i] = pops + i * stride + start;
      wr[i] = pops + lbm::opposite(i) * stride + start;
    }
  }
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

template <class L, class R, class Coll, bool Odd>
void aa_stream_collide_ivdep(R* __restrict pops, std::int64_t stride, const std::int64_t* offset,
                             const std::vector<Interval>& intervals,
                             const lbm::CollisionParams<R>& params, int threads) {
  const std::int64_t n = std::int64_t(intervals.size());
  const lbm::CollisionParams<R> p = params;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::int64_t k = 0; k < n; ++k)
    aa_interval_ivdep<L, R, Coll, Odd>(pops, stride, offset, intervals[k].start,
                                       intervals[k].length, p);
}

#if defined(__x86_64__) || defined(__i386__)
#define BENCH_PREFER_512_BIT_VECTORS [[gnu::target("prefer-vector-width=512")]]
#else
#define BENCH_PREFER_512_BIT_VECTORS
#endif

template <class L, class R, class Coll, bool Odd>
BENCH_PREFER_512_BIT_VECTORS void aa_stream_collide_ivdep_zmm(
    R* __restrict pops, std::int64_t stride, const std::int64_t* offset,
    const std::vector<Interval>& intervals, const lbm::CollisionParams<R>& params, int threads) {
  const std::int64_t n = std::int64_t(intervals.size());
  const lbm::CollisionParams<R> p = params;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::int64_t k = 0; k < n; ++k)
    aa_interval_ivdep<L, R, Coll, Odd>(pops, stride, offset, intervals[k].start,
                                       intervals[k].length, p);
}

}  // namespace bench
