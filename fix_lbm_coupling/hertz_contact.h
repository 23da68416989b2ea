// Duration of a Hertz contact between two equal elastic spheres (Hertz 1882;
// e.g. Johnson, Contact Mechanics, 1985, Sec. 11.4):
//   t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5),
// with m* = m/2, R* = r/2, E* = E / (2 (1 - nu^2)) and the impact velocity v.
// The reference paper's Eq. 23 is this scaling, t_c ~ R (rho_p^2 / (E^2 v))^0.2.
// In 2D the disk keeps the 3D Hertz law (as LIGGGHTS and the paper do) with
// the disk's own mass.
#pragma once

#include <cmath>

namespace lbdem {

struct HertzMaterial {
  double youngs_modulus;  // [Pa]
  double poisson;
};

inline double hertz_contact_time(double mass, double radius, double youngs_modulus, double poisson,
                                 double velocity) {
  const double m_eff = 0.5 * mass, r_eff = 0.5 * radius;
  const double e_eff = youngs_modulus / (2.0 * (1.0 - poisson * poisson));
  return 2.868 * std::pow(m_eff * m_eff / (r_eff * e_eff * e_eff * velocity), 0.2);
}

}  // namespace lbdem
