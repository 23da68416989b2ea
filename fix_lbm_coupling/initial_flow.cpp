#include "initial_flow.h"

#include <cmath>
#include <string>

#include "input_error.h"
#include "text_format.h"
#include "lbm/descriptors.h"

namespace lbdem {

namespace {

// The one axis with walls on both faces; for couette, at least one moving.
int wall_axis(const lbm::Config& cfg, int dim, InitialFlow kind) {
  const char* name = kind == InitialFlow::Couette ? "init_flow couette" : "init_flow poiseuille";
  int axis = -1;
  std::string walled;  // the axes with walls on both faces, for the message
  for (int a = 0; a < dim; ++a) {
    const lbm::FaceBoundary &lo = cfg.faces[std::size_t(2 * a)], &hi = cfg.faces[std::size_t(2 * a + 1)];
    const bool walls = lo.kind != lbm::FaceBoundary::Periodic && hi.kind != lbm::FaceBoundary::Periodic;
    const bool moving = lo.kind == lbm::FaceBoundary::MovingWall || hi.kind == lbm::FaceBoundary::MovingWall;
    if (walls) walled += std::string(walled.empty() ? "" : " and ") + "xyz"[a];
    if (!walls || (kind == InitialFlow::Couette && !moving)) continue;
    if (axis >= 0)
      throw InputError(std::string(name) + ": more than one axis has walls on both faces (" + walled +
                       "); the profile is ambiguous");
    axis = a;
  }
  if (axis < 0)
    throw InputError(kind == InitialFlow::Couette
                         ? "init_flow couette needs one axis with walls on both faces ('boundary f'), at least one "
                           "of them moving (wall_velocity)"
                         : "init_flow poiseuille needs one axis with walls on both faces ('boundary f')");
  return axis;
}

}  // namespace

int initialise_channel_profile(lbm::Lattice& lattice, InitialFlow kind) {
  const lbm::Config& cfg = lattice.config();
  const int dim = cfg.stencil == lbm::Stencil::D2Q9 ? 2 : 3;
  const int axis = wall_axis(cfg, dim, kind);

  const std::array<double, 3> u_lo = cfg.faces[std::size_t(2 * axis)].velocity;
  const std::array<double, 3> u_hi = cfg.faces[std::size_t(2 * axis + 1)].velocity;
  std::array<double, 3> F{};
  if (kind == InitialFlow::Poiseuille) {
    F = cfg.body_force;
    if (F[std::size_t(axis)] != 0.0)
      throw InputError("init_flow poiseuille: the body force has a component across the walls (" +
                       format("%g", F[std::size_t(axis)]) + " lattice units along the wall axis " + "xyz"[axis] +
                       "): drive along the channel only");
    F[std::size_t(axis)] = 0.0;
    double along = 0.0;
    for (int b = 0; b < 3; ++b) along += std::abs(F[std::size_t(b)]);
    if (along == 0.0) throw InputError("init_flow poiseuille needs a body force along the walls (gradP or force)");
  }
  // Under MPI the lattice is one block: the profile runs over the whole grid
  // (decomposition.h), so positions are global.
  const int n[3] = {cfg.nx, cfg.ny, cfg.nz};
  const lbm::Decomposition& dec = cfg.decomposition;
  const double L = dec.global[std::size_t(axis)] > 0 ? dec.global[std::size_t(axis)] : n[axis];
  const double first = dec.offset[std::size_t(axis)];
  const double nu = lbm::viscosity_of_tau(cfg.tau);
  const int Q = lattice.q();
  std::array<int, 3> c[32];  // directions and weights once, not per cell
  double w[32];
  for (int i = 0; i < Q; ++i) {
    c[i] = lattice.velocity(i);
    w[i] = lattice.weight(i);
  }

  double f[32];
  for (int z = 0; z < cfg.nz; ++z)
    for (int y = 0; y < cfg.ny; ++y)
      for (int x = 0; x < cfg.nx; ++x) {
        if (lattice.flag(x, y, z) != lbm::CellFlag::Fluid) continue;
        const int idx[3] = {x, y, z};
        const double s = first + idx[axis] + 0.5;
        // u_b(s) and its gradient G_b = d u_b / d s (only along the wall axis).
        std::array<double, 3> u, G;
        for (std::size_t b = 0; b < 3; ++b) {
          u[b] = u_lo[b] + (u_hi[b] - u_lo[b]) * s / L + F[b] * s * (L - s) / (2.0 * nu);
          G[b] = (u_hi[b] - u_lo[b]) / L + F[b] * (L - 2.0 * s) / (2.0 * nu);
        }
        // Guo forcing adds F/2 to the populations' first moment: the
        // populations carry u - F/2 (rho = 1) so that the fluid velocity is u.
        std::array<double, 3> u_pop;
        for (std::size_t b = 0; b < 3; ++b) u_pop[b] = u[b] - 0.5 * F[b];
        lattice.set_equilibrium(x, y, z, 1.0, u_pop);
        lattice.read_cell(x, y, z, f);
        // First-order non-equilibrium part:
        // -tau w_i / c_s^2 sum_b (c_i,axis c_i,b - c_s^2 delta_axis,b) G_b.
        for (int i = 0; i < Q; ++i) {
          double q = 0.0;
          for (int b = 0; b < 3; ++b) q += (c[i][axis] * c[i][b] - (axis == b ? lbm::cs2 : 0.0)) * G[std::size_t(b)];
          f[i] -= cfg.tau * w[i] / lbm::cs2 * q;
        }
        lattice.write_cell(x, y, z, f);
      }
  return axis;
}

void initialise_uniform_flow(lbm::Lattice& lattice, const std::array<double, 3>& u) {
  const lbm::Config& cfg = lattice.config();
  for (int z = 0; z < cfg.nz; ++z)
    for (int y = 0; y < cfg.ny; ++y)
      for (int x = 0; x < cfg.nx; ++x)
        if (lattice.flag(x, y, z) == lbm::CellFlag::Fluid) lattice.set_equilibrium(x, y, z, 1.0, u);
}

}  // namespace lbdem
