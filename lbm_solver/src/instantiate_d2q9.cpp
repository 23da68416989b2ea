// D2Q9 lattices in double and single precision storage.
#include "lattice_impl.h"

namespace lbm::detail {
std::unique_ptr<Lattice> make_d2q9(const Config& cfg) {
  if (cfg.precision == Precision::Single) return std::make_unique<LatticeImpl<D2Q9, float>>(cfg);
  return std::make_unique<LatticeImpl<D2Q9, double>>(cfg);
}
}  // namespace lbm::detail
