// The decision of the adaptive sub-cycle: can any particle pair, or any
// particle and a wall, come into contact (or, for a wall, inside the
// lubrication cut-off) within the coming LBM step? If not, the LBM step's
// DEM part runs as one step of dt_LBM: nothing stiff acts in it (no Hertz
// contact, no lubrication damper), so the held hydrodynamic force is
// integrated as accurately by one step as by lambda. Otherwise it is
// sub-cycled as usual.
//
// A pair is safe when its gap exceeds the distance the two could close at
// `safety` times their current speeds over the horizon; a wall when the gap
// exceeds the cut-off plus that distance. Pairs are found through a bucket
// grid of the particle positions (owned and ghost atoms, so periodic images
// are pairs like any other), in O(N).
// Pure C++ (SI units), so it is tested without LIGGGHTS.
#pragma once

#include <array>
#include <vector>

#include "wall_lubrication.h"

namespace lbdem {

struct MovingDisk {
  std::array<double, 3> x, v;
  double radius;
};

bool contact_possible(const std::vector<MovingDisk>& particles, const std::vector<WallPlane>& walls,
                      double horizon, double safety, double wall_margin, int dimension);

}  // namespace lbdem
