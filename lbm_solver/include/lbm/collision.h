// Collision operators with Guo forcing, as compile-time policies.
//
// BGK (Eq. 2-3) with Guo et al. (2002) forcing (Eq. 6-7): the velocity in the
// equilibrium is u = (sum_i f_i c_i + F/2) / rho and the source term is
//   S_i = (1 - omega/2) w_i [ (c_i - u)/cs^2 + (c_i.u) c_i / cs^4 ] . F.
//
// TRT (Ginzburg 2005, Ginzburg, Verhaeghe & d'Humieres 2008): the symmetric
// and antisymmetric parts of f relax with omega+ (viscosity) and omega-,
// linked by the magic parameter Lambda = (1/omega+ - 1/2)(1/omega- - 1/2).
// Lambda = 3/16 puts the half-way bounce-back wall exactly mid-link for any
// tau (exact for Poiseuille flow). The Guo source is split the same way,
// its parts scaled by (1 - omega+/2) and (1 - omega-/2).
//
// Each policy exposes collide(g) acting in place on shifted populations
// g_i = f_i - w_i. `Forced` removes the force terms at compile time.
#pragma once

#include "lbm/descriptors.h"
#include "lbm/equilibrium.h"

namespace lbm {

template <class R>
struct CollisionParams {
  R omega_plus;   // 1 / tau
  R omega_minus;  // TRT only
  R force[3];     // body force density, lattice units
};

// The collision in +/- pairs of directions: the symmetric part of each pair
// relaxes with omega_plus, the antisymmetric part with omega_minus, and the
// Guo source is split the same way. Working per pair halves the products
// c_i . u and c_i . F (each serves both directions of the pair).
template <class L, class R, bool Forced>
[[gnu::always_inline]] inline void collide_in_pairs(R g[], R wp, R wm, const R force[3]) {
  R drho, j[3];
  shifted_moments<L, R>(g, drho, j);
  const R rho = R(1) + drho;
  const R inv_rho = R(1) / rho;
  R u[3];
#pragma GCC unroll 3
  for (int a = 0; a < 3; ++a) u[a] = (j[a] + (Forced ? R(0.5) * force[a] : R(0))) * inv_rho;
  const R uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  const R uF = Forced ? u[0] * force[0] + u[1] * force[1] + u[2] * force[2] : R(0);
  const R kp = R(1) - R(0.5) * wp, km = R(1) - R(0.5) * wm;

  // Rest direction: symmetric part only.
  {
    const R w = R(L::w[0]);
    const R geq = w * drho + w * rho * (R(-1.5) * uu);
    g[0] = g[0] - wp * (g[0] - geq) + (Forced ? kp * w * R(-3) * uF : R(0));
  }
  // Pairs (i, i+1) are opposite directions.
#pragma GCC unroll 32
  for (int i = 1; i < L::Q; i += 2) {
    const R cx = R(L::c[i][0]), cy = R(L::c[i][1]), cz = R(L::c[i][2]);
    const R cu = cx * u[0] + cy * u[1] + cz * u[2];
    const R w = R(L::w[i]);
    const R eq_sym = w * drho + w * rho * (R(4.5) * cu * cu - R(1.5) * uu);
    const R eq_anti = w * rho * R(3) * cu;
    const R g_sym = R(0.5) * (g[i] + g[i + 1]);
    const R g_anti = R(0.5) * (g[i] - g[i + 1]);
    R d_sym = -wp * (g_sym - eq_sym);
    R d_anti = -wm * (g_anti - eq_anti);
    if constexpr (Forced) {
      const R cF = cx * force[0] + cy * force[1] + cz * force[2];
      d_sym += kp * w * (R(9) * cu * cF - R(3) * uF);
      d_anti += km * w * R(3) * cF;
    }
    g[i] += d_sym + d_anti;
    g[i + 1] += d_sym - d_anti;
  }
}

// BGK: both parts relax at 1/tau. Written in pairs as well: the same
// arithmetic per direction as the textbook form, about 20 % faster
// (benchmarks/: bench_kernel_variants, bgk-pairwise), equal to round-off.
template <class L, class R, bool Forced>
struct BGK {
  static constexpr const char* name = "BGK";
  [[gnu::always_inline]] static inline void collide(R g[], const CollisionParams<R>& p) {
    collide_in_pairs<L, R, Forced>(g, p.omega_plus, p.omega_plus, p.force);
  }
};

template <class L, class R, bool Forced>
struct TRT {
  static constexpr const char* name = "TRT";
  [[gnu::always_inline]] static inline void collide(R g[], const CollisionParams<R>& p) {
    collide_in_pairs<L, R, Forced>(g, p.omega_plus, p.omega_minus, p.force);
  }
};

// omega- from omega+ and the magic parameter Lambda.
inline double trt_omega_minus(double omega_plus, double magic) {
  const double lp = 1.0 / omega_plus - 0.5;
  return 1.0 / (0.5 + magic / lp);
}

}  // namespace lbm
