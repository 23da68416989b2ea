// Lattice descriptors: discrete velocities, weights and opposite directions,
// written once as compile-time tables.
//
// Directions come in +/- pairs after the rest direction (1,2), (3,4), ...,
// so the opposite of direction i is arithmetic (i odd -> i+1, even -> i-1)
// and every kernel loop over directions unrolls to constants.
#pragma once

#include <array>
#include <cstddef>

namespace lbm {

struct D2Q9 {
  static constexpr int D = 2;
  static constexpr int Q = 9;
  static constexpr const char* name = "D2Q9";
  static constexpr std::array<std::array<int, 3>, Q> c = {{
      {0, 0, 0},
      {1, 0, 0}, {-1, 0, 0},
      {0, 1, 0}, {0, -1, 0},
      {1, 1, 0}, {-1, -1, 0},
      {1, -1, 0}, {-1, 1, 0},
  }};
  static constexpr std::array<double, Q> w = {
      4.0 / 9.0,
      1.0 / 9.0, 1.0 / 9.0, 1.0 / 9.0, 1.0 / 9.0,
      1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0,
  };
};

struct D3Q19 {
  static constexpr int D = 3;
  static constexpr int Q = 19;
  static constexpr const char* name = "D3Q19";
  static constexpr std::array<std::array<int, 3>, Q> c = {{
      {0, 0, 0},
      {1, 0, 0}, {-1, 0, 0},
      {0, 1, 0}, {0, -1, 0},
      {0, 0, 1}, {0, 0, -1},
      {1, 1, 0}, {-1, -1, 0},
      {1, 0, 1}, {-1, 0, -1},
      {0, 1, 1}, {0, -1, -1},
      {1, -1, 0}, {-1, 1, 0},
      {1, 0, -1}, {-1, 0, 1},
      {0, 1, -1}, {0, -1, 1},
  }};
  static constexpr std::array<double, Q> w = {
      1.0 / 3.0,
      1.0 / 18.0, 1.0 / 18.0, 1.0 / 18.0, 1.0 / 18.0, 1.0 / 18.0, 1.0 / 18.0,
      1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0,
      1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0, 1.0 / 36.0,
  };
};

// Lattice speed of sound squared, c_s^2 = 1/3, for both lattices.
inline constexpr double cs2 = 1.0 / 3.0;

constexpr int opposite(int i) { return i == 0 ? 0 : (i % 2 == 1 ? i + 1 : i - 1); }

// Compile-time self-checks of the tables: opposites are reversed velocities,
// weights sum to one, and the second moment is isotropic, sum w c c = cs2 I.
template <class L>
constexpr bool descriptor_is_consistent() {
  double wsum = 0.0;
  for (int i = 0; i < L::Q; ++i) {
    wsum += L::w[i];
    const int o = opposite(i);
    for (int a = 0; a < 3; ++a)
      if (L::c[o][a] != -L::c[i][a]) return false;
    if (L::w[o] != L::w[i]) return false;
  }
  if (wsum < 1.0 - 1e-15 || wsum > 1.0 + 1e-15) return false;
  for (int a = 0; a < L::D; ++a)
    for (int b = 0; b < L::D; ++b) {
      double m = 0.0;
      for (int i = 0; i < L::Q; ++i) m += L::w[i] * L::c[i][a] * L::c[i][b];
      const double expect = (a == b) ? cs2 : 0.0;
      if (m < expect - 1e-15 || m > expect + 1e-15) return false;
    }
  return true;
}
static_assert(descriptor_is_consistent<D2Q9>(), "D2Q9 table is inconsistent");
static_assert(descriptor_is_consistent<D3Q19>(), "D3Q19 table is inconsistent");

}  // namespace lbm
