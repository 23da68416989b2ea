#include "fluid_progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lbdem {

std::string clock_text(double seconds) {
  char text[32];
  if (!(seconds >= 0.0)) seconds = 0.0;
  if (seconds < 60.0) {
    std::snprintf(text, sizeof text, "%.1fs", seconds);
  } else if (seconds < 3600.0) {
    const long s = long(seconds + 0.5);
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  } else {
    const long m = long(seconds / 60.0 + 0.5);
    std::snprintf(text, sizeof text, "%ldh%02ldm", m / 60, m % 60);
  }
  return text;
}

double max_lattice_speed(const lbm::Lattice& lattice) {
  const lbm::Fields f = lattice.fields();
  double u2 = 0.0;
  for (std::size_t n = 0; n < f.ux.size(); ++n)
    u2 = std::max(u2, f.ux[n] * f.ux[n] + f.uy[n] * f.uy[n] + f.uz[n] * f.uz[n]);
  return std::sqrt(u2);
}

}  // namespace lbdem
