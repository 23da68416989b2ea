// UnitConverter: SI <-> lattice units of a lattice Boltzmann fluid.
//
// The lattice units are fixed by three SI scales: the lattice spacing dx [m],
// the LBM time step dt [s] and the fluid density rho_f [kg/m^3]. Every other
// unit is a product of powers of these (dimensional analysis):
//
//   quantity              SI unit      one lattice unit is      SI -> lattice
//   length                m            dx                       L / dx
//   time                  s            dt                       t / dt
//   velocity              m/s          dx / dt                  u dt / dx
//   acceleration          m/s^2        dx / dt^2                a dt^2 / dx
//   density               kg/m^3       rho_f                    rho / rho_f
//   mass                  kg           rho_f dx^3               m / (rho_f dx^3)
//   force                 N            rho_f dx^4 / dt^2        F dt^2 / (rho_f dx^4)
//   torque                N m          rho_f dx^5 / dt^2        T dt^2 / (rho_f dx^5)
//   force density         N/m^3        rho_f dx / dt^2          G dt^2 / (rho_f dx)
//   pressure, stress      Pa           rho_f dx^2 / dt^2        p dt^2 / (rho_f dx^2)
//   kinematic viscosity   m^2/s        dx^2 / dt                nu dt / dx^2
//   dynamic viscosity     Pa s         rho_f dx^2 / dt          mu dt / (rho_f dx^2)
//
// (force = mass * acceleration; torque = force * length; force density =
// force / volume, which is also a pressure gradient, Pa/m; pressure = force /
// area.) Dimensionless groups such as Re = U L / nu are the same in both.
//
// The time step follows from the viscosity. BGK (and TRT, through its
// symmetric rate) has nu_lattice = c_s^2 (tau - 1/2), c_s^2 = 1/3, from the
// Chapman-Enskog expansion; in SI this is Liu & Wu Eq. 5,
// nu = (1/3)(tau - 1/2) dx^2 / dt, so with nu_lattice = nu dt / dx^2:
//
//   dt  = (tau - 1/2) dx^2 / (3 nu)
//   tau = 1/2 + 3 nu dt / dx^2
//
// 2D (D2Q9) is a slab one cell deep: the units are the same, a 2D body is a
// prism of depth dx (its mass unit is still rho_f dx^3).
//
// Pure C++, no LIGGGHTS, so it is unit-tested on its own.
#pragma once

namespace lbdem {

// Lattice relaxation time for the SI time step (see the header comment).
double tau_from_dt(double dx, double nu, double dt);
// SI time step for the lattice relaxation time.
double dt_from_tau(double dx, double nu, double tau);
// Lattice kinematic viscosity nu_lattice = (tau - 1/2) / 3.
double nu_lattice_from_tau(double tau);

class UnitConverter {
 public:
  // Throws std::invalid_argument unless dx, rho_f, nu > 0 and tau > 1/2
  // (or dt > 0), all finite.
  static UnitConverter from_tau(double dx, double rho_f, double nu, double tau);
  static UnitConverter from_dt(double dx, double rho_f, double nu, double dt);

  double dx() const { return dx_; }
  double dt() const { return dt_; }
  double rho_f() const { return rho_f_; }
  double nu() const { return nu_; }
  double tau() const { return tau_; }
  double nu_lattice() const { return nu_ * dt_ / (dx_ * dx_); }

  // SI -> lattice
  double length_to_lattice(double metres) const { return metres / dx_; }
  double time_to_lattice(double seconds) const { return seconds / dt_; }
  double velocity_to_lattice(double u) const { return u * dt_ / dx_; }
  double acceleration_to_lattice(double a) const { return a * dt_ * dt_ / dx_; }
  double density_to_lattice(double rho) const { return rho / rho_f_; }
  double mass_to_lattice(double m) const { return m / mass_unit(); }
  double force_to_lattice(double f) const { return f / force_unit(); }
  double torque_to_lattice(double t) const { return t / (force_unit() * dx_); }
  double force_density_to_lattice(double g) const { return g / force_density_unit(); }
  double pressure_to_lattice(double p) const { return p / pressure_unit(); }
  double kinematic_viscosity_to_lattice(double nu) const { return nu * dt_ / (dx_ * dx_); }
  double dynamic_viscosity_to_lattice(double mu) const { return mu * dt_ / (rho_f_ * dx_ * dx_); }

  // lattice -> SI
  double length_to_si(double l) const { return l * dx_; }
  double time_to_si(double t) const { return t * dt_; }
  double velocity_to_si(double u) const { return u * dx_ / dt_; }
  double acceleration_to_si(double a) const { return a * dx_ / (dt_ * dt_); }
  double density_to_si(double rho) const { return rho * rho_f_; }
  double mass_to_si(double m) const { return m * mass_unit(); }
  double force_to_si(double f) const { return f * force_unit(); }
  double torque_to_si(double t) const { return t * force_unit() * dx_; }
  double force_density_to_si(double g) const { return g * force_density_unit(); }
  double pressure_to_si(double p) const { return p * pressure_unit(); }
  double kinematic_viscosity_to_si(double nu) const { return nu * dx_ * dx_ / dt_; }
  double dynamic_viscosity_to_si(double mu) const { return mu * rho_f_ * dx_ * dx_ / dt_; }

  // One lattice unit of each, in SI (see the table above).
  double mass_unit() const { return rho_f_ * dx_ * dx_ * dx_; }
  double force_unit() const { return rho_f_ * dx_ * dx_ * dx_ * dx_ / (dt_ * dt_); }
  double force_density_unit() const { return rho_f_ * dx_ / (dt_ * dt_); }
  double pressure_unit() const { return rho_f_ * dx_ * dx_ / (dt_ * dt_); }

 private:
  UnitConverter(double dx, double rho_f, double nu, double dt, double tau)
      : dx_(dx), rho_f_(rho_f), nu_(nu), dt_(dt), tau_(tau) {}

  double dx_, rho_f_, nu_, dt_, tau_;
};

}  // namespace lbdem
