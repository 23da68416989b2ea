#include "channel_flow_estimate.h"

#include <cmath>

namespace lbdem {

PlanarPoiseuille planar_poiseuille(double force_density, double height, double rho, double nu) {
  const double mu = rho * nu;
  PlanarPoiseuille p;
  p.u_max = force_density * height * height / (8.0 * mu);    // Liu & Wu, before Eq. A2
  p.u_mean = force_density * height * height / (12.0 * mu);  // mean of Eq. A1 over 0 <= y <= D
  p.reynolds = p.u_mean * height / nu;
  return p;
}

std::optional<ChannelAxes> find_planar_channel(const lbm::Faces& faces,
                                               const std::array<double, 3>& force, int dimension) {
  const int axes = dimension == 2 ? 2 : 3;
  int flow_axis = -1;
  for (int a = 0; a < 3; ++a) {
    if (force[a] == 0.0) continue;
    if (flow_axis >= 0 || a >= axes) return std::nullopt;  // oblique or out-of-plane force
    flow_axis = a;
  }
  if (flow_axis < 0) return std::nullopt;
  if (faces[2 * flow_axis].kind != lbm::FaceBoundary::Periodic) return std::nullopt;

  int wall_axis = -1;
  for (int a = 0; a < axes; ++a) {
    if (faces[2 * a].kind == lbm::FaceBoundary::Periodic) continue;
    if (wall_axis >= 0) return std::nullopt;  // a duct, not a planar channel
    wall_axis = a;
  }
  if (wall_axis < 0) return std::nullopt;
  return ChannelAxes{flow_axis, wall_axis};
}

double lattice_mach(double lattice_speed) { return lattice_speed * std::sqrt(3.0); }

}  // namespace lbdem
