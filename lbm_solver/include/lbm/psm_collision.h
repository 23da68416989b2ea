// The collision of a partially saturated cell (Noble & Torczynski 1998), as
// a policy around a fluid collision of collision.h:
//
//   f_i^+ = f_i + (1 - B) Omega^f_i + sum_s B_s Omega^s_i,
//   Omega^s_i = [f_-i - f^eq_-i(rho, u)] - [f_i - f^eq_i(rho, u_s)],
//
// Omega^f the fluid's own collision with its forcing (so a fully covered
// cell, B = 1, takes no body force: the particle's volume carries the drive,
// as with the bounce-back coupling), u = sum_i f_i c_i / rho the cell's
// velocity, u_s the velocity of particle s at the cell centre, and B_s its
// weight (psm_coupling.h). The solid term bounces the non-equilibrium part
// back and replaces the equilibrium by the solid's, so a cell that moves
// with the solid has no momentum to exchange: sum_i c_i Omega^s_i =
// rho u_s - sum_i f_i c_i. It conserves mass exactly (sum_i Omega^s_i = 0).
// sum_s B_s f^eq_i(rho, u_s) is linear in the moments sum_s B_s u_s and
// sum_s B_s u_s u_s, so the cell needs only those (lattice.h, PartialCell),
// however many particles share it.
#pragma once

#include "lbm/collision.h"
#include "lbm/equilibrium.h"
#include "lbm/lattice.h"

namespace lbm {

template <class L, class R, class Fluid>
struct PartiallySaturated {
  [[gnu::always_inline]] static inline void collide(R g[], const CollisionParams<R>& p, PartialCell& cell) {
    R drho, j[3];
    shifted_moments<L, R>(g, drho, j);
    const R rho = R(1) + drho;
    const R u[3] = {j[0] / rho, j[1] / rho, j[2] / rho};
    R fluid[L::Q];
#pragma GCC unroll 32
    for (int i = 0; i < L::Q; ++i) fluid[i] = g[i];
    Fluid::collide(fluid, p);

    const R b = R(cell.solid);
    const R m1[3] = {R(cell.solid_velocity[0]), R(cell.solid_velocity[1]), R(cell.solid_velocity[2])};
    const auto& s2 = cell.solid_velocity2;
    const R m2[6] = {R(s2[0]), R(s2[1]), R(s2[2]), R(s2[3]), R(s2[4]), R(s2[5])};
    const R trace = m2[0] + m2[1] + m2[2];
    R out[L::Q];
#pragma GCC unroll 32
    for (int i = 0; i < L::Q; ++i) {
      const int o = opposite(i);
      const R cx = R(L::c[i][0]), cy = R(L::c[i][1]), cz = R(L::c[i][2]);
      // sum_s B_s g^eq_i(rho, u_s), from the two moments of the solid velocities.
      const R cm1 = cx * m1[0] + cy * m1[1] + cz * m1[2];
      const R cm2c = cx * cx * m2[0] + cy * cy * m2[1] + cz * cz * m2[2] +
                     R(2) * (cx * cy * m2[3] + cx * cz * m2[4] + cy * cz * m2[5]);
      const R solid_eq = R(L::w[i]) * (b * drho + rho * (R(3) * cm1 + R(4.5) * cm2c - R(1.5) * trace));
      const R neq_opposite = g[o] - shifted_equilibrium<L, R>(o, drho, u);
      out[i] = g[i] + (R(1) - b) * (fluid[i] - g[i]) + b * (neq_opposite - g[i]) + solid_eq;
    }
#pragma GCC unroll 32
    for (int i = 0; i < L::Q; ++i) g[i] = out[i];
    cell.rho = double(rho);
    for (int a = 0; a < 3; ++a) cell.momentum[std::size_t(a)] = double(j[a]);
  }
};

// The weight of a cell a particle covers to the solid fraction eps, for
// relaxation time tau (Noble & Torczynski 1998): B = eps at eps = 0 and 1,
// below it in between, the more so the smaller tau - 1/2. Noble & Torczynski
// chose it so that a partly covered cell's fluid part relaxes as the fluid
// with tau would, and it weakens the solid term's dependence on tau.
inline double psm_weight(double eps, double tau) {
  const double t = tau - 0.5;
  return eps * t / ((1.0 - eps) + t);
}

}  // namespace lbm
