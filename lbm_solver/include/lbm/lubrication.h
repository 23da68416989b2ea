// Lubrication corrections for gaps the lattice cannot resolve (Eq. 21-22).
//
// Below a cut-off gap h_c (one lattice spacing by default) the squeeze flow
// in the gap is under-resolved; the resolved LBM force is kept and the
// part of the analytic lubrication force that the lattice misses is added:
//   F = -K(a*) v_n [ phi(h) - phi(h_c) ],  h < h_c,   0 otherwise,
// with v_n the normal approach velocity (positive when the gap closes) and
// a* = a1 a2 / (a1 + a2) the reduced radius (a* = a for a wall).
//
// Sphere (3D), leading order of Brenner's series (Brenner 1961; Cooley &
// O'Neill 1969; as used by Nguyen & Ladd 2002 and the reference paper's
// Eq. 21):    K = 6 pi mu a*^2,             phi(h) = 1 / h.
// Cylinder of length L (2D disk, L = one cell), from Reynolds' squeeze-film
// equation for the gap h(x) = h + x^2 / (2 a*):
//   F = 12 mu v int x^2 / h(x)^3 dx = 3 sqrt(2) pi mu L a*^(3/2) v / h^(3/2),
//             K = 3 sqrt(2) pi mu L a*^(3/2), phi(h) = h^(-3/2).
// Gaps below h_min are clamped to h_min so that the force stays finite when
// surfaces touch (the contact model takes over there).
#pragma once

#include <algorithm>
#include <cmath>

namespace lbm {

enum class LubricationGeometry { Sphere, Cylinder };

struct LubricationLaw {
  LubricationGeometry geometry = LubricationGeometry::Sphere;
  double cutoff = 1.0;     // h_c
  double min_gap = 0.01;   // h_min
  double length = 1.0;     // cylinder length L (2D: the slab depth)
};

inline double reduced_radius(double a1, double a2) { return a1 * a2 / (a1 + a2); }

// Magnitude factor F / v_n (a drag coefficient, >= 0) for gap h; zero at and
// above the cut-off. Multiply by -v_n along the line of centres.
inline double lubrication_coefficient(const LubricationLaw& law, double mu, double a_star, double h) {
  if (h >= law.cutoff) return 0.0;
  const double g = std::max(h, law.min_gap);
  if (law.geometry == LubricationGeometry::Sphere)
    return 6.0 * M_PI * mu * a_star * a_star * (1.0 / g - 1.0 / law.cutoff);
  return 3.0 * std::sqrt(2.0) * M_PI * mu * law.length * std::pow(a_star, 1.5) *
         (std::pow(g, -1.5) - std::pow(law.cutoff, -1.5));
}

}  // namespace lbm
