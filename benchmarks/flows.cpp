#include "flows.h"

#include <cmath>

namespace bench {

double viscosity(double tau) { return lbm::viscosity_of_tau(tau); }

void set_equilibrium_field(lbm::Lattice& lat,
                           const std::function<std::array<double, 3>(double, double)>& u) {
  const lbm::Config& c = lat.config();
  for (int y = 0; y < c.ny; ++y)
    for (int x = 0; x < c.nx; ++x) lat.set_equilibrium(x, y, 0, 1.0, u(x + 0.5, y + 0.5));
}

double poiseuille_force(double nu, double u_max, int D) { return 8.0 * nu * u_max / (double(D) * D); }

double poiseuille_velocity(double g, double nu, int D, double y) {
  return g / (2.0 * nu) * y * (D - y);
}

double shear_wave_velocity(double U, double nu, int N, double y, double t) {
  const double k = 2.0 * M_PI / N;
  return U * std::exp(-nu * k * k * t) * std::sin(k * y);
}

double shear_wave_amplitude(const lbm::Fields& f) {
  const double k = 2.0 * M_PI / f.ny;
  double s = 0.0;
  for (int y = 0; y < f.ny; ++y)
    for (int x = 0; x < f.nx; ++x) s += f.ux[f.index(x, y)] * std::sin(k * (y + 0.5));
  return 2.0 * s / (double(f.nx) * f.ny);
}

std::array<double, 3> double_shear_layer(double U, double kappa, double delta, int N, double x,
                                         double y) {
  const double yn = y / N, xn = x / N;
  const double ux = yn <= 0.5 ? U * std::tanh(kappa * (yn - 0.25)) : U * std::tanh(kappa * (0.75 - yn));
  const double uy = delta * U * std::sin(2.0 * M_PI * (xn + 0.25));
  return {ux, uy, 0.0};
}

std::array<double, 3> perturbed_shear_wave(double U, double delta, int N, double x, double y) {
  const double k = 2.0 * M_PI / N;
  return {U * std::sin(k * y), delta * U * std::sin(k * x), 0.0};
}

}  // namespace bench
