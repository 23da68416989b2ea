// The AA kernels bench_kernel_variants times: a pair (even step, odd step)
// with the signature of lbm::detail::aa_stream_collide.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "aa_kernel.h"  // lbm::detail::Interval
#include "lbm/collision.h"
#include "lbm/lattice.h"

namespace bench {

template <class R>
using AaKernel = void (*)(R*, std::int64_t, const std::int64_t*,
                          const std::vector<lbm::detail::Interval>&,
                          const lbm::CollisionParams<R>&, int);

template <class R>
struct AaKernelPair {
  AaKernel<R> even, odd;
};

// The prototype kernels of aa_kernel_ivdep.h with a body force; zmm asks for
// 512-bit vectors. Defined in kernel_variant_ivdep.cpp.
template <class L, class R>
AaKernelPair<R> ivdep_kernels(lbm::Collision collision, bool zmm);

}  // namespace bench
