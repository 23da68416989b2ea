// Equilibrium moments (Eq. 3): for random (rho, u) the equilibrium of each
// lattice reproduces rho, rho u and the second moment
// sum_i f_i c_i c_i = rho cs^2 I + rho u u exactly, to round-off.
#include <random>

#include "check.h"
#include "lbm/equilibrium.h"

using namespace lbdem_test;

template <class L>
void check_lattice() {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> drho(0.8, 1.2), du(-0.1, 0.1);
  double worst0 = 0, worst1 = 0, worst2 = 0;
  for (int sample = 0; sample < 1000; ++sample) {
    const double rho = drho(rng);
    double u[3] = {du(rng), du(rng), L::D == 3 ? du(rng) : 0.0};
    double m0 = 0, m1[3] = {0, 0, 0}, m2[3][3] = {{0}};
    for (int i = 0; i < L::Q; ++i) {
      const double f = lbm::equilibrium<L>(i, rho, u);
      m0 += f;
      for (int a = 0; a < 3; ++a) {
        m1[a] += f * L::c[i][a];
        for (int b = 0; b < 3; ++b) m2[a][b] += f * L::c[i][a] * L::c[i][b];
      }
    }
    worst0 = std::max(worst0, std::fabs(m0 - rho));
    for (int a = 0; a < L::D; ++a) {
      worst1 = std::max(worst1, std::fabs(m1[a] - rho * u[a]));
      for (int b = 0; b < L::D; ++b) {
        const double expect = rho * u[a] * u[b] + (a == b ? rho * lbm::cs2 : 0.0);
        worst2 = std::max(worst2, std::fabs(m2[a][b] - expect));
      }
    }
  }
  const std::string n = L::name;
  check_below(n + " max |sum f_eq - rho|", worst0, 1e-14);
  check_below(n + " max |sum f_eq c - rho u|", worst1, 1e-14);
  check_below(n + " max |sum f_eq c c - (rho cs2 I + rho u u)|", worst2, 1e-14);
}

int main() {
  check_lattice<lbm::D2Q9>();
  check_lattice<lbm::D3Q19>();
  return summary();
}
