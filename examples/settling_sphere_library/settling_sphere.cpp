// A sphere settling under gravity in a periodic box, with the lattice
// library alone (no LIGGGHTS): the particle is integrated here with an
// explicit Euler step per LBM step. Appendix A2 of the reference paper:
// tau = 0.65, rho_p / rho_f = 3, box 100^3, r = 5, 8, 10, g such that the
// Stokes velocity (A3) of r = 5 is 3.488e-4.
//
// The particle carries its weight minus buoyancy, (rho_p - rho_f) V g; the
// fluid carries the opposite force spread over its cells, so the box's total
// momentum stays zero (the zero-volume-flux frame in which the periodic-array
// drag of Hasimoto 1959 / Sangani & Acrivos 1982 applies).
//
// usage: settling_sphere [--box N] [--radius r] [--steps n] [--csv path]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "lbm/particles.h"

int main(int argc, char** argv) {
  int box = 100;
  double radius = 5.0;
  long steps = 6000;
  std::string csv_path;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--box")) box = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--radius")) radius = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--steps")) steps = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--csv")) csv_path = argv[i + 1];
  }
  const double tau = 0.65, nu = lbm::viscosity_of_tau(tau), rho_p = 3.0, g = 1.5696e-6;
  lbm::Config cfg;
  cfg.stencil = lbm::Stencil::D3Q19;
  cfg.nx = cfg.ny = cfg.nz = box;
  cfg.tau = tau;
  auto lat = lbm::make_lattice(cfg);
  lbm::ParticleCoupling coupling(*lat);

  const double volume = 4.0 / 3.0 * M_PI * radius * radius * radius;
  const double mass = rho_p * volume, net_weight = (rho_p - 1.0) * volume * g;
  lbm::Particle p;
  p.tag = 1;
  p.radius = radius;
  p.x = {box / 2.0 + 0.1, box / 2.0 + 0.2, box / 2.0 + 0.3};
  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    csv << "step,velocity,hydro_force_over_net_weight\n";
  }
  double u_stokes = (rho_p - 1.0) * g * 4.0 * radius * radius / (18.0 * nu);
  double v_last = 0.0;
  for (long s = 0; s < steps; ++s) {
    const std::vector<lbm::Particle> images = lbm::periodic_images({p}, *lat);
    coupling.map(images);
    // counter-force on the fluid cells that are fluid now
    lat->set_body_force({0.0, 0.0, net_weight / double(lat->fluid_cells())});
    lat->step(1);
    const lbm::HydroLoad load = lbm::sum_loads_by_tag(images, coupling.collect())[0];
    for (int a = 0; a < 3; ++a) p.v[a] += load.force[a] / mass;
    p.v[2] -= net_weight / mass;
    for (int a = 0; a < 3; ++a) p.x[a] = std::fmod(p.x[a] + p.v[a] + box, double(box));
    v_last = -p.v[2];
    if (csv.is_open() && s % 20 == 0)
      csv << s << ',' << v_last << ',' << load.force[2] / net_weight << '\n';
  }
  const double chi = std::cbrt(volume / double(box) / box / box);
  const double k_inv = 1.0 - 1.7601 * chi + chi * chi * chi - 1.5593 * std::pow(chi, 6) +
                       3.9799 * std::pow(chi, 8) - 3.0734 * std::pow(chi, 10);
  std::printf("box %d r %.2f steps %ld: U = %.5e, Stokes %.5e, Stokes*periodic(%.4f) %.5e, ratio %.4f, Re_p %.3f\n",
              box, radius, steps, v_last, u_stokes, k_inv, u_stokes * k_inv, v_last / (u_stokes * k_inv),
              v_last * 2 * radius / nu);
  return 0;
}
