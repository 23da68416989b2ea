// D3Q19 lattices in double and single precision storage.
#include "lattice_impl.h"

namespace lbm::detail {
std::unique_ptr<Lattice> make_d3q19(const Config& cfg) {
  if (cfg.precision == Precision::Single) return std::make_unique<LatticeImpl<D3Q19, float>>(cfg);
  return std::make_unique<LatticeImpl<D3Q19, double>>(cfg);
}
}  // namespace lbm::detail
