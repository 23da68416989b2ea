// The partially saturated coupling (psm_collision.h, psm_coupling.h).
//
// 1. The collision of one cell, against what Noble & Torczynski's operator
//    must do by its algebra: with B = 0 it is the fluid collision (to
//    round-off); with B = 1 the cell leaves with the solid's momentum
//    rho u_s; for any B its momentum changes by (1 - B) F + sum_s B_s
//    (rho u_s - j) and its mass not at all (1e-15).
// 2. A lattice whose every cell is listed with B = 0 runs as the plain one
//    (1e-13 after 10 steps, both parities, BGK and TRT, forced).
// 3. Galilean invariance: particles moving with a uniform flow feel no
//    force and leave the flow uniform (1e-13).
// 4. Momentum and mass of fluid plus free particles in a periodic box are
//    conserved to round-off (1e-12 of the particles' momentum), with
//    particles crossing periodic faces and sharing cells in contact:
//    what the solid term gives the fluid is what collect() takes from the
//    particles.
// 5. Bad lists are refused: a wall cell, a cell listed twice.
#include <cmath>

#include "check.h"
#include "free_bodies.h"
#include "lbm/descriptors.h"
#include "lbm/psm_collision.h"
#include "lbm/psm_coupling.h"

using namespace lbdem_test;

namespace {

template <class L>
void one_cell_algebra() {
  constexpr int Q = L::Q;
  const std::string n = L::name;
  lbm::CollisionParams<double> p{1.0 / 0.83, 1.0 / 0.83, {1e-4, -2e-4, L::D == 3 ? 3e-5 : 0.0}};
  double g[Q];
  for (int i = 0; i < Q; ++i) g[i] = 0.01 * std::sin(1.7 * i + 0.3) + 0.002 * L::c[i][0];
  auto moments = [](const double* h, double& m, double j[3]) { lbm::shifted_moments<L, double>(h, m, j); };
  double m0, j0[3];
  moments(g, m0, j0);
  const double rho = 1.0 + m0;
  const std::array<double, 3> us{0.03, -0.02, L::D == 3 ? 0.01 : 0.0};
  for (double b : {0.0, 0.37, 1.0}) {
    lbm::PartialCells cell;
    cell.cell = {0};
    cell.fit_values();
    cell.solid[0] = b;
    for (int a = 0; a < 3; ++a) cell.solid_velocity[a][0] = b * us[a];
    const double uu[6] = {us[0] * us[0], us[1] * us[1], us[2] * us[2], us[0] * us[1], us[0] * us[2], us[1] * us[2]};
    for (int a = 0; a < 6; ++a) cell.solid_velocity2[a][0] = b * uu[a];
    double h[Q], f[Q];
    for (int i = 0; i < Q; ++i) h[i] = f[i] = g[i];
    lbm::PartiallySaturated<L, double, lbm::BGK<L, double, true>>::collide(h, p, cell, 0);
    lbm::BGK<L, double, true>::collide(f, p);
    double m1, j1[3];
    moments(h, m1, j1);
    check_near(n + " B = " + std::to_string(b) + ": mass change", m1 - m0, 0.0, 1e-15);
    double worst = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double expected = (1.0 - b) * p.force[a] + b * (rho * us[a] - j0[a]);
      worst = std::max(worst, std::fabs(j1[a] - j0[a] - expected));
    }
    check_below(n + " B = " + std::to_string(b) + ": momentum change - [(1-B) F + B (rho u_s - j)]", worst, 1e-15);
    check_near(n + " B = " + std::to_string(b) + ": reported rho", cell.rho[0], rho, 1e-15);
    if (b == 0.0) {
      double d = 0.0;
      for (int i = 0; i < Q; ++i) d = std::max(d, std::fabs(h[i] - f[i]));
      check_below(n + " B = 0: |f - fluid collision|", d, 1e-16);
    }
    if (b == 1.0) {
      double d = 0.0;
      for (int a = 0; a < 3; ++a) d = std::max(d, std::fabs(j1[a] - rho * us[a]));
      check_below(n + " B = 1: |j after - rho u_s|", d, 1e-15);
    }
  }
}

std::unique_ptr<lbm::Lattice> lattice(lbm::Stencil s, lbm::Collision coll, std::array<double, 3> force,
                                      lbm::Precision precision = lbm::Precision::Double) {
  lbm::Config cfg;
  cfg.stencil = s;
  cfg.nx = 20;
  cfg.ny = 14;
  cfg.nz = s == lbm::Stencil::D3Q19 ? 9 : 1;
  cfg.faces = lbm::channel_y();
  cfg.tau = 0.9;
  cfg.collision = coll;
  cfg.body_force = force;
  cfg.threads = 1;
  cfg.precision = precision;
  return lbm::make_lattice(cfg);
}

// In single precision the lattice collides a converted copy of the arrays.
void zero_weight_is_plain(lbm::Stencil s, lbm::Collision coll, lbm::Precision precision = lbm::Precision::Double) {
  auto a = lattice(s, coll, {2e-5, 0, 0}, precision), b = lattice(s, coll, {2e-5, 0, 0}, precision);
  const lbm::Config& cfg = a->config();
  for (auto* l : {a.get(), b.get()})
    for (int z = 0; z < cfg.nz; ++z)
      for (int y = 0; y < cfg.ny; ++y)
        for (int x = 0; x < cfg.nx; ++x)
          l->set_equilibrium(x, y, z, 1.0 + 0.01 * std::sin(x + 2 * y), {0.02 * std::cos(y + z), 0.01, 0.0});
  lbm::PartialCells cells;
  for (int z = 0; z < cfg.nz; ++z)
    for (int y = 0; y < cfg.ny; ++y)
      for (int x = (y % 3); x < cfg.nx; x += 2)  // every other cell: intervals and list interleave
        cells.cell.push_back(b->cell_index(x, y, z));
  cells.fit_values();
  b->set_partial_cells(&cells);
  a->step(10);
  b->step(10);
  double d = 0.0, f1[19], f2[19];
  for (int z = 0; z < cfg.nz; ++z)
    for (int y = 0; y < cfg.ny; ++y)
      for (int x = 0; x < cfg.nx; ++x) {
        a->read_cell(x, y, z, f1);
        b->read_cell(x, y, z, f2);
        for (int i = 0; i < a->q(); ++i) d = std::max(d, std::fabs(f1[i] - f2[i]));
      }
  const bool single = precision == lbm::Precision::Single;
  check_below(std::string(lbm::to_string(s)) + " " + lbm::to_string(coll) + (single ? ", single" : "") +
                  ": B = 0 cells against the plain kernel",
              d, single ? 1e-6 : 1e-13);
  check_near("fluid cells counted with the listed ones", double(b->fluid_cells()), double(a->fluid_cells()), 0.0);
}

void galilean(lbm::Stencil s) {
  lbm::Config cfg;
  cfg.stencil = s;
  const bool three_d = s == lbm::Stencil::D3Q19;
  cfg.nx = 30;
  cfg.ny = 24;
  cfg.nz = three_d ? 20 : 1;
  cfg.tau = 0.7;
  auto lat = lbm::make_lattice(cfg);
  const std::array<double, 3> u0{0.05, -0.03, three_d ? 0.02 : 0.0};
  lat->initialise_equilibrium(1.0, u0);
  lbm::PartiallySaturatedCoupling coupling(*lat);
  std::vector<lbm::Particle> ps(2);
  ps[0].x = {9.3, 8.71, three_d ? 7.2 : 0.0};
  ps[1].x = {18.1, 15.4, three_d ? 11.9 : 0.0};
  for (auto& p : ps) {
    p.radius = 4.2;
    p.v = u0;
  }
  ps[1].tag = 1;
  double worst_force = 0.0;
  for (int step = 0; step < 60; ++step) {
    coupling.map(lbm::periodic_images(ps, *lat));
    lat->step(1);
    for (const lbm::HydroLoad& l : coupling.collect())
      for (int a = 0; a < 3; ++a) worst_force = std::max({worst_force, std::fabs(l.force[a]), std::fabs(l.torque[a])});
    for (auto& p : ps)
      for (int a = 0; a < 3; ++a) p.x[a] = std::fmod(p.x[a] + u0[a] + 100.0, a == 0 ? 30.0 : a == 1 ? 24.0 : 20.0);
  }
  const lbm::Fields f = lat->fields();
  double worst_u = 0.0;
  for (std::size_t k = 0; k < f.ux.size(); ++k)
    worst_u = std::max({worst_u, std::fabs(f.ux[k] - u0[0]), std::fabs(f.uy[k] - u0[1]), std::fabs(f.uz[k] - u0[2])});
  const std::string n = lbm::to_string(s);
  check_true(n + ": the particles overlapped partial cells", coupling.stats().partial_cells > coupling.stats().full_cells);
  check_below(n + ": |force|, |torque| on particles moving with the flow", worst_force, 1e-13);
  check_below(n + ": |u - u0| of the flow around them", worst_u, 1e-13);
}

void conservation(lbm::Stencil s) {
  lbm::Config cfg;
  cfg.stencil = s;
  const bool three_d = s == lbm::Stencil::D3Q19;
  cfg.nx = 40;
  cfg.ny = 32;
  cfg.nz = three_d ? 20 : 1;
  cfg.tau = 0.8;
  auto lat = lbm::make_lattice(cfg);
  lbm::PartiallySaturatedCoupling coupling(*lat);
  // The first two start 0.3 cells apart, closing: they share cells.
  const double pos[3][3] = {{10.2, 12.7, 8.1}, {20.6, 12.9, 8.4}, {35.0, 28.6, 16.4}};
  const double vel[3][3] = {{0.02, 0.011, 0.004}, {-0.013, 0.017, -0.008}, {0.009, -0.021, 0.012}};
  const double spin[3][3] = {{0.001, 0.0, 0.002}, {0.001, 0.0, 0.004}, {0.001, 0.0, 0.006}};
  std::vector<Body> bodies = three_bodies(three_d, 5.1, 1.3, pos, vel, spin);
  const std::array<double, 3> p0 = total_momentum(*lat, bodies);
  const double mass0 = lat->total_mass();
  const double scale = momentum_scale(bodies);
  long images_seen = 0;
  for (int step = 0; step < 300; ++step) {
    const std::vector<lbm::Particle> images = lbm::periodic_images(particles_of(bodies), *lat);
    coupling.map(images);
    images_seen = std::max(images_seen, long(images.size()));
    lat->step(1);
    advance(bodies, lbm::sum_loads_by_tag(images, coupling.collect()), cfg);
  }
  const std::array<double, 3> p1 = total_momentum(*lat, bodies);
  double d = 0.0;
  for (int a = 0; a < 3; ++a) d = std::max(d, std::fabs(p1[a] - p0[a]));
  const std::string n = lbm::to_string(s);
  check_true(n + ": images crossed a periodic face", images_seen > 3);
  check_below(n + ": relative drift of fluid + particle momentum", d / scale, 1e-12);
  check_below(n + ": relative drift of the fluid's mass", std::fabs(lat->total_mass() / mass0 - 1.0), 1e-13);
}

void bad_lists() {
  auto lat = lattice(lbm::Stencil::D2Q9, lbm::Collision::BGK, {0, 0, 0});
  auto refused = [&](const std::string& what, std::vector<std::int64_t> list, bool short_array) {
    lbm::PartialCells cells;
    cells.cell = std::move(list);
    cells.fit_values();
    if (short_array) cells.momentum[1].pop_back();
    throws_naming(what, [&] { lat->set_partial_cells(&cells); }, {"lbm::Lattice::set_partial_cells"});
  };
  refused("a wall cell is refused", {lat->cell_index(3, -1, 0)}, false);  // the wall's ghost row
  refused("a cell listed twice is refused", {lat->cell_index(3, 4, 0), lat->cell_index(3, 4, 0)}, false);
  refused("arrays of another length than the cell list are refused",
          {lat->cell_index(3, 4, 0), lat->cell_index(4, 4, 0)}, true);
}

}  // namespace

int main() {
  one_cell_algebra<lbm::D2Q9>();
  one_cell_algebra<lbm::D3Q19>();
  for (auto s : {lbm::Stencil::D2Q9, lbm::Stencil::D3Q19}) {
    for (auto c : {lbm::Collision::BGK, lbm::Collision::TRT}) zero_weight_is_plain(s, c);
    zero_weight_is_plain(s, lbm::Collision::BGK, lbm::Precision::Single);
    galilean(s);
    conservation(s);
  }
  bad_lists();
  return summary();
}
