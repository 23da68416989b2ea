// The keywords of `fix ID group-ID lb/mbb keyword value ...`, parsed and
// checked one by one. Every error names the keyword and the value it got
// (STYLE.md: never a bare "Illegal fix command"). Keywords, units, defaults:
//
//   dx V          lattice spacing [m]                         required
//   rho V         fluid density rho_f [kg/m^3]                required
//   nu V          fluid kinematic viscosity [m^2/s]           required
//   tau V         relaxation time (> 1/2)                     tau or dt, exactly one
//   dt V          LBM time step [s]                           tau or dt, exactly one
//   gradP G       pressure drop per length -dP/dx along +x [Pa/m]: a body
//                 force density G in +x                       default: no force
//   force fx fy fz body force density [N/m^3]                 (not with gradP)
//   lattice D2Q9|D3Q19                                         default: from `dimension`
//   collision bgk|trt                                          default: bgk (as Liu & Wu)
//   magic L       TRT magic parameter Lambda (> 0)             default: 3/16 (trt only)
//   subcycle N    DEM steps per LBM step, lambda (>= 1)        default: 1
//   mach_limit M  largest lattice Mach number |u|/c_s (> 0)    default: 0.5
//   thermo N      progress line every N LBM steps, 0 = none    default: 1000
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "lbm/lattice.h"

namespace lbdem {

struct LbMbbOptions {
  enum class Drive { None, PressureGradient, ForceDensity };

  double dx = 0.0;
  double rho = 0.0;
  double nu = 0.0;
  std::optional<double> tau;
  std::optional<double> dt;
  Drive drive = Drive::None;
  std::array<double, 3> force{0.0, 0.0, 0.0};  // body force density [N/m^3]
  std::optional<lbm::Stencil> stencil;         // unset: follow the box dimension
  lbm::Collision collision = lbm::Collision::BGK;
  double magic = 3.0 / 16.0;
  int subcycle = 1;
  double mach_limit = 0.5;
  long thermo = 1000;
};

// Parses the words after "lb/mbb". Throws InputError.
LbMbbOptions parse_lb_mbb_options(const std::vector<std::string>& words);

}  // namespace lbdem
