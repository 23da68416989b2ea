// Lubrication integrated implicitly, so that it is stable at any DEM step,
// one step of dt_LBM included (ARCHITECTURE.md, "Sub-cycling").
//
// Each lubrication term is a linear damper in the normal gap velocity,
// F = -K (v_rel . n) n, with K from lbm::lubrication_coefficient (wall or
// pair). K grows like 1/h (sphere) or h^-3/2 (disk), so at small gaps the
// damping rate K dt / m of one DEM step exceeds 2 and an explicit force
// -K v reverses and amplifies the approach: a 2D disk of d = 12 cells at
// h = 0.01 dx from a wall has K dt_LBM / m of about 200.
//
// The engine integrates with velocity Verlet: between two force
// evaluations the velocity moves by dt F / m. Backward Euler for one damper
// takes the force from the velocity at the end of that kick,
//   F = -K u,   u = w + dt F / m,   w = v + dt F_other / m,
// so F = -K w / (1 + K dt / m): the approach decays instead of reversing,
// and under a steady push F_other the particle drifts at F_other / K, the
// terminal speed of the exact law, at any dt. w, the end-of-kick velocity
// without lubrication, carries the other forces of the step (contacts,
// fluid, drive, weight) into it.
//
// Several dampers on one body (two walls, neighbours in a dense
// suspension) are coupled. Solving their linear system exactly would need
// the whole cluster on one rank; instead each damper is scaled by the total
// damping of both its bodies, with S_i the sum of the K of every damper on
// body i and r_i = dt S_i / m_i its damping rate:
//   K_eff = K / (1 + r_i + r_j)      (r_j = 0 for a wall),
//   F_i = -K_eff ((w_i - w_j) . n) n = -F_j.
// For a lone damper this is the backward-Euler force above, exactly. For
// many, the velocity map w -> u = w + dt M^-1 F is I - dt M^-1 L_eff with
// L_eff a weighted graph Laplacian (plus the walls' diagonal); by
// Gershgorin each row of dt M^-1 L_eff sums to at most
// 2 r_i / (1 + r_i) < 2, so its eigenvalues lie in [0, 2) and no mode grows,
// whatever the number of dampers, their stiffness or dt. Action equals
// reaction pair by pair, so momentum is conserved, and every rank computes
// the same pair force from the owners' (w, r) (forward communication).
// Pure C++ (SI units), so it is tested without a particle engine.
#pragma once

#include <array>

namespace lbdem {

// One damper between bodies i and j: coefficient K [kg/s] and the unit
// normal n from j to i (from the wall into the fluid for a wall).
struct Damper {
  double k = 0.0;
  std::array<double, 3> n{0.0, 0.0, 0.0};
};

// Damping rate r = dt S / m of a body whose dampers sum to S.
inline double damping_rate(double sum_k, double mass, double dt) {
  return mass > 0.0 ? dt * sum_k / mass : 0.0;
}

// F_i of a pair damper from the bodies' end-of-kick velocities w and rates r.
inline std::array<double, 3> implicit_pair_force(const Damper& d, const double w_i[3], double r_i,
                                                 const double w_j[3], double r_j) {
  const double k = d.k / (1.0 + r_i + r_j);
  double vn = 0.0;
  for (int a = 0; a < 3; ++a) vn += (w_i[a] - w_j[a]) * d.n[a];
  return {-k * vn * d.n[0], -k * vn * d.n[1], -k * vn * d.n[2]};
}

// F of the walls on a body: per axis the summed coefficient of the walls
// across it (walls are box faces, so their normals are the axes).
inline std::array<double, 3> implicit_wall_force(const std::array<double, 3>& k_axis, const double w[3],
                                                 double r) {
  return {-k_axis[0] * w[0] / (1.0 + r), -k_axis[1] * w[1] / (1.0 + r), -k_axis[2] * w[2] / (1.0 + r)};
}

}  // namespace lbdem
