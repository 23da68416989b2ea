// make_lattice(): validates a Config and builds the lattice of its type.
#include "lbm/lattice.h"

#include <cmath>
#include <sstream>

#include "lbm/bounce_back.h"
#include "lbm/descriptors.h"
#include "link_passes.h"

namespace lbm {

namespace detail {
std::unique_ptr<Lattice> make_d2q9(const Config& cfg);
std::unique_ptr<Lattice> make_d3q19(const Config& cfg);
}  // namespace detail

Faces all_periodic() { return Faces{}; }

Faces channel_y() {
  Faces f{};
  f[2].kind = FaceBoundary::Wall;
  f[3].kind = FaceBoundary::Wall;
  return f;
}

const char* to_string(Stencil s) { return s == Stencil::D2Q9 ? "D2Q9" : "D3Q19"; }
const char* to_string(Collision c) { return c == Collision::BGK ? "BGK" : "TRT"; }
const char* to_string(Precision p) { return p == Precision::Double ? "double" : "single"; }

namespace {
[[noreturn]] void bad_config(const std::string& what) {
  throw std::invalid_argument("lbm::make_lattice: " + what);
}
}  // namespace

std::unique_ptr<Lattice> make_lattice(const Config& cfg) {
  std::ostringstream m;
  if (cfg.nx < 1 || cfg.ny < 1 || cfg.nz < 1) {
    m << "lattice size " << cfg.nx << " x " << cfg.ny << " x " << cfg.nz << " must be >= 1 in every direction";
    bad_config(m.str());
  }
  if (cfg.stencil == Stencil::D2Q9 && cfg.nz != 1) {
    m << "D2Q9 needs nz = 1, got nz = " << cfg.nz;
    bad_config(m.str());
  }
  if (!(cfg.tau > 0.5) || !std::isfinite(cfg.tau)) {
    m << "tau = " << cfg.tau << " must be > 1/2 (viscosity nu = (tau - 1/2)/3 > 0)";
    bad_config(m.str());
  }
  if (cfg.collision == Collision::TRT && !(cfg.magic > 0.0)) {
    m << "TRT magic parameter = " << cfg.magic << " must be > 0";
    bad_config(m.str());
  }
  for (int a = 0; a < 3; ++a) {
    const bool lo = cfg.faces[2 * a].kind == FaceBoundary::Periodic;
    const bool hi = cfg.faces[2 * a + 1].kind == FaceBoundary::Periodic;
    if (lo != hi) {
      m << "face pair " << "xyz"[a] << "-/" << "xyz"[a] << "+ must be both periodic or both walls";
      bad_config(m.str());
    }
  }
  if (cfg.watchdog.interval < 0 || !(cfg.watchdog.mach_limit > 0.0)) {
    m << "watchdog interval " << cfg.watchdog.interval << " must be >= 0 and Mach limit "
      << cfg.watchdog.mach_limit << " > 0";
    bad_config(m.str());
  }
  if (cfg.stencil == Stencil::D2Q9) return detail::make_d2q9(cfg);
  return detail::make_d3q19(cfg);
}

double bounce_back_correction(const Lattice& lattice, int dir, const std::array<double, 3>& u_b) {
  return moving_wall_term(lattice.velocity(dir), lattice.weight(dir), u_b.data());
}

}  // namespace lbm
