#include "unit_converter.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "lbm/lattice.h"

namespace lbdem {

namespace {

void require_positive(const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream m;
    m << "lbdem::UnitConverter: " << name << " = " << value << " must be finite and > 0";
    throw std::invalid_argument(m.str());
  }
}

}  // namespace

// Liu & Wu Eq. 5 solved for dt or tau (see unit_converter.h).
double tau_from_dt(double dx, double nu, double dt) { return lbm::tau_of_viscosity(nu * dt / (dx * dx)); }
double dt_from_tau(double dx, double nu, double tau) { return lbm::viscosity_of_tau(tau) * dx * dx / nu; }
double nu_lattice_from_tau(double tau) { return lbm::viscosity_of_tau(tau); }

UnitConverter UnitConverter::from_tau(double dx, double rho_f, double nu, double tau) {
  require_positive("dx", dx);
  require_positive("rho_f", rho_f);
  require_positive("nu", nu);
  if (!(tau > 0.5) || !std::isfinite(tau)) {
    std::ostringstream m;
    m << "lbdem::UnitConverter: tau = " << tau << " must be finite and > 1/2";
    throw std::invalid_argument(m.str());
  }
  return UnitConverter(dx, rho_f, nu, dt_from_tau(dx, nu, tau), tau);
}

UnitConverter UnitConverter::from_dt(double dx, double rho_f, double nu, double dt) {
  require_positive("dx", dx);
  require_positive("rho_f", rho_f);
  require_positive("nu", nu);
  require_positive("dt", dt);
  // tau - 1/2 = 3 nu dt / dx^2 vanishes in double precision for a tiny dt.
  const double tau = tau_from_dt(dx, nu, dt);
  if (!(tau > 0.5)) {
    std::ostringstream m;
    m << "dt = " << dt << " s gives tau = 1/2 + " << 3.0 * nu * dt / (dx * dx)
      << ", which is 1/2 in double precision (no viscosity left): use a longer dt";
    throw std::invalid_argument(m.str());
  }
  return UnitConverter(dx, rho_f, nu, dt, tau);
}

}  // namespace lbdem
