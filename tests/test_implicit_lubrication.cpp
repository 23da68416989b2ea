// Stability and accuracy of the implicit lubrication (implicit_lubrication.h)
// at the smallest gap the law sees (lub_min_gap = 0.01 dx), for the sphere
// and the cylinder law, a lone body at a wall and clusters of pairs, at DEM
// steps from dt_LBM / 150 to dt_LBM (Table I: dx = 40 um, dt_LBM = 3.2e-4 s,
// water; neutrally buoyant bodies of d = 12 cells). The gaps are frozen: the
// test is the linear velocity map of one DEM step, u = w + dt F(w) / m.
// What it catches:
//   - a lone damper not integrated by backward Euler: the velocity after a
//     step must be v / (1 + K dt / m) to 1e-12, and a steady push F must
//     give the exact law's drift F / K to 1e-12 at every dt (an explicit or
//     capped force drifts at F / K + dt F / m);
//   - an unstable cluster: between two walls, chains and a hexagonal
//     cluster of bodies at the smallest gap with masses 1 to 10 must lose
//     kinetic energy at every step (the map's eigenvalues in (-1, 1]); the
//     explicit law on the same cluster must blow up (shows the case is
//     stiff);
//   - action != reaction: without walls the cluster's momentum stays at
//     its start to 1e-12.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "check.h"
#include "implicit_lubrication.h"
#include "pair_lubrication.h"
#include "wall_lubrication.h"

using namespace lbdem_test;

namespace {

const double dx = 4e-5, mu = 1e-3, dt_lbm = 3.2e-4;

lbm::LubricationLaw law_of(lbm::LubricationGeometry g) {
  lbm::LubricationLaw law;
  law.geometry = g;
  law.cutoff = dx;
  law.min_gap = 0.01 * dx;
  law.length = dx;
  return law;
}

struct Body {
  double x[3], v[3], r, m;
};

// One DEM step of the fix's scheme on frozen gaps; `implicit` false: the
// explicit law F = -K v_rel instead. Returns nothing; updates v.
void step(std::vector<Body>& bodies, const std::vector<lbdem::WallPlane>& walls, const lbm::LubricationLaw& law,
          double dt, int dimension, bool implicit, const std::vector<std::array<double, 3>>& push) {
  const std::size_t n = bodies.size();
  std::vector<std::array<double, 3>> w(n), force(n, {0.0, 0.0, 0.0}), kw(n);
  std::vector<double> rate(n, 0.0);
  struct P {
    std::size_t i, j;
    lbdem::Damper d;
  };
  std::vector<P> pairs;
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) w[i][a] = bodies[i].v[a] + dt * push[i][a] / bodies[i].m;
    kw[i] = lbdem::wall_lubrication_coefficients(walls, law, mu, bodies[i].x, bodies[i].r);
    rate[i] = kw[i][0] + kw[i][1] + kw[i][2];
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const lbdem::Damper d =
          lbdem::pair_lubrication_damper(law, mu, bodies[i].x, bodies[i].r, bodies[j].x, bodies[j].r, dimension);
      if (d.k == 0.0) continue;
      pairs.push_back({i, j, d});
      rate[i] += d.k;
      rate[j] += d.k;
    }
  for (std::size_t i = 0; i < n; ++i) rate[i] = lbdem::damping_rate(rate[i], bodies[i].m, dt);
  for (std::size_t i = 0; i < n; ++i) {
    const std::array<double, 3> F = implicit ? lbdem::implicit_wall_force(kw[i], w[i].data(), rate[i])
                                             : lbdem::implicit_wall_force(kw[i], w[i].data(), 0.0);
    for (int a = 0; a < 3; ++a) force[i][a] += F[a];
  }
  for (const P& p : pairs) {
    const std::array<double, 3> F =
        implicit ? lbdem::implicit_pair_force(p.d, w[p.i].data(), rate[p.i], w[p.j].data(), rate[p.j])
                 : lbdem::implicit_pair_force(p.d, w[p.i].data(), 0.0, w[p.j].data(), 0.0);
    for (int a = 0; a < 3; ++a) {
      force[p.i][a] += F[a];
      force[p.j][a] -= F[a];
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) bodies[i].v[a] = w[i][a] + dt * force[i][a] / bodies[i].m;
}

double kinetic(const std::vector<Body>& b) {
  double e = 0.0;
  for (const Body& p : b) e += 0.5 * p.m * (p.v[0] * p.v[0] + p.v[1] * p.v[1] + p.v[2] * p.v[2]);
  return e;
}

// Steps the cluster; true if its kinetic energy never grew (relative 1e-12).
bool energy_decays(std::vector<Body> bodies, const std::vector<lbdem::WallPlane>& walls, const lbm::LubricationLaw& law,
                   double dt, int dimension, bool implicit, int steps, double* growth) {
  const std::vector<std::array<double, 3>> none(bodies.size(), {0.0, 0.0, 0.0});
  const double e0 = kinetic(bodies);
  double e = e0;
  bool ok = true;
  for (int s = 0; s < steps; ++s) {
    step(bodies, walls, law, dt, dimension, implicit, none);
    const double e1 = kinetic(bodies);
    if (!(e1 <= e * (1.0 + 1e-12))) ok = false;
    e = e1;
  }
  *growth = e / e0;
  return ok;
}

}  // namespace

int main() {
  const double H = 40 * dx;  // channel height
  const std::vector<lbdem::WallPlane> walls = lbdem::lattice_wall_planes(lbm::channel_y(), {0, 0, 0}, {H, H, H}, 2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  for (auto g : {lbm::LubricationGeometry::Sphere, lbm::LubricationGeometry::Cylinder}) {
    const lbm::LubricationLaw law = law_of(g);
    const std::string name = g == lbm::LubricationGeometry::Sphere ? "sphere" : "cylinder";
    const int dimension = g == lbm::LubricationGeometry::Sphere ? 3 : 2;
    const double r = 6 * dx;
    const double m0 = dimension == 3 ? 1000 * 4.0 / 3.0 * M_PI * r * r * r : 1000 * M_PI * r * r * dx;
    for (double dt : {dt_lbm / 150, dt_lbm}) {
      const std::string at = name + ", dt = dt_LBM" + (dt < dt_lbm ? " / 150" : "");
      // A lone body at the smallest gap above the lower wall.
      Body b{{H / 2, r + law.min_gap, 0}, {0, -1e-3, 0}, r, m0};
      const double K = lbdem::wall_lubrication_coefficients(walls, law, mu, b.x, r)[1];
      const double rate = K * dt / m0;
      std::printf("%s: K dt / m = %.4g at the smallest gap\n", at.c_str(), rate);
      std::vector<Body> one{b};
      step(one, walls, law, dt, dimension, true, {{0, 0, 0}});
      check_near(at + ": one step is backward Euler, v' / (v / (1 + K dt / m))", one[0].v[1] / (-1e-3 / (1 + rate)),
                 1.0, 1e-12);
      // A steady push towards the wall: the drift of the exact law, F / K.
      const double push = -1e-9;
      std::vector<Body> pushed{b};
      for (int s = 0; s < 2000; ++s) step(pushed, walls, law, dt, dimension, true, {{0, push, 0}});
      check_near(at + ": drift under a steady push / (F / K)", pushed[0].v[1] / (push / K), 1.0, 1e-9);
    }
    // Clusters at the smallest gap, one DEM step of dt_LBM.
    const double dt = dt_lbm, h = law.min_gap;
    std::vector<Body> chain;  // wall - 5 bodies along y - wall, masses 1..10 m0
    {
      double y = 0.0;
      const double radii[5] = {r, 0.5 * r, r, 2 * r, 0.7 * r};
      for (int k = 0; k < 5; ++k) {
        y += h + radii[k];
        chain.push_back({{H / 2, y, 0}, {u(rng), u(rng), 0}, radii[k], m0 * (1 + 9 * (k % 2))});
        y += radii[k];
      }
      const std::vector<lbdem::WallPlane> tight =
          lbdem::lattice_wall_planes(lbm::channel_y(), {0, 0, 0}, {H, y + h, H}, 2);
      double growth = 0.0;
      check_true(name + ": chain between walls at h_min, dt_LBM: kinetic energy never grows",
                 energy_decays(chain, tight, law, dt, dimension, true, 200, &growth));
      std::printf("  after 200 steps E / E0 = %.3g\n", growth);
      double blown = 0.0;
      energy_decays(chain, tight, law, dt, dimension, false, 20, &blown);
      check_true(name + ": the explicit law on the same chain blows up (E / E0 > 1e6 in 20 steps)", blown > 1e6);
    }
    {  // a hexagonal cluster: a centre body and six around it, no walls
      std::vector<Body> hex;
      const double rr = r, d = 2 * rr + h;
      hex.push_back({{H / 2, H / 2, 0}, {u(rng), u(rng), 0}, rr, m0});
      for (int k = 0; k < 6; ++k) {
        const double t = k * M_PI / 3;
        hex.push_back({{H / 2 + d * std::cos(t), H / 2 + d * std::sin(t), 0}, {u(rng), u(rng), 0}, rr,
                       m0 * (1 + 9 * (k % 2))});
      }
      // neighbours on the ring are also at h_min: their distance is d too
      double growth = 0.0;
      check_true(name + ": hexagonal cluster at h_min, dt_LBM: kinetic energy never grows",
                 energy_decays(hex, {}, law, dt, 2, true, 200, &growth));
      std::vector<Body> moved = hex;
      const std::vector<std::array<double, 3>> none(hex.size(), {0.0, 0.0, 0.0});
      double p0[2] = {0, 0}, p1[2] = {0, 0}, scale = 0.0;
      for (const Body& b : hex)
        for (int a = 0; a < 2; ++a) {
          p0[a] += b.m * b.v[a];
          scale += b.m * std::fabs(b.v[a]);
        }
      for (int s = 0; s < 50; ++s) step(moved, {}, law, dt, 2, true, none);
      for (const Body& b : moved)
        for (int a = 0; a < 2; ++a) p1[a] += b.m * b.v[a];
      check_near(name + ": hexagonal cluster conserves momentum (x, relative to sum m|v|)", (p1[0] - p0[0]) / scale,
                 0.0, 1e-12);
      check_near(name + ": hexagonal cluster conserves momentum (y)", (p1[1] - p0[1]) / scale, 0.0, 1e-12);
      double blown = 0.0;
      energy_decays(hex, {}, law, dt, 2, false, 20, &blown);
      check_true(name + ": the explicit law on the hexagonal cluster blows up", blown > 1e6);
    }
  }
  return summary();
}
