// The flow a particle-free channel would reach, so fix lb/mbb can report Re_0
// and the lattice Mach number before a run starts.
//
// Planar Poiseuille flow between two walls a distance D apart, driven by a
// body force density G along the channel (a pressure gradient G = -dP/dx),
// Liu & Wu Eq. A1 and the text before Eq. A2:
//
//   u(y)   = G / (2 mu) y (D - y),          mu = rho nu
//   U_max  = G D^2 / (8 mu)                 (centre line)
//   U_mean = (1/D) int_0^D u dy = G D^2 / (12 mu) = (2/3) U_max
//   Re_0   = U_mean D / nu                  (ARCHITECTURE.md, "Units, 2D and the channel")
//
// The formulas are dimensionally homogeneous: they hold in SI and in lattice
// units alike (Table I: G = 1.92e-6, D = 100, nu = 0.2, rho = 1 gives
// U_mean = 8e-3 and Re_0 = 4).
#pragma once

#include <array>
#include <optional>

#include "lbm/lattice.h"

namespace lbdem {

struct PlanarPoiseuille {
  double u_max;
  double u_mean;
  double reynolds;  // Re_0 = U_mean D / nu
};

PlanarPoiseuille planar_poiseuille(double force_density, double height, double rho, double nu);

// A planar channel: the body force along one periodic axis and walls on
// exactly one other axis; the remaining axis, if any, is periodic.
struct ChannelAxes {
  int flow_axis;
  int wall_axis;
};

// The channel the faces and force describe, if they describe one. `dimension`
// is 2 or 3; in 2D the z faces are ignored.
std::optional<ChannelAxes> find_planar_channel(const lbm::Faces& faces,
                                               const std::array<double, 3>& force, int dimension);

// Lattice Mach number |u| / c_s, c_s = 1/sqrt(3).
double lattice_mach(double lattice_speed);

}  // namespace lbdem
