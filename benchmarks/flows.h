// Analytic flows the accuracy and stability benchmarks set up and compare
// with, in lattice units (cell centres at j + 1/2, rho_0 = 1).
#pragma once

#include <array>
#include <functional>

#include "lbm/lattice.h"

namespace bench {

// Kinematic viscosity of relaxation time tau: nu = (tau - 1/2) / 3.
double viscosity(double tau);

// Sets every interior cell to the equilibrium at rho = 1 and u(x, y) given
// at the cell centre (x + 1/2, y + 1/2) (2D lattices).
void set_equilibrium_field(lbm::Lattice& lat,
                           const std::function<std::array<double, 3>(double x, double y)>& u);

// Planar Poiseuille flow between half-way walls at y = 0 and y = D, driven
// by the body force g: u(y) = g / (2 nu) y (D - y), peak g D^2 / (8 nu).
double poiseuille_force(double nu, double u_max, int D);
double poiseuille_velocity(double g, double nu, int D, double y);

// Decaying shear wave in an N x N periodic box: u_x = U e^{-nu k^2 t} sin(k y),
// k = 2 pi / N.
double shear_wave_velocity(double U, double nu, int N, double y, double t);
// Amplitude of the sin(k y) mode of u_x (projection over all cells).
double shear_wave_amplitude(const lbm::Fields& f);

// Doubly periodic shear layer (Minion & Brown 1997) in an N x N box: two
// layers of width ~ N / kappa at y = N/4 and 3N/4, and a transverse
// perturbation of relative size delta.
std::array<double, 3> double_shear_layer(double U, double kappa, double delta, int N, double x,
                                         double y);
// Sinusoidal shear wave with a transverse perturbation of relative size delta.
std::array<double, 3> perturbed_shear_wave(double U, double delta, int N, double x, double y);

}  // namespace bench
