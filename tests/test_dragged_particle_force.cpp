// A disk (D2Q9) or sphere (D3Q19) dragged at constant velocity through a
// periodic box: the drag fluctuates as cells are covered and uncovered.
// Reported per refill method, with and without averaging the force over two
// LBM steps: the relative standard deviation of F_x per step and of its
// 100-step window means, over 2000 steps after a 3000-step start-up (the
// particle crosses about 40 cells, about 500 transitions). A covered or
// uncovered cell hands over its momentum, rho u ~ 0.02 here, in one step:
// twice the mean drag per step, so the per-step force is noisy by
// construction (that is what conserves momentum) and averages out.
// The window means still vary by about 12 %: the drag of the staircase
// shape depends on the particle's position relative to the grid (one cell
// per 50 steps here), and the box's fluid is still being dragged along (its
// viscous time L^2 / nu is 9e4 steps), a slow trend.
// Bounds (2D, r = 6, u = 0.02): per-step std / |mean| < 2.5, window-mean
// std / |mean| < 20 %; the mean drag of the two refill methods within 2 %.
#include <cmath>
#include <vector>

#include "check.h"
#include "lbm/particles.h"

using namespace lbdem_test;

struct Stats {
  double mean, std, peak_to_peak, window_std;
};

Stats drag(lbm::RefillMethod refill, bool average, long* transitions) {
  lbm::Config cfg;
  cfg.nx = 96;
  cfg.ny = 64;
  cfg.tau = 0.8;
  auto lat = lbm::make_lattice(cfg);
  lbm::ParticleCoupling coupling(*lat, {refill, lbm::MomentumExchange::Standard});
  lbm::Particle p;
  p.tag = 1;
  p.radius = 6.0;
  p.x = {20.3, 31.7, 0};
  p.v = {0.02, 0.0013, 0};  // a slight drift across rows, so cells change in both directions
  std::vector<double> fx;
  double previous = 0.0;
  *transitions = 0;
  for (int step = 0; step < 5000; ++step) {
    const std::vector<lbm::Particle> images = lbm::periodic_images({p}, *lat);
    coupling.map(images);
    lat->step(1);
    const lbm::HydroLoad load = lbm::sum_loads_by_tag(images, coupling.collect())[0];
    const double f = average ? 0.5 * (load.force[0] + previous) : load.force[0];
    previous = load.force[0];
    if (step >= 3000) {
      fx.push_back(f);
      *transitions += coupling.stats().newly_covered + coupling.stats().newly_uncovered;
    }
    const double box[2] = {96.0, 64.0};
    for (int a = 0; a < 2; ++a) p.x[a] = std::fmod(p.x[a] + p.v[a] + box[a], box[a]);
  }
  double mean = 0, lo = 1e300, hi = -1e300;
  for (double f : fx) {
    mean += f;
    lo = std::min(lo, f);
    hi = std::max(hi, f);
  }
  mean /= fx.size();
  double var = 0;
  for (double f : fx) var += (f - mean) * (f - mean);
  double window_var = 0;
  const int windows = int(fx.size()) / 100;
  for (int w = 0; w < windows; ++w) {
    double m = 0;
    for (int k = 0; k < 100; ++k) m += fx[std::size_t(w * 100 + k)] / 100.0;
    window_var += (m - mean) * (m - mean) / windows;
  }
  return {mean, std::sqrt(var / fx.size()), hi - lo, std::sqrt(window_var)};
}

int main() {
  double means[2];
  int k = 0;
  for (auto refill : {lbm::RefillMethod::Equilibrium, lbm::RefillMethod::EquilibriumNonEquilibrium}) {
    for (bool average : {false, true}) {
      long transitions = 0;
      const Stats s = drag(refill, average, &transitions);
      const std::string n = std::string(refill == lbm::RefillMethod::Equilibrium ? "refill eq" : "refill eq+neq") +
                            (average ? ", averaged" : "");
      std::printf("%s: mean F_x %.5e, std/mean %.4f, peak-to-peak/mean %.4f, 100-step window std/mean "
                  "%.4f, %ld transitions\n",
                  n.c_str(), s.mean, s.std / std::fabs(s.mean), s.peak_to_peak / std::fabs(s.mean),
                  s.window_std / std::fabs(s.mean), transitions);
      check_true(n + ": drag opposes the motion", s.mean < 0);
      check_below(n + ": per-step std / |mean|", s.std / std::fabs(s.mean), 2.5);
      check_below(n + ": 100-step window std / |mean|", s.window_std / std::fabs(s.mean), 0.2);
      if (!average) means[k++] = s.mean;
    }
  }
  check_near("mean drag, eq+neq / eq", means[1] / means[0], 1.0, 0.02);
  return summary();
}
