// The prototype kernels of aa_kernel_ivdep.h, in a translation unit of their
// own: CMakeLists.txt compiles it with GCC parameters that stand in for two
// small changes to the library's collision headers (which are not copied
// here, so the prototype always runs the library's current collision code):
//   --param max-completely-peel-times=32 (default 16): the direction loop of
//       lbm::shifted_moments (equilibrium.h) has no "#pragma GCC unroll",
//       and D3Q19's 19 directions exceed the default, so it is not unrolled,
//       g[] stays in memory and the cell loop does not vectorise
//       ("complicated access pattern");
//   inlining limits raised: lbm::TRT<D2Q9,...>::collide is otherwise called,
//       not inlined ("statement clobbers memory"), which also blocks it.
// The equivalent source changes are "#pragma GCC unroll 32" on that loop and
// [[gnu::always_inline]] on the collide() functions.
#include "aa_kernel_ivdep.h"
#include "kernel_variant.h"
#include "lbm/descriptors.h"

namespace bench {

template <class L, class R, class Coll>
static AaKernelPair<R> pair_of(bool zmm) {
  if (zmm)
    return {&aa_stream_collide_ivdep_zmm<L, R, Coll, false>,
            &aa_stream_collide_ivdep_zmm<L, R, Coll, true>};
  return {&aa_stream_collide_ivdep<L, R, Coll, false>, &aa_stream_collide_ivdep<L, R, Coll, true>};
}

template <class L, class R>
AaKernelPair<R> ivdep_kernels(lbm::Collision collision, bool zmm) {
  if (collision == lbm::Collision::TRT) return pair_of<L, R, lbm::TRT<L, R, true>>(zmm);
  return pair_of<L, R, lbm::BGK<L, R, true>>(zmm);
}

template AaKernelPair<double> ivdep_kernels<lbm::D2Q9, double>(lbm::Collision, bool);
template AaKernelPair<float> ivdep_kernels<lbm::D2Q9, float>(lbm::Collision, bool);
template AaKernelPair<double> ivdep_kernels<lbm::D3Q19, double>(lbm::Collision, bool);
template AaKernelPair<float> ivdep_kernels<lbm::D3Q19, float>(lbm::Collision, bool);

}  // namespace bench
