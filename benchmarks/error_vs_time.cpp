// bench_error_vs_time: run time against error for two flows with analytic
// solutions, for BGK and TRT and double and single precision storage, at
// several resolutions of one fixed physical problem.
//
// Held fixed across resolutions: tau (so the lattice viscosity nu, i.e.
// diffusive scaling, dt ~ dx^2) and the Reynolds number U L / nu (the lattice
// velocity falls as 1/L: U = u_ref * l_ref / L). Times are measured in
// diffusive units L^2 / nu, so every resolution runs the same physical time.
//
// Planar Poiseuille (D2Q9, channel_y, a periodic strip nx cells long, D fluid
// rows, body-force driven, from rest to steady state):
//   error = max |u - u_exact| / U_max, u_exact = g/(2 nu) y (D - y),
//   steady when the relative change of the centreline velocity over one
//   check interval (1000 steps) is below 1e-10. 1e-10 is below the
//   resolution of single precision, so single precision storage stops
//   earlier, reported as such: "frozen" when the centreline did not change
//   at all over a check interval (the rounded iteration reached a fixed
//   point), "stagnated" when the change has not halved within one diffusive
//   time D^2/nu, "step cap" at --cap diffusive times.
// Decaying shear wave (D2Q9, N x N periodic, u_x = U sin(2 pi y / N) at
//   t = 0, run to one decay time t_d = N^2 / (4 pi^2 nu)):
//   error = max |u - u_exact(t_d)| / (U e^{-1}),
//   decay_rate_error = nu_measured / nu - 1 (signed), nu_measured from the
//   decay of the sin mode between t_d / 4 and t_d.
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "cli.h"
#include "flows.h"
#include "lbm/lattice.h"
#include "lbm_names.h"
#include "table.h"
#include "timing.h"

namespace {

struct Setting {
  std::string collision_word, precision_word;
  lbm::Collision collision;
  lbm::Precision precision;
};

struct Params {
  double tau, u_ref;
  int l_ref;
  int threads;
  int strip;          // Poiseuille: cells along the (periodic, invariant) x direction
  long check_steps;   // Poiseuille: steps between steady-state checks
  double tolerance;   // Poiseuille: relative centreline change per check
  double cap;         // Poiseuille: step cap in diffusive times
  double decay_times; // shear wave: run length in decay times
};

struct Result {
  long steps;
  double seconds;
  double error;
  double rate_error;  // shear wave only (NaN: not applicable)
  std::string status;
};

lbm::Config base_config(const Setting& s, const Params& p) {
  lbm::Config cfg;
  cfg.stencil = lbm::Stencil::D2Q9;
  cfg.tau = p.tau;
  cfg.collision = s.collision;
  cfg.precision = s.precision;
  cfg.threads = p.threads;
  return cfg;
}

long even(double steps) { return std::max(2L, 2 * long(std::llround(steps / 2.0))); }

Result run_poiseuille(int D, const Setting& s, const Params& p) {
  const double nu = bench::viscosity(p.tau);
  const double U = p.u_ref * p.l_ref / D;
  const double g = bench::poiseuille_force(nu, U, D);
  lbm::Config cfg = base_config(s, p);
  cfg.nx = p.strip;
  cfg.ny = D;
  cfg.faces = lbm::channel_y();
  cfg.body_force = {g, 0.0, 0.0};
  cfg.watchdog.interval = int(p.check_steps);
  auto lat = lbm::make_lattice(cfg);
  lat->initialise_equilibrium(1.0, {0.0, 0.0, 0.0});

  const double diffusive_time = double(D) * D / nu;
  const long cap = long(p.cap * diffusive_time);
  const long stall_window = std::max(long(diffusive_time), 10 * p.check_steps);
  Result r{0, 0.0, 0.0, std::nan(""), "step cap"};
  double previous = 0.0, best_change = 1e300;
  long best_step = 0;
  const double t0 = bench::wall_seconds();
  while (r.steps < cap) {
    lat->step(p.check_steps);
    r.steps += p.check_steps;
    const double centre = lat->cell_moments(0, D / 2, 0).u[0];
    const double change = std::abs(centre - previous) / std::abs(centre);
    previous = centre;
    if (change == 0.0) {  // a fixed point of the rounded iteration
      r.status = "frozen";
      break;
    }
    if (change < p.tolerance) {
      r.status = "converged";
      break;
    }
    if (change < 0.5 * best_change) {
      best_change = change;
      best_step = r.steps;
    } else if (r.steps - best_step >= stall_window) {
      r.status = "stagnated at " + bench::sci(best_change, 2);
      break;
    }
  }
  r.seconds = bench::wall_seconds() - t0;
  const lbm::Fields f = lat->fields();
  for (int y = 0; y < D; ++y) {
    const double exact = bench::poiseuille_velocity(g, nu, D, y + 0.5);
    for (int x = 0; x < p.strip; ++x)
      r.error = std::max(r.error, std::abs(f.ux[f.index(x, y)] - exact) / U);
  }
  return r;
}

Result run_shear_wave(int N, const Setting& s, const Params& p) {
  const double nu = bench::viscosity(p.tau);
  const double U = p.u_ref * p.l_ref / N;
  const double k = 2.0 * M_PI / N;
  const long t_end = even(p.decay_times / (nu * k * k));
  const long t_first = even(t_end / 4.0);
  lbm::Config cfg = base_config(s, p);
  cfg.nx = N;
  cfg.ny = N;
  cfg.faces = lbm::all_periodic();
  cfg.watchdog.interval = 0;
  auto lat = lbm::make_lattice(cfg);
  bench::set_equilibrium_field(*lat, [&](double, double y) {
    return std::array<double, 3>{U * std::sin(k * y), 0.0, 0.0};
  });

  Result r{t_end, 0.0, 0.0, 0.0, "done"};
  const double t0 = bench::wall_seconds();
  lat->step(t_first);
  const double a_first = bench::shear_wave_amplitude(lat->fields());
  lat->step(t_end - t_first);
  r.seconds = bench::wall_seconds() - t0;
  const lbm::Fields f = lat->fields();
  const double a_end = bench::shear_wave_amplitude(f);
  const double nu_measured = std::log(a_first / a_end) / (k * k * double(t_end - t_first));
  r.rate_error = nu_measured / nu - 1.0;
  const double amplitude = U * std::exp(-nu * k * k * double(t_end));
  for (int y = 0; y < N; ++y) {
    const double exact = bench::shear_wave_velocity(U, nu, N, y + 0.5, double(t_end));
    for (int x = 0; x < N; ++x)
      r.error = std::max(r.error, std::abs(f.ux[f.index(x, y)] - exact) / amplitude);
  }
  if (!std::isfinite(r.error)) r.status = "not finite";
  return r;
}

}  // namespace

namespace {
int benchmark_main(int argc, char** argv) {
  bench::Options opt(argc, argv,
                     "Run time against error: planar Poiseuille flow to steady state and a\n"
                     "decaying shear wave, BGK/TRT x double/single, several resolutions of one\n"
                     "physical problem (tau and the Reynolds number held fixed).");
  const auto cases = opt.words("cases", "poiseuille,shear_wave", "flows to run");
  const auto p_res = opt.integers("poiseuille-resolutions", "16,32,64,128", "channel heights D");
  const auto s_res = opt.integers("shear-resolutions", "16,32,64,128", "box sizes N");
  const auto collisions = opt.words("collisions", "bgk,trt", "collision operators");
  const auto precisions = opt.words("precisions", "double,single", "storage precisions");
  Params p;
  p.tau = opt.real("tau", 0.9, "relaxation time, held fixed (diffusive scaling)");
  p.u_ref = opt.real("u-ref", 0.05, "lattice velocity at the reference resolution");
  p.l_ref = int(opt.integer("l-ref", 16, "reference resolution; U = u_ref l_ref / L"));
  p.threads = int(opt.integer("threads", 1, "OpenMP threads"));
  p.strip = int(opt.integer("strip", 8, "Poiseuille: cells along the periodic x direction"));
  p.check_steps = opt.integer("check-steps", 1000, "Poiseuille: steps between steady-state checks");
  p.tolerance = opt.real("tolerance", 1e-10, "Poiseuille: steady when the centreline changes less per check");
  p.cap = opt.real("cap", 20.0, "Poiseuille: step cap in diffusive times D^2/nu");
  p.decay_times = opt.real("decay-times", 1.0, "shear wave: run length in decay times 1/(nu k^2)");
  const std::string csv = opt.text("csv", "", "CSV output path (optional)");
  opt.finish();

  std::cout << "Held fixed: tau = " << p.tau << " (nu = " << bench::viscosity(p.tau)
            << ", diffusive scaling) and Re = U L / nu = " << p.u_ref * p.l_ref / bench::viscosity(p.tau)
            << " (U = " << p.u_ref << " at L = " << p.l_ref << ", U ~ 1/L).\n"
            << "Poiseuille: steady when the centreline velocity changes by less than " << p.tolerance
            << " (relative) over " << p.check_steps << " steps;\n  frozen when it did not change at "
               "all over a check (a fixed point of the rounded iteration),\n  stagnated when the change "
               "has not halved within one diffusive time D^2/nu; cap " << p.cap << " D^2/nu.\n"
            << "  error = max |u - u_exact| / U_max; strip of " << p.strip << " periodic cells.\n"
            << "Shear wave: " << p.decay_times << " decay time(s) N^2/(4 pi^2 nu); error = max |u - u_exact| "
               "/ current analytic amplitude;\n  decay_rate_error = nu_measured / nu - 1.\n"
            << "wall_seconds: stepping time (and steady-state checks) only, " << p.threads
            << " thread(s).\n\n";

  bench::Table table({"case", "collision", "precision", "resolution", "steps", "wall_seconds",
                      "error", "decay_rate_error", "status"},
                     csv);
  for (const std::string& flow : cases) {
    const bool poiseuille = flow == "poiseuille";
    if (!poiseuille && flow != "shear_wave") {
      std::cerr << "unknown case '" << flow << "' (poiseuille, shear_wave)\n";
      return 2;
    }
    for (const std::string& cw : collisions)
      for (const std::string& pw : precisions) {
        const Setting s{cw, pw, bench::parse_collision(cw), bench::parse_precision(pw)};
        for (long n : poiseuille ? p_res : s_res) {
          const Result r = poiseuille ? run_poiseuille(int(n), s, p) : run_shear_wave(int(n), s, p);
          table.add_row({flow, lbm::to_string(s.collision), pw, std::to_string(n),
                         std::to_string(r.steps), bench::fixed(r.seconds, 6), bench::sci(r.error, 3),
                         std::isnan(r.rate_error) ? "" : bench::sci(r.rate_error, 3), r.status});
        }
      }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return bench::run_guarded(benchmark_main, argc, argv); }
