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
// sum_s B_s u_s u_s, so the cell needs only those (lattice.h, PartialCells),
// however many particles share it.
#pragma once

#include "lbm/collision.h"
#include "lbm/equilibrium.h"
#include "lbm/lattice.h"

#include <cstdint>

namespace lbm {

// The partially saturated cells of a step as arrays, one entry per cell
// (PartialCells, or the lattice's single-precision copy of them): the kernel
// runs over consecutive cells with unit-stride loads and stores, so it
// vectorises as the fluid kernel does.
template <class R>
struct PartialCellView {
  const R* solid;      // B
  const R* u1[3];      // sum_s B_s u_s
  const R* u2[6];      // sum_s B_s u_s u_s: xx yy zz xy xz yz
  R* rho;              // out: density before the collision
  R* j[3];             // out: sum_i f_i c_i before the collision
};

template <class L, class R, class Fluid>
struct PartiallySaturated {
  // In +/- pairs of directions, as the fluid collisions: each pair shares
  // c_i . u and c_i . (sum B_s u_s), and the equilibria of i and -i are the
  // symmetric part plus and minus the antisymmetric one. The fluid collision
  // runs for every cell, weighted by 1 - B (zero in a fully covered one):
  // no branch, so consecutive cells vectorise.
  [[gnu::always_inline]] static inline void collide(R g[], const CollisionParams<R>& p, const PartialCellView<R>& v,
                                                    std::int64_t k) {
    R drho, j[3];
    shifted_moments<L, R>(g, drho, j);
    const R rho = R(1) + drho;
    const R inv_rho = R(1) / rho;
    const R u[3] = {j[0] * inv_rho, j[1] * inv_rho, j[2] * inv_rho};
    const R b = v.solid[k];
    R fluid[L::Q];
#pragma GCC unroll 32
    for (int i = 0; i < L::Q; ++i) fluid[i] = g[i];
    Fluid::collide(fluid, p);
    const R m1[3] = {v.u1[0][k], v.u1[1][k], v.u1[2][k]};
    const R m2[6] = {v.u2[0][k], v.u2[1][k], v.u2[2][k], v.u2[3][k], v.u2[4][k], v.u2[5][k]};
    const R trace = m2[0] + m2[1] + m2[2];
    const R uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    const R keep = R(1) - b;
    // Rest direction: its own opposite, symmetric parts only.
    {
      const R w = R(L::w[0]);
      const R eq = w * drho + w * rho * (R(-1.5) * uu);
      const R solid_eq = w * (b * drho + rho * (R(-1.5) * trace));
      g[0] = g[0] + keep * (fluid[0] - g[0]) - b * eq + solid_eq;
    }
#pragma GCC unroll 32
    for (int i = 1; i < L::Q; i += 2) {
      const R cx = R(L::c[i][0]), cy = R(L::c[i][1]), cz = R(L::c[i][2]);
      const R w = R(L::w[i]);
      const R cu = cx * u[0] + cy * u[1] + cz * u[2];
      const R eq_sym = w * drho + w * rho * (R(4.5) * cu * cu - R(1.5) * uu);
      const R eq_anti = w * rho * R(3) * cu;
      // sum_s B_s g^eq(rho, u_s) along +-c_i, from the moments of the solid velocities.
      const R cm1 = cx * m1[0] + cy * m1[1] + cz * m1[2];
      const R cm2c = cx * cx * m2[0] + cy * cy * m2[1] + cz * cz * m2[2] +
                     R(2) * (cx * cy * m2[3] + cx * cz * m2[4] + cy * cz * m2[5]);
      const R solid_sym = w * (b * drho + rho * (R(4.5) * cm2c - R(1.5) * trace));
      const R solid_anti = w * rho * R(3) * cm1;
      const R gi = g[i], go = g[i + 1];
      // f_-i - f^eq_-i(rho, u) bounced into i, and the reverse.
      const R neq_into_i = go - (eq_sym - eq_anti), neq_into_o = gi - (eq_sym + eq_anti);
      g[i] = gi + keep * (fluid[i] - gi) + b * (neq_into_i - gi) + solid_sym + solid_anti;
      g[i + 1] = go + keep * (fluid[i + 1] - go) + b * (neq_into_o - go) + solid_sym - solid_anti;
    }
    v.rho[k] = rho;
    v.j[0][k] = j[0];
    v.j[1][k] = j[1];
    v.j[2][k] = j[2];
  }

  // Entry k of the caller's arrays, one cell at a time (tests; the lattice
  // sweeps runs of them through a view).
  static void collide(R g[], const CollisionParams<R>& p, PartialCells& cells, std::size_t k) {
    const R solid = R(cells.solid[k]);
    R u1[3], u2[6];
    for (int a = 0; a < 3; ++a) u1[a] = R(cells.solid_velocity[std::size_t(a)][k]);
    for (int a = 0; a < 6; ++a) u2[a] = R(cells.solid_velocity2[std::size_t(a)][k]);
    R rho, j[3];
    const PartialCellView<R> v{&solid, {&u1[0], &u1[1], &u1[2]}, {&u2[0], &u2[1], &u2[2], &u2[3], &u2[4], &u2[5]},
                               &rho, {&j[0], &j[1], &j[2]}};
    collide(g, p, v, 0);
    cells.rho[k] = double(rho);
    for (int a = 0; a < 3; ++a) cells.momentum[std::size_t(a)][k] = double(j[a]);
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
