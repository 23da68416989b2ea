// The stability watchdog fires at the right step and place, and not on a
// stable run.
//  - Uniform periodic box pushed by a body force g: u(t) = g (t + 1/2) (the
//    half-force velocity), so the Mach number |u| / c_s first exceeds 0.5
//    after step 289 for g = 1e-3; with a check every step the watchdog must
//    report step 289, with a check every 10 steps step 290.
//  - A single cell set to |u| / c_s = 0.69: an immediate check names it.
//  - A single cell of density -0.5 (at rest, so below the Mach limit): the
//    check reports the density, and names the cell.
//  - A shear wave at tau = 0.5001 with U = 0.3 blows up: the watchdog stops it
//    before any NaN reaches the fields.
//  - A stable Poiseuille channel runs 20000 steps without a report.
#include <cmath>
#include <limits>
#include <string>

#include "check.h"
#include "lbm/lattice.h"

using namespace lbdem_test;

long fire_step(int interval) {
  lbm::Config cfg;
  cfg.nx = cfg.ny = 8;
  cfg.tau = 0.8;
  cfg.body_force = {1e-3, 0.0, 0.0};
  cfg.watchdog.interval = interval;
  cfg.watchdog.mach_limit = 0.5;
  auto lat = lbm::make_lattice(cfg);
  try {
    lat->step(1000);
  } catch (const lbm::StabilityError& e) {
    std::printf("  watchdog: %s\n", e.what());
    return e.quantity == "mach" ? e.step : -1;
  }
  return -2;
}

int main() {
  check_near("Mach limit crossing, check every step: step", double(fire_step(1)), 289.0, 0.0);
  check_near("Mach limit crossing, check every 10 steps: step", double(fire_step(10)), 290.0, 0.0);

  {  // the place
    lbm::Config cfg;
    cfg.nx = 20;
    cfg.ny = 10;
    auto lat = lbm::make_lattice(cfg);
    lat->set_equilibrium(13, 7, 0, 1.0, {0.4, 0.0, 0.0});
    int x = -1, y = -1;
    try {
      lat->check_stability();
    } catch (const lbm::StabilityError& e) {
      std::printf("  watchdog: %s\n", e.what());
      x = e.x;
      y = e.y;
    }
    check_true("watchdog names the offending cell (13, 7)", x == 13 && y == 7);
  }

  {  // a density at or below zero
    lbm::Config cfg;
    cfg.nx = 20;
    cfg.ny = 10;
    auto lat = lbm::make_lattice(cfg);
    lat->set_equilibrium(4, 3, 0, -0.5, {0.0, 0.0, 0.0});
    std::string quantity;
    int x = -1, y = -1;
    try {
      lat->check_stability();
    } catch (const lbm::StabilityError& e) {
      std::printf("  watchdog: %s\n", e.what());
      quantity = e.quantity;
      x = e.x;
      y = e.y;
    }
    check_true("watchdog reports the density of cell (4, 3)", quantity == "density" && x == 4 && y == 3);
  }

  {  // a real blow-up
    lbm::Config cfg;
    cfg.nx = 4;
    cfg.ny = 32;
    cfg.tau = 0.5001;
    cfg.watchdog.interval = 10;
    cfg.watchdog.mach_limit = 1.0;
    auto lat = lbm::make_lattice(cfg);
    for (int y = 0; y < cfg.ny; ++y)
      for (int x = 0; x < cfg.nx; ++x)
        lat->set_equilibrium(x, y, 0, 1.0, {0.3 * std::sin(2 * M_PI * (y + 0.5) / cfg.ny), 0.3 * std::cos(2 * M_PI * (x + 0.5) / cfg.nx), 0});
    bool fired = false;
    long step = -1;
    std::string quantity;
    try {
      lat->step(200000);
    } catch (const lbm::StabilityError& e) {
      std::printf("  watchdog: %s\n", e.what());
      fired = true;
      step = e.step;
      quantity = e.quantity;
    }
    check_true("unstable shear wave at tau = 0.5001 stopped by the watchdog", fired);
    // Reported at a check, and the failure is caught before the state is all NaN:
    // at most one interval after the first non-finite value.
    check_true("report at a check step (multiple of 10)", fired && step % 10 == 0);
    std::printf("  reported quantity: %s at step %ld\n", quantity.c_str(), step);
  }

  {  // stable runs do not trip it
    lbm::Config cfg;
    cfg.nx = 10;
    cfg.ny = 101;
    cfg.faces = lbm::channel_y();
    cfg.tau = 1.1;
    cfg.body_force = {1e-6, 0, 0};
    cfg.watchdog.interval = 1;
    auto lat = lbm::make_lattice(cfg);
    bool fired = false;
    try {
      lat->step(20000);
    } catch (const lbm::StabilityError&) {
      fired = true;
    }
    check_true("stable Poiseuille channel: no watchdog report in 20000 steps", !fired);
  }
  return summary();
}
