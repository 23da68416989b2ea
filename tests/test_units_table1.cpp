// units_table1: lbdem::UnitConverter reproduces the lattice column of Table I
// (Liu & Wu) from its SI column. Reference: Table I; tolerance 1e-12 relative
// for exact conversions, and a stated rounding tolerance where the table
// rounds.
//
// What Table I is consistent with. Four SI/lattice length pairs fix the
// lattice spacing, and they agree:
//   L_x 0.02 m -> 500, D 0.004 m -> 100, d 2.4e-4 m -> 6, d 4.8e-4 m -> 12
//   all give dx = 4e-5 m (40 um).
// With dx = 4e-5 m, nu = 1e-6 m^2/s, tau = 1.1 (nu_lattice = (tau - 1/2)/3 = 0.2),
// Liu & Wu Eq. 5 gives dt = (tau - 1/2) dx^2 / (3 nu) = 0.6 * 1.6e-9 / 3e-6
// = 3.2e-4 s: exactly the table's dt_LBM. (A spacing of dx = 8e-6 m would give
// dt = 1.28e-5 s and L_x = 2500 cells; no entry of Table I corresponds to
// it.) With these dx and dt every fluid entry follows:
//   G 0.75 Pa/m -> G dt^2 / (rho dx) = 0.75 * 1.024e-7 / 0.04 = 1.92e-6   exact
//   G 18.8 Pa/m -> 4.8128e-5; the table's 4.8e-5 is 18.75 Pa/m exactly,
//                  so 18.8 is 18.75 rounded (0.27 % off)
//   Re_0 = U_mean D / nu with U_mean = G D^2 / (12 rho nu):
//     SI 0.75 Pa/m:   U_mean = 1e-3 m/s,  Re_0 = 4                       exact
//     lattice 1.92e-6: U_mean = 8e-3,     Re_0 = 4                       exact
//     lattice 4.8e-5:  U_mean = 0.2,      Re_0 = 100  (18.8 Pa/m: 100.27)
//   rho_f 1000 -> 1, rho_p 1000 -> 1, lambda 150 (dt_DEM = 2.1333e-6 s).
// Not consistent: Young's modulus E = 2.5e8 Pa -> 640. A pressure converts by
// the lattice pressure unit rho dx^2 / dt^2 = 15.625 Pa, so E_lattice =
// 1.6e7. The table's 640 is E dt^2 / (rho dx), the conversion of a force
// density (N/m^3), a factor 1/dx = 25000 too small; it is not the DEM step
// either (with dt_DEM = dt/150 the pressure unit is 3.5e5 Pa and E = 711).
// Worth knowing: at Re_0 = 100 the particle-free channel reaches
// U_max = 1.5 * 0.2 = 0.3 lattice, Mach 0.3 * sqrt(3) = 0.52.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "channel_flow_estimate.h"
#include "unit_converter.h"

namespace {

int failures = 0;

void check_close(const std::string& what, double got, double expected, double rel_tol) {
  const double err = std::abs(got - expected) / std::max(std::abs(expected), 1e-300);
  const bool ok = err <= rel_tol;
  if (!ok) ++failures;
  std::printf("%-4s %-62s got %-14.8g expected %-14.8g rel.err %.2e (tol %.0e)\n", ok ? "ok" : "FAIL",
              what.c_str(), got, expected, err, rel_tol);
}

constexpr double exact = 1e-12;

// Table I, "Actual" column.
constexpr double Lx = 0.02, D = 0.004, d_small = 2.4e-4, d_large = 4.8e-4;
constexpr double rho_f = 1000.0, nu = 1.0e-6, tau = 1.1, dt_table = 3.2e-4;
constexpr double lambda = 150.0, rho_p = 1000.0, E = 2.5e8;
constexpr double G_low = 0.75, G_high = 18.8;

}  // namespace

int main() {
  using lbdem::UnitConverter;

  // Table I's own consistency (numbers against numbers, not code: printed,
  // not counted): every length pair gives dx = 4e-5 m; the converter's
  // length conversions are checked below.
  const double dx = Lx / 500.0;
  std::printf("-- Table I: dx = L_x / 500 = %.6g, D / 100 = %.6g, d / 6 = %.6g, d / 12 = %.6g m\n", dx, D / 100.0,
              d_small / 6.0, d_large / 12.0);

  const UnitConverter u = UnitConverter::from_tau(dx, rho_f, nu, tau);
  std::printf("-- viscosity and time step (Liu & Wu Eq. 5)\n");
  check_close("nu_lattice from tau 1.1", u.nu_lattice(), 0.2, exact);
  check_close("nu_lattice = nu dt / dx^2", u.kinematic_viscosity_to_lattice(nu), 0.2, exact);
  check_close("dt_LBM = (tau - 1/2) dx^2 / (3 nu) [s]", u.dt(), dt_table, exact);
  check_close("tau from dt_LBM 3.2e-4 s", UnitConverter::from_dt(dx, rho_f, nu, dt_table).tau(), tau, exact);
  check_close("dt_LBM -> 1 lattice time step", u.time_to_lattice(dt_table), 1.0, exact);
  check_close("t = 1e6 LBM steps [s]", u.time_to_si(1.0e6), 320.0, exact);
  check_close("dt_DEM = dt_LBM / lambda [s]", u.dt() / lambda, 3.2e-4 / 150.0, exact);
  // The spacing 8e-6 m matches no entry: it would need 2500 cells along L_x.
  check_close("(dx = 8e-6 m would give dt = 1.28e-5 s, not Table I's)", lbdem::dt_from_tau(8e-6, nu, tau),
              1.28e-5, exact);
  check_close("(dx = 8e-6 m puts L_x on 2500 cells, not Table I's 500)",
              UnitConverter::from_tau(8e-6, rho_f, nu, tau).length_to_lattice(Lx), 2500.0, exact);

  std::printf("-- lengths and densities\n");
  check_close("L_x -> 500", u.length_to_lattice(Lx), 500.0, exact);
  check_close("D -> 100", u.length_to_lattice(D), 100.0, exact);
  check_close("d 2.4e-4 m -> 6", u.length_to_lattice(d_small), 6.0, exact);
  check_close("d 4.8e-4 m -> 12", u.length_to_lattice(d_large), 12.0, exact);
  check_close("rho_f -> 1", u.density_to_lattice(rho_f), 1.0, exact);
  check_close("rho_p -> 1", u.density_to_lattice(rho_p), 1.0, exact);

  std::printf("-- pressure gradient (body force density G dt^2 / (rho dx))\n");
  check_close("G 0.75 Pa/m -> 1.92e-6", u.force_density_to_lattice(G_low), 1.92e-6, exact);
  check_close("G 18.75 Pa/m -> 4.8e-5", u.force_density_to_lattice(18.75), 4.8e-5, exact);
  // 18.8 is 18.75 rounded to three digits: 0.27 % from the table's 4.8e-5.
  check_close("G 18.8 Pa/m -> 4.8e-5 (Table I rounds 18.75 to 18.8)", u.force_density_to_lattice(G_high),
              4.8e-5, 3e-3);
  check_close("lattice 1.92e-6 -> 0.75 Pa/m", u.force_density_to_si(1.92e-6), G_low, exact);

  std::printf("-- channel Reynolds number Re_0 = U_mean D / nu, U_mean = G D^2 / (12 rho nu)\n");
  const lbdem::PlanarPoiseuille si_low = lbdem::planar_poiseuille(G_low, D, rho_f, nu);
  const lbdem::PlanarPoiseuille lat_low = lbdem::planar_poiseuille(1.92e-6, 100.0, 1.0, 0.2);
  const lbdem::PlanarPoiseuille lat_high = lbdem::planar_poiseuille(4.8e-5, 100.0, 1.0, 0.2);
  check_close("U_mean at 0.75 Pa/m [m/s]", si_low.u_mean, 1.0e-3, exact);
  check_close("U_mean, lattice, at 1.92e-6", lat_low.u_mean, 8.0e-3, exact);
  check_close("U_mean: SI -> lattice", u.velocity_to_lattice(si_low.u_mean), lat_low.u_mean, exact);
  check_close("Re_0 from SI (0.75 Pa/m, D 0.004 m)", si_low.reynolds, 4.0, exact);
  check_close("Re_0 from lattice (1.92e-6, D 100, nu 0.2)", lat_low.reynolds, 4.0, exact);
  check_close("Re_0 from lattice (4.8e-5, D 100, nu 0.2)", lat_high.reynolds, 100.0, exact);
  check_close("Re_0 from SI (18.8 Pa/m; Table I rounds)", lbdem::planar_poiseuille(G_high, D, rho_f, nu).reynolds,
              100.0, 3e-3);
  check_close("U_max at Re_0 = 100, lattice", lat_high.u_max, 0.3, exact);
  check_close("Mach at Re_0 = 100 (U_max / c_s)", lbdem::lattice_mach(lat_high.u_max), 0.3 * std::sqrt(3.0), exact);

  std::printf("-- Young's modulus: Table I's 640 is not a pressure conversion\n");
  check_close("lattice pressure unit rho dx^2 / dt^2 [Pa]", u.pressure_unit(), 15.625, exact);
  check_close("E 2.5e8 Pa as a pressure -> 1.6e7 (Table I says 640)", u.pressure_to_lattice(E), 1.6e7, exact);
  check_close("640 = E dt^2 / (rho dx), a force-density conversion", u.force_density_to_lattice(E), 640.0, exact);
  check_close("E with the DEM step dt/150 as time unit -> 711, not 640",
              UnitConverter::from_dt(dx, rho_f, nu, dt_table / lambda).pressure_to_lattice(E), 711.1111111111, 1e-10);

  std::printf("-- every conversion: round trip and dimensions\n");
  const double x = 0.123;
  check_close("length", u.length_to_si(u.length_to_lattice(x)), x, exact);
  check_close("time", u.time_to_si(u.time_to_lattice(x)), x, exact);
  check_close("velocity", u.velocity_to_si(u.velocity_to_lattice(x)), x, exact);
  check_close("acceleration", u.acceleration_to_si(u.acceleration_to_lattice(x)), x, exact);
  check_close("density", u.density_to_si(u.density_to_lattice(x)), x, exact);
  check_close("mass", u.mass_to_si(u.mass_to_lattice(x)), x, exact);
  check_close("force", u.force_to_si(u.force_to_lattice(x)), x, exact);
  check_close("torque", u.torque_to_si(u.torque_to_lattice(x)), x, exact);
  check_close("force density", u.force_density_to_si(u.force_density_to_lattice(x)), x, exact);
  check_close("pressure", u.pressure_to_si(u.pressure_to_lattice(x)), x, exact);
  check_close("kinematic viscosity", u.kinematic_viscosity_to_si(u.kinematic_viscosity_to_lattice(x)), x, exact);
  check_close("dynamic viscosity", u.dynamic_viscosity_to_si(u.dynamic_viscosity_to_lattice(x)), x, exact);
  const double dt = u.dt();
  check_close("force unit = mass unit * dx / dt^2", u.force_unit(), u.mass_unit() * dx / (dt * dt), exact);
  check_close("torque: 1 lattice = force unit * dx", u.torque_to_si(1.0), u.force_unit() * dx, exact);
  check_close("force density unit = force unit / dx^3", u.force_density_unit(), u.force_unit() / (dx * dx * dx), exact);
  check_close("pressure unit = force unit / dx^2", u.pressure_unit(), u.force_unit() / (dx * dx), exact);
  check_close("dynamic viscosity: mu = rho nu", u.dynamic_viscosity_to_lattice(rho_f * nu), 0.2, exact);

  std::printf("%s: %d failure(s)\n", failures ? "FAILED" : "PASSED", failures);
  return failures ? 1 : 0;
}
