// Mass and momentum conservation in a fully periodic box over 1000 steps, to
// round-off, from a random non-equilibrium initial state (both lattices,
// both collision operators). No body force: the total momentum sum f_i c_i
// must stay constant.
#include <random>
#include <vector>

#include "check.h"
#include "lbm/lattice.h"

using namespace lbdem_test;

void run(lbm::Stencil stencil, lbm::Collision collision) {
  lbm::Config cfg;
  cfg.stencil = stencil;
  cfg.nx = 24;
  cfg.ny = 20;
  cfg.nz = stencil == lbm::Stencil::D3Q19 ? 16 : 1;
  cfg.tau = 0.8;
  cfg.collision = collision;
  auto lat = lbm::make_lattice(cfg);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-0.02, 0.02), vel(-0.05, 0.05);
  std::vector<double> f(lat->q());
  for (int z = 0; z < cfg.nz; ++z)
    for (int y = 0; y < cfg.ny; ++y)
      for (int x = 0; x < cfg.nx; ++x) {
        lat->set_equilibrium(x, y, z, 1.0 + noise(rng), {vel(rng), vel(rng), cfg.nz > 1 ? vel(rng) : 0.0});
        lat->read_cell(x, y, z, f.data());
        for (double& fi : f) fi *= 1.0 + noise(rng);  // off equilibrium
        lat->write_cell(x, y, z, f.data());
      }
  auto kinetic = [&] {
    const lbm::Fields fl = lat->fields();
    double e = 0;
    for (std::size_t k = 0; k < fl.rho.size(); ++k)
      e += fl.rho[k] * (fl.ux[k] * fl.ux[k] + fl.uy[k] * fl.uy[k] + fl.uz[k] * fl.uz[k]);
    return e;
  };
  const double e0 = kinetic();
  const double m0 = lat->total_mass();
  const auto p0 = lat->total_momentum();
  lat->step(1000);
  const double m1 = lat->total_mass();
  const auto p1 = lat->total_momentum();
  const std::string n = std::string(lbm::to_string(stencil)) + " " + lbm::to_string(collision);
  const double cells = double(cfg.nx) * cfg.ny * cfg.nz;
  check_below(n + " relative mass change", std::fabs(m1 - m0) / m0, 1e-13);
  for (int a = 0; a < (cfg.nz > 1 ? 3 : 2); ++a)
    check_below(n + " momentum change per cell, component " + std::to_string(a),
                std::fabs(p1[a] - p0[a]) / cells, 1e-15);
  // The random flow really evolved: viscosity dissipated most of its energy.
  check_below(n + " kinetic energy after / before", kinetic() / e0, 0.5);
}

int main() {
  for (auto s : {lbm::Stencil::D2Q9, lbm::Stencil::D3Q19})
    for (auto c : {lbm::Collision::BGK, lbm::Collision::TRT}) run(s, c);
  return summary();
}
