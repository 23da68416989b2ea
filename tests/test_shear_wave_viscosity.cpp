// Viscosity from a decaying shear wave: u_x(y, 0) = U sin(k y) in a periodic
// box decays as exp(-nu k^2 t) with nu = (tau - 1/2) / 3. The amplitude is
// the projection of u_x on sin(k y) at the cell centres; the decay rate is
// measured between t1 = 0.1 T and t2 = T, T = 1 / (nu k^2), after the
// initial non-equilibrium transient. Tolerance: 1% on nu, for two values of
// tau, both lattices and both collision operators.
#include <cmath>

#include "check.h"
#include "lbm/lattice.h"

using namespace lbdem_test;

double amplitude(const lbm::Lattice& lat, int n, double k) {
  const lbm::Fields f = lat.fields();
  double a = 0.0;
  for (int y = 0; y < n; ++y) a += f.ux[f.index(0, y, 0)] * std::sin(k * (y + 0.5));
  return 2.0 * a / n;
}

void run(lbm::Stencil stencil, lbm::Collision collision, double tau) {
  const int n = 64;
  lbm::Config cfg;
  cfg.stencil = stencil;
  cfg.nx = 4;
  cfg.ny = n;
  cfg.nz = stencil == lbm::Stencil::D3Q19 ? 4 : 1;
  cfg.tau = tau;
  cfg.collision = collision;
  auto lat = lbm::make_lattice(cfg);
  const double k = 2.0 * M_PI / n, U = 1e-3;
  for (int z = 0; z < cfg.nz; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < cfg.nx; ++x) lat->set_equilibrium(x, y, z, 1.0, {U * std::sin(k * (y + 0.5)), 0, 0});
  const double nu = lbm::viscosity_of_tau(tau);
  const long T = std::lround(1.0 / (nu * k * k));
  const long t1 = T / 10, t2 = T;
  lat->step(t1);
  const double a1 = amplitude(*lat, n, k);
  lat->step(t2 - t1);
  const double a2 = amplitude(*lat, n, k);
  const double nu_measured = std::log(a1 / a2) / (k * k * double(t2 - t1));
  const std::string name = std::string(lbm::to_string(stencil)) + " " + lbm::to_string(collision) +
                           " tau " + std::to_string(tau);
  check_near(name + " nu_measured / nu", nu_measured / nu, 1.0, 0.01);
}

int main() {
  for (auto s : {lbm::Stencil::D2Q9, lbm::Stencil::D3Q19})
    for (auto c : {lbm::Collision::BGK, lbm::Collision::TRT})
      for (double tau : {0.6, 1.5}) run(s, c, tau);
  return summary();
}
