// Three free bodies in a periodic box, for the momentum balances of both
// couplings (test_particle_momentum_conservation, test_psm_coupling): their
// start, the total momentum of fluid plus bodies, and one LBM step's update
// of each body from its load (velocity, spin, position wrapped into the box).
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "lbm/particles.h"

namespace lbdem_test {

struct Body {
  lbm::Particle p;
  double mass, inertia;
};

// Radius r, density rho_p, at pos[k] with velocity vel[k] (z ignored in
// 2D) and spin omega[k].
inline std::vector<Body> three_bodies(bool three_d, double r, double rho_p, const double pos[3][3],
                                      const double vel[3][3], const double omega[3][3]) {
  std::vector<Body> bodies;
  for (int k = 0; k < 3; ++k) {
    Body b;
    b.p.tag = k + 1;
    b.p.radius = r;
    b.p.x = {pos[k][0], pos[k][1], three_d ? pos[k][2] : 0.0};
    b.p.v = {vel[k][0], vel[k][1], three_d ? vel[k][2] : 0.0};
    b.p.omega = {three_d ? omega[k][0] : 0.0, three_d ? omega[k][1] : 0.0, omega[k][2]};
    b.mass = three_d ? rho_p * 4.0 / 3.0 * M_PI * r * r * r : rho_p * M_PI * r * r;
    b.inertia = three_d ? 0.4 * b.mass * r * r : 0.5 * b.mass * r * r;
    bodies.push_back(b);
  }
  return bodies;
}

inline std::array<double, 3> total_momentum(const lbm::Lattice& lattice, const std::vector<Body>& bodies) {
  std::array<double, 3> p = lattice.total_momentum();
  for (const Body& b : bodies)
    for (int a = 0; a < 3; ++a) p[a] += b.mass * b.p.v[a];
  return p;
}

// Sum of |m v| over the bodies and axes: the scale of a momentum drift.
inline double momentum_scale(const std::vector<Body>& bodies) {
  double s = 0.0;
  for (const Body& b : bodies)
    for (int a = 0; a < 3; ++a) s += std::fabs(b.mass * b.p.v[a]);
  return s;
}

inline std::vector<lbm::Particle> particles_of(const std::vector<Body>& bodies) {
  std::vector<lbm::Particle> list;
  for (const Body& b : bodies) list.push_back(b.p);
  return list;
}

// loads[k] (one per body, images summed) kicks body k; then it moves one
// LBM step and is wrapped into the periodic box.
inline void advance(std::vector<Body>& bodies, const std::vector<lbm::HydroLoad>& loads, const lbm::Config& cfg) {
  const bool three_d = cfg.stencil == lbm::Stencil::D3Q19;
  const int n[3] = {cfg.nx, cfg.ny, cfg.nz};
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    Body& b = bodies[k];
    for (int a = 0; a < 3; ++a) {
      b.p.v[a] += loads[k].force[a] / b.mass;
      b.p.omega[a] += loads[k].torque[a] / b.inertia;
    }
    for (int a = 0; a < (three_d ? 3 : 2); ++a) b.p.x[a] = std::fmod(b.p.x[a] + b.p.v[a] + n[a], double(n[a]));
  }
}

}  // namespace lbdem_test
