#include "watchdog.h"

#include <sstream>
#include <stdexcept>

#include "lbm/lattice.h"

namespace lbm::detail {

void throw_stability_error(long step, int x, int y, int z, int kind, double value,
                           double mach_limit) {
  std::ostringstream msg;
  msg << "LBM unstable at step " << step << ", cell (" << x << ", " << y << ", " << z << "): ";
  std::string quantity;
  switch (kind) {
    case 1:
      quantity = "not finite";
      msg << "density or velocity is not finite (" << value << ")";
      break;
    case 2:
      quantity = "density";
      msg << "density " << value << " <= 0";
      break;
    default:
      quantity = "mach";
      msg << "Mach number |u|/c_s = " << value << " exceeds the limit " << mach_limit
          << " (lower the lattice velocity: smaller body force, finer lattice or larger tau)";
      break;
  }
  throw StabilityError(step, x, y, z, quantity, value, msg.str());
}

void throw_outside(const char* what, int x, int y, int z, int nx, int ny, int nz) {
  std::ostringstream msg;
  msg << "lbm::Lattice::" << what << ": cell (" << x << ", " << y << ", " << z
      << ") is outside the lattice " << nx << " x " << ny << " x " << nz;
  throw std::out_of_range(msg.str());
}

}  // namespace lbm::detail
