#include "fluid_progress.h"

#include <algorithm>
#include <cmath>

namespace lbdem {

double max_lattice_speed(const lbm::Lattice& lattice) {
  const lbm::Fields f = lattice.fields();
  double u2 = 0.0;
  for (std::size_t n = 0; n < f.ux.size(); ++n)
    u2 = std::max(u2, f.ux[n] * f.ux[n] + f.uy[n] * f.uy[n] + f.uz[n] * f.uz[n]);
  return std::sqrt(u2);
}

}  // namespace lbdem
