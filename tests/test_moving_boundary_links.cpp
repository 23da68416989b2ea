// The moving-boundary hooks the particle coupling uses: Obstacle cells whose
// links the caller supplies each step (MovingLink), with the outgoing
// population reported for the momentum exchange.
//  1. Walls built from Obstacle rows with resting links give the same
//     Poiseuille fields as the lattice's own face walls, bit for bit.
//  2. The momentum exchange on those links, sum_links c_i (f_out + f_in),
//     balances the body force on the fluid at steady state:
//     F_walls = g N_fluid (relative 1e-9).
//  3. A top Obstacle row whose links move at U gives the Couette profile of
//     a moving face wall, bit for bit.
#include <algorithm>
#include <vector>

#include "check.h"
#include "lbm/lattice.h"

using namespace lbdem_test;

struct Channel {
  std::unique_ptr<lbm::Lattice> lat;
  std::vector<lbm::MovingLink> links;
};

// ny fluid rows between Obstacle rows 0 and ny + 1 of a y-periodic lattice.
Channel obstacle_channel(int nx, int ny, double tau, double g, double u_top) {
  lbm::Config cfg;
  cfg.nx = nx;
  cfg.ny = ny + 2;
  cfg.tau = tau;
  cfg.body_force = {g, 0, 0};
  Channel ch{lbm::make_lattice(cfg), {}};
  for (int x = 0; x < nx; ++x) {
    ch.lat->set_flag(x, 0, 0, lbm::CellFlag::Obstacle);
    ch.lat->set_flag(x, ny + 1, 0, lbm::CellFlag::Obstacle);
  }
  for (int x = 0; x < nx; ++x)
    for (int i = 1; i < ch.lat->q(); ++i) {
      const int cy = ch.lat->velocity(i)[1];
      if (cy < 0) ch.links.push_back({ch.lat->cell_index(x, 1, 0), i, {0, 0, 0}});
      if (cy > 0) ch.links.push_back({ch.lat->cell_index(x, ny, 0), i, {u_top, 0, 0}});
    }
  ch.lat->set_moving_links(&ch.links);
  return ch;
}

std::unique_ptr<lbm::Lattice> face_channel(int nx, int ny, double tau, double g, double u_top) {
  lbm::Config cfg;
  cfg.nx = nx;
  cfg.ny = ny;
  cfg.tau = tau;
  cfg.faces = lbm::channel_y();
  if (u_top != 0.0) {
    cfg.faces[3].kind = lbm::FaceBoundary::MovingWall;
    cfg.faces[3].velocity = {u_top, 0, 0};
  }
  cfg.body_force = {g, 0, 0};
  return lbm::make_lattice(cfg);
}

double max_difference(const lbm::Lattice& a, const lbm::Lattice& b, int nx, int ny) {
  const lbm::Fields fa = a.fields(), fb = b.fields();
  double d = 0;
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const std::size_t ka = fa.index(x, y + 1), kb = fb.index(x, y);
      d = std::max({d, std::fabs(fa.ux[ka] - fb.ux[kb]), std::fabs(fa.uy[ka] - fb.uy[kb]),
                    std::fabs(fa.rho[ka] - fb.rho[kb])});
    }
  return d;
}

int main() {
  const int nx = 10, ny = 21;
  const double tau = 1.1, g = 1e-6;
  {
    Channel ch = obstacle_channel(nx, ny, tau, g, 0.0);
    auto ref = face_channel(nx, ny, tau, g, 0.0);
    ch.lat->step(30001);  // odd count: both AA parities end here
    ref->step(30001);
    check_below("Poiseuille, Obstacle rows vs face walls: max field difference",
                max_difference(*ch.lat, *ref, nx, ny), 0.0);
    double fx = 0, fy = 0, f_in_mismatch = 0;
    for (const lbm::MovingLink& l : ch.links) {
      const double f_in = l.f_out + lbm::bounce_back_correction(*ch.lat, l.dir, l.velocity);
      f_in_mismatch = std::max(f_in_mismatch, std::fabs(l.f_in - f_in));
      fx += ch.lat->velocity(l.dir)[0] * (l.f_out + f_in);
      fy += ch.lat->velocity(l.dir)[1] * (l.f_out + f_in);
    }
    check_below("reported f_in = f_out + bounce_back_correction", f_in_mismatch, 1e-15);
    const double expected = g * nx * ny;
    check_near("momentum exchange on the walls / (g N_fluid)", fx / expected, 1.0, 1e-9);
    check_below("net normal force on the two walls / (g N_fluid)", std::fabs(fy) / expected, 1e-9);
  }
  {
    const double U = 0.01;
    Channel ch = obstacle_channel(nx, ny, tau, 0.0, U);
    auto ref = face_channel(nx, ny, tau, 0.0, U);
    ch.lat->step(20000);
    ref->step(20000);
    check_below("Couette, moving Obstacle links vs moving face wall: max field difference",
                max_difference(*ch.lat, *ref, nx, ny), 0.0);
    const lbm::Fields f = ch.lat->fields();
    check_near("Couette via moving links: u at the top fluid row / U",
               f.ux[f.index(3, ny)] / U, (ny - 0.5) / ny, 1e-9);
  }
  return summary();
}
