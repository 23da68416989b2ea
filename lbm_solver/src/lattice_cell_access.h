// Cell and field access of LatticeImpl (lattice_impl.h): equilibrium
// initialisation, one cell's populations and moments in and out, the
// interior fields, and the sums over the fluid cells (mass, momentum).
#pragma once

namespace lbm::detail {

template <class L, class R>
inline void LatticeImpl<L, R>::initialise_equilibrium(double rho, std::array<double, 3> u) {
  R g[Q];
  const R uu[3] = {R(u[0]), R(u[1]), R(u[2])};
  for (int i = 0; i < Q; ++i) g[i] = shifted_equilibrium<L, R>(i, R(rho - 1.0), uu);
  R* p = pops_.get();
  // Every slot, ghosts included, so nothing uninitialised is ever read.
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (std::int64_t n = 0; n < grid_.stride; ++n)
    for (int i = 0; i < Q; ++i) p[i * grid_.stride + n] = g[i];
  time_ = 0;
}

template <class L, class R>
inline void LatticeImpl<L, R>::set_equilibrium(int x, int y, int z, double rho, std::array<double, 3> u) {
  double f[Q];
  for (int i = 0; i < Q; ++i) f[i] = equilibrium<L>(i, rho, u.data());
  write_cell(x, y, z, f);
}

template <class L, class R>
inline CellMoments LatticeImpl<L, R>::cell_moments(int x, int y, int z) const {
  check_interior(x, y, z, "cell_moments");
  R g[Q];
  gather(grid_.index(x, y, z), g);
  return moments_of(g);
}

template <class L, class R>
inline void LatticeImpl<L, R>::read_cell(int x, int y, int z, double f[]) const {
  check_interior(x, y, z, "read_cell");
  R g[Q];
  gather(grid_.index(x, y, z), g);
  for (int i = 0; i < Q; ++i) f[i] = double(g[i]) + L::w[i];
}

template <class L, class R>
inline void LatticeImpl<L, R>::write_cell(int x, int y, int z, const double f[]) {
  check_interior(x, y, z, "write_cell");
  R g[Q];
  for (int i = 0; i < Q; ++i) g[i] = R(f[i] - L::w[i]);
  scatter(grid_.index(x, y, z), g);
}

template <class L, class R>
inline void LatticeImpl<L, R>::read_shifted_cell(int x, int y, int z, double g[]) const {
  check_interior(x, y, z, "read_shifted_cell");
  R r[Q];
  gather(grid_.index(x, y, z), r);
  for (int i = 0; i < Q; ++i) g[i] = double(r[i]);
}

template <class L, class R>
inline void LatticeImpl<L, R>::write_shifted_cell(int x, int y, int z, const double g[]) {
  check_interior(x, y, z, "write_shifted_cell");
  R r[Q];
  for (int i = 0; i < Q; ++i) r[i] = R(g[i]);
  scatter(grid_.index(x, y, z), r);
}

template <class L, class R>
inline Fields LatticeImpl<L, R>::fields() const {
  Fields out{grid_.nx, grid_.ny, grid_.nz, {}, {}, {}, {}};
  const std::size_t n = std::size_t(grid_.nx) * grid_.ny * grid_.nz;
  out.rho.assign(n, 1.0);
  out.ux.assign(n, 0.0);
  out.uy.assign(n, 0.0);
  out.uz.assign(n, 0.0);
  for (int z = 0; z < grid_.nz; ++z)
    for (int y = 0; y < grid_.ny; ++y)
      for (int x = 0; x < grid_.nx; ++x) {
        const std::int64_t c = grid_.index(x, y, z);
        if (flags_[c] != CellFlag::Fluid) continue;
        R g[Q];
        gather(c, g);
        const CellMoments m = moments_of(g);
        const std::size_t k = out.index(x, y, z);
        out.rho[k] = m.rho;
        out.ux[k] = m.u[0];
        out.uy[k] = m.u[1];
        out.uz[k] = m.u[2];
      }
  return out;
}

// The shifted populations summed apart from the rest mass (one per cell):
// their sum is small, so it keeps the digits a mass balance needs.
template <class L, class R>
inline double LatticeImpl<L, R>::total_mass() const {
  double deviation = 0.0;
  long cells = 0;
  for_each_fluid_cell([&](std::int64_t c) {
    R g[Q];
    gather(c, g);
    for (int i = 0; i < Q; ++i) deviation += double(g[i]);
    ++cells;
  });
  return double(cells) + deviation;
}

template <class L, class R>
inline void LatticeImpl<L, R>::add_uniform_density(double delta) {
  for_each_fluid_cell([&](std::int64_t c) {
    R g[Q];
    gather(c, g);
    for (int i = 0; i < Q; ++i) g[i] += R(L::w[i] * delta);
    scatter(c, g);
  });
}

template <class L, class R>
inline std::array<double, 3> LatticeImpl<L, R>::total_momentum() const {
  std::array<double, 3> p{0.0, 0.0, 0.0};
  for_each_fluid_cell([&](std::int64_t c) {
    R g[Q];
    gather(c, g);
    for (int i = 0; i < Q; ++i)
      for (int a = 0; a < 3; ++a) p[a] += L::c[i][a] * double(g[i]);
  });
  return p;
}

}  // namespace lbm::detail
