// Couette flow between a resting wall (y = 0) and a wall moving at U along x
// (y = D), both half-way bounce-back, the moving one with Ladd's term
// -2 w_i rho_0 (c_i . u_w) / cs^2. Steady profile: u_x = U y / D at the cell
// centres y = j + 1/2; the discrete solution is exact for a linear profile,
// so the tolerance is 1e-9 of U for both collision operators.
#include "check.h"
#include "lbm/lattice.h"

using namespace lbdem_test;

void run(lbm::Stencil stencil, lbm::Collision collision) {
  lbm::Config cfg;
  cfg.stencil = stencil;
  cfg.nx = 4;
  cfg.ny = 32;
  cfg.nz = stencil == lbm::Stencil::D3Q19 ? 4 : 1;
  cfg.faces = lbm::channel_y();
  const double U = 0.02;
  cfg.faces[3].kind = lbm::FaceBoundary::MovingWall;
  cfg.faces[3].velocity = {U, 0.0, 0.0};
  cfg.tau = 0.9;
  cfg.collision = collision;
  auto lat = lbm::make_lattice(cfg);
  lat->step(40000);  // ~ 15 diffusion times D^2 / nu
  const lbm::Fields f = lat->fields();
  double err = 0.0;
  for (int y = 0; y < cfg.ny; ++y)
    err = std::max(err, std::fabs(f.ux[f.index(1, y, 0)] - U * (y + 0.5) / cfg.ny) / U);
  const std::string n = std::string(lbm::to_string(stencil)) + " " + lbm::to_string(collision);
  check_below(n + " Couette max |u - U y / D| / U", err, 1e-9);
  check_below(n + " Couette |u_y| / U", std::fabs(f.uy[f.index(1, cfg.ny / 2, 0)]) / U, 1e-12);
}

int main() {
  for (auto s : {lbm::Stencil::D2Q9, lbm::Stencil::D3Q19})
    for (auto c : {lbm::Collision::BGK, lbm::Collision::TRT}) run(s, c);
  return summary();
}
