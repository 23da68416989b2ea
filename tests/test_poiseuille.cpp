// Planar Poiseuille flow (Appendix A1, Eq. A1-A2): a body-force driven
// channel of ny = 101 fluid rows between half-way bounce-back walls at
// y = 0 and y = D = 101, periodic along the flow, tau = 1.1, run from rest to
// steady state and compared with u(y) = g/(2 nu) y (D - y) at the cell
// centres y = j + 1/2. Error = max |u - u_exact| / U_max.
//
// Tolerances: BGK 2e-4 (the discrete BGK solution carries the tau-dependent
// bounce-back slip; about 9e-5 here), TRT with Lambda = 3/16 1e-10 (exact
// for this flow up to round-off). Single precision storage is checked at
// 1e-3 (it stagnates once the per-step change falls below the storage
// resolution; see benchmarks/ for its measured error).
//
// usage: test_poiseuille D2Q9|D3Q19 bgk|trt [single]
#include <cstring>

#include "check.h"
#include "lbm/lattice.h"

using namespace lbdem_test;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s D2Q9|D3Q19 bgk|trt [single]\n", argv[0]);
    return 2;
  }
  lbm::Config cfg;
  const bool three_d = std::strcmp(argv[1], "D3Q19") == 0;
  const bool trt = std::strcmp(argv[2], "trt") == 0;
  const bool single = argc > 3 && std::strcmp(argv[3], "single") == 0;
  cfg.stencil = three_d ? lbm::Stencil::D3Q19 : lbm::Stencil::D2Q9;
  cfg.nx = three_d ? 4 : 10;
  cfg.ny = 101;
  cfg.nz = three_d ? 4 : 1;
  cfg.faces = lbm::channel_y();
  cfg.tau = 1.1;
  cfg.collision = trt ? lbm::Collision::TRT : lbm::Collision::BGK;
  cfg.precision = single ? lbm::Precision::Single : lbm::Precision::Double;
  const double g = 1e-6, nu = lbm::viscosity_of_tau(cfg.tau), D = cfg.ny;
  cfg.body_force = {g, 0.0, 0.0};
  auto lat = lbm::make_lattice(cfg);

  // Steady state: the centreline velocity changes by less than 1e-12 of
  // itself over 1000 steps (or storage resolution stops it changing).
  const int xc = cfg.nx / 2, yc = cfg.ny / 2, zc = cfg.nz / 2;
  double previous = 0.0;
  const long max_steps = 400000;
  while (lat->time() < max_steps) {
    lat->step(1000);
    const double u = lat->cell_moments(xc, yc, zc).u[0];
    if (std::fabs(u - previous) <= 1e-12 * std::fabs(u)) break;
    previous = u;
  }
  const lbm::Fields f = lat->fields();
  const double u_max = g * D * D / (8.0 * nu);
  double err = 0.0, transverse = 0.0, spread = 0.0;
  for (int y = 0; y < cfg.ny; ++y) {
    const double yy = y + 0.5;
    const double exact = g / (2.0 * nu) * yy * (D - yy);
    const double u = f.ux[f.index(xc, y, zc)];
    err = std::max(err, std::fabs(u - exact) / u_max);
    transverse = std::max(transverse, std::fabs(f.uy[f.index(xc, y, zc)]) / u_max);
    for (int z = 0; z < cfg.nz; ++z)
      for (int x = 0; x < cfg.nx; ++x)
        spread = std::max(spread, std::fabs(f.ux[f.index(x, y, z)] - u) / u_max);
  }
  const std::string n = std::string(argv[1]) + " " + argv[2] + (single ? " single" : "");
  std::printf("%s: steady after %ld steps, U_max = %.6e\n", n.c_str(), lat->time(), u_max);
  const double tol = single ? 1e-3 : (trt ? 1e-10 : 2e-4);
  check_below(n + " max |u - u_exact| / U_max", err, tol);
  check_below(n + " max |u_y| / U_max", transverse, single ? 1e-5 : 1e-12);
  check_below(n + " variation of u_x along the periodic directions / U_max", spread, single ? 1e-5 : 1e-12);
  if (!trt && !single)  // BGK's error is the known slip, not zero: the test sees it
    check_true(n + " BGK slip error is resolved (> 1e-5)", err > 1e-5);
  return summary();
}
