// Planar Poiseuille flow with the lattice library alone (no LIGGGHTS): the
// paper's Appendix A1 channel, 10 x 101 cells, tau = 1.1, body-force driven,
// run to steady state with BGK and with TRT, compared with Eq. A1.
// Writes poiseuille_profile.csv and summary.txt into --out DIR.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "lbm/lattice.h"

struct Result {
  lbm::Fields fields;
  long steps;
  double error;  // max |u - u_exact| / U_max
};

Result run(lbm::Collision collision, int nx, int ny, double tau, double g) {
  lbm::Config cfg;
  cfg.stencil = lbm::Stencil::D2Q9;
  cfg.nx = nx;
  cfg.ny = ny;
  cfg.faces = lbm::channel_y();  // periodic along x, half-way walls at y = 0 and y = ny
  cfg.tau = tau;
  cfg.collision = collision;
  cfg.body_force = {g, 0.0, 0.0};
  auto lattice = lbm::make_lattice(cfg);

  const double nu = lbm::viscosity_of_tau(tau), D = ny, u_max = g * D * D / (8.0 * nu);
  double previous = 0.0;
  while (lattice->time() < 1000000) {  // steady: centreline change < 1e-12 over 1000 steps
    lattice->step(1000);
    const double u = lattice->cell_moments(nx / 2, ny / 2).u[0];
    if (std::fabs(u - previous) <= 1e-12 * u) break;
    previous = u;
  }
  Result r{lattice->fields(), lattice->time(), 0.0};
  for (int y = 0; y < ny; ++y) {
    const double yy = y + 0.5, exact = g / (2.0 * nu) * yy * (D - yy);
    r.error = std::max(r.error, std::fabs(r.fields.ux[r.fields.index(0, y)] - exact) / u_max);
  }
  return r;
}

int main(int argc, char** argv) {
  std::string out = ".";
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--out") == 0) out = argv[i + 1];
  const int nx = 10, ny = 101;
  const double tau = 1.1, g = 1e-6;
  const double nu = lbm::viscosity_of_tau(tau), D = ny;
  const Result bgk = run(lbm::Collision::BGK, nx, ny, tau, g);
  const Result trt = run(lbm::Collision::TRT, nx, ny, tau, g);

  std::ofstream csv(out + "/poiseuille_profile.csv");
  csv.precision(17);
  csv << "y_over_D,u_bgk_over_umax,u_trt_over_umax,u_exact_over_umax\n";
  const double u_max = g * D * D / (8.0 * nu);
  for (int y = 0; y < ny; ++y) {
    const double yy = y + 0.5;
    csv << yy / D << ',' << bgk.fields.ux[bgk.fields.index(0, y)] / u_max << ','
        << trt.fields.ux[trt.fields.index(0, y)] / u_max << ',' << 4.0 * yy / D * (1.0 - yy / D) << '\n';
  }
  std::ofstream sum(out + "/summary.txt");
  char line[256];
  std::snprintf(line, sizeof line,
                "Poiseuille channel %d x %d, tau = %.2f, g = %.1e, Re = U_mean D / nu = %.3f\n", nx, ny,
                tau, g, (2.0 / 3.0) * u_max * D / nu);
  sum << line;
  std::snprintf(line, sizeof line, "BGK: steady after %ld steps, max |u - u_exact| / U_max = %.3e\n",
                bgk.steps, bgk.error);
  sum << line;
  std::snprintf(line, sizeof line, "TRT (Lambda = 3/16): steady after %ld steps, max |u - u_exact| / U_max = %.3e\n",
                trt.steps, trt.error);
  sum << line;
  return 0;
}
