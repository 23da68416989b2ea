// bench_stability_map: the largest stable lattice velocity U against tau, for
// BGK and TRT, on a doubly periodic shear flow (D2Q9).
//
// For each tau, U is found by bisection between 0 (stable) and --u-max: a run
// is "stable" when the library's watchdog (every --watchdog-interval steps,
// Mach limit --mach-limit, high enough that only NaN, negative density or a
// runaway trips it) does not throw lbm::StabilityError within --steps steps.
// Bisection assumes stability is monotone in U; the reported U_max is the
// largest stable U found, with the first unstable one beside it.
//
// Flows (--flows):
//   shear_layer  doubly periodic shear layer (Minion & Brown 1997): u_x =
//                U tanh(kappa (y/N - 1/4)) below y = N/2, U tanh(kappa (3/4 -
//                y/N)) above, u_y = delta U sin(2 pi (x/N + 1/4)); kappa = 80
//                makes the layers thinner than a cell on 64 x 64, a hard case;
//   shear_wave   u_x = U sin(2 pi y/N), u_y = delta U sin(2 pi x/N).
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "cli.h"
#include "flows.h"
#include "lbm/descriptors.h"
#include "lbm/lattice.h"
#include "lbm_names.h"
#include "table.h"
#include "timing.h"

namespace {

struct Params {
  std::string flow;
  int n;
  long steps;
  double kappa, delta, magic;
  lbm::Precision precision;
  int threads;
  lbm::WatchdogConfig watchdog;
};

// True when a run at lattice velocity U completes without a StabilityError.
bool stable(double tau, double U, lbm::Collision collision, const Params& p) {
  lbm::Config cfg;
  cfg.stencil = lbm::Stencil::D2Q9;
  cfg.nx = cfg.ny = p.n;
  cfg.faces = lbm::all_periodic();
  cfg.tau = tau;
  cfg.collision = collision;
  cfg.magic = p.magic;
  cfg.precision = p.precision;
  cfg.threads = p.threads;
  cfg.watchdog = p.watchdog;
  auto lat = lbm::make_lattice(cfg);
  bench::set_equilibrium_field(*lat, [&](double x, double y) {
    return p.flow == "shear_wave" ? bench::perturbed_shear_wave(U, p.delta, p.n, x, y)
                                  : bench::double_shear_layer(U, p.kappa, p.delta, p.n, x, y);
  });
  try {
    lat->step(p.steps);
    lat->check_stability();
  } catch (const lbm::StabilityError&) {
    return false;
  }
  return true;
}

struct Limit {
  double stable;    // largest stable U found
  double unstable;  // smallest unstable U found; negative: none up to u_max
  int runs;
};

Limit stability_limit(double tau, lbm::Collision collision, const Params& p, double u_max,
                      int iterations) {
  if (stable(tau, u_max, collision, p)) return {u_max, -1.0, 1};
  Limit lim{0.0, u_max, 1};
  for (int it = 0; it < iterations; ++it, ++lim.runs) {
    const double mid = 0.5 * (lim.stable + lim.unstable);
    (stable(tau, mid, collision, p) ? lim.stable : lim.unstable) = mid;
  }
  return lim;
}

}  // namespace

namespace {
int benchmark_main(int argc, char** argv) {
  bench::Options opt(argc, argv,
                     "Largest stable lattice velocity U against tau for BGK and TRT on a doubly\n"
                     "periodic shear flow (D2Q9), by bisection on U; stable = the watchdog does not\n"
                     "throw lbm::StabilityError within the run.");
  Params p;
  const auto flows = opt.words("flows", "shear_layer,shear_wave", "shear_layer and/or shear_wave");
  p.n = int(opt.integer("n", 64, "box size N (N x N, periodic)"));
  p.steps = opt.integer("steps", 4000, "steps per run");
  p.kappa = opt.real("kappa", 80.0, "shear layer: inverse layer width (in units of N)");
  p.delta = opt.real("delta", 0.05, "transverse perturbation, relative to U");
  p.magic = opt.real("magic", 3.0 / 16.0, "TRT magic parameter");
  p.precision = bench::parse_precision(opt.text("precision", "double", "storage precision"));
  p.threads = int(opt.integer("threads", 1, "OpenMP threads"));
  p.watchdog.interval = int(opt.integer("watchdog-interval", 50, "watchdog check interval"));
  p.watchdog.mach_limit = opt.real("mach-limit", 2.0, "watchdog Mach limit |u|/c_s");
  const auto collisions = opt.words("collisions", "bgk,trt", "collision operators");
  const double tau_min = opt.real("tau-min", 0.505, "smallest tau");
  const double tau_max = opt.real("tau-max", 2.0, "largest tau");
  const int n_tau = int(opt.integer("taus", 12, "number of tau values, tau - 1/2 log-spaced"));
  const double u_max = opt.real("u-max", 1.0, "upper end of the bisection (Mach 1.73)");
  const int iterations = int(opt.integer("bisections", 10, "bisection steps (resolution u_max / 2^n)"));
  const std::string csv = opt.text("csv", "", "CSV output path (optional)");
  opt.finish();
  for (const std::string& f : flows)
    if (f != "shear_layer" && f != "shear_wave") {
      std::cerr << "unknown flow '" << f << "' (shear_layer, shear_wave)\n";
      return 2;
    }

  std::cout << "Flows " << bench::join(flows) << " on " << p.n << " x " << p.n << " D2Q9, periodic, " << p.steps
            << " steps per run, " << lbm::to_string(p.precision) << " precision;\n"
            << "  shear_layer: kappa " << p.kappa << ", delta " << p.delta << "; shear_wave: delta "
            << p.delta << ";\n"
            << "  stable = no lbm::StabilityError (watchdog every " << p.watchdog.interval
            << " steps, Mach limit " << p.watchdog.mach_limit << ");\n"
            << "  bisection on U in [0, " << u_max << "], " << iterations << " steps. TRT magic "
            << p.magic << ".\n"
            << "  u_stable: largest stable U found; u_unstable: smallest unstable U found "
               "(empty: stable up to u-max).\n\n";

  bench::Table table({"flow", "collision", "tau", "nu", "u_stable", "u_unstable", "mach_stable",
                      "runs", "seconds"},
                     csv);
  for (const std::string& flow : flows)
    for (const std::string& cw : collisions) {
      p.flow = flow;
      const lbm::Collision collision = bench::parse_collision(cw);
      for (int k = 0; k < n_tau; ++k) {
        // tau - 1/2 log-spaced: dense near the edge of stability at 1/2.
        const double f = n_tau > 1 ? double(k) / (n_tau - 1) : 0.0;
        const double tau = 0.5 + (tau_min - 0.5) * std::pow((tau_max - 0.5) / (tau_min - 0.5), f);
        const double t0 = bench::wall_seconds();
        const Limit lim = stability_limit(tau, collision, p, u_max, iterations);
        table.add_row({flow, lbm::to_string(collision), bench::fixed(tau, 4),
                       bench::sci(bench::viscosity(tau), 3), bench::fixed(lim.stable, 4),
                       lim.unstable > 0 ? bench::fixed(lim.unstable, 4) : "",
                       bench::fixed(lim.stable / std::sqrt(lbm::cs2), 3), std::to_string(lim.runs),
                       bench::fixed(bench::wall_seconds() - t0, 2)});
      }
    }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return bench::run_guarded(benchmark_main, argc, argv); }
