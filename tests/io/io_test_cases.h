// The lattices the output tests write, shared by the writing programs:
//   channel2d  D2Q9 32 x 16 channel driven by a body force, with a square
//              post of Wall cells and a disk of particle ids; SI and lattice
//              units (Both), float64, all four datasets.
//   box3d      D3Q19 12 x 10 x 8 box, walls on the y faces, a moving lid at
//              z+, a Wall block inside; SI units, float32.
//   box3d_lu   the same box in lattice units, velocity and flag only.
// Each run is deterministic, so every rank computes the whole lattice and
// writes the block it is given.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lbm/field_writer.h"
#include "lbm/lattice.h"

namespace io_test {

struct Case {
  std::string name;
  lbm::FieldWriterConfig output;      // block left to the caller
  std::array<long, 2> steps;          // the two output steps
  int split_axis;                     // axis the 2-rank run halves
  std::unique_ptr<lbm::Lattice> lattice;
  std::vector<std::int32_t> particle_ids;  // empty unless output.particle_id
};

inline std::unique_ptr<lbm::Lattice> channel2d_lattice() {
  lbm::Config c;
  c.stencil = lbm::Stencil::D2Q9;
  c.nx = 32;
  c.ny = 16;
  c.faces = lbm::channel_y();
  c.tau = 0.8;
  c.body_force = {2e-5, 0.0, 0.0};
  c.threads = 1;
  auto lat = lbm::make_lattice(c);
  for (int y = 6; y < 10; ++y)
    for (int x = 10; x < 13; ++x) lat->set_flag(x, y, 0, lbm::CellFlag::Wall);
  lat->initialise_equilibrium(1.0, {0.0, 0.0, 0.0});
  return lat;
}

inline std::unique_ptr<lbm::Lattice> box3d_lattice() {
  lbm::Config c;
  c.stencil = lbm::Stencil::D3Q19;
  c.nx = 12;
  c.ny = 10;
  c.nz = 8;
  c.faces = lbm::channel_y();
  c.faces[4].kind = lbm::FaceBoundary::Wall;
  c.faces[5].kind = lbm::FaceBoundary::MovingWall;
  c.faces[5].velocity = {0.02, 0.005, 0.0};
  c.tau = 0.9;
  c.body_force = {1e-5, 0.0, -2e-6};
  c.threads = 1;
  auto lat = lbm::make_lattice(c);
  for (int z = 2; z < 4; ++z)
    for (int y = 3; y < 6; ++y)
      for (int x = 4; x < 7; ++x) lat->set_flag(x, y, z, lbm::CellFlag::Wall);
  lat->initialise_equilibrium(1.0, {0.0, 0.0, 0.0});
  return lat;
}

inline std::vector<Case> make_cases(const std::string& folder) {
  std::vector<Case> cases;
  {
    Case k;
    k.name = "channel2d";
    k.lattice = channel2d_lattice();
    auto& o = k.output;
    o.folder = folder;
    o.basename = k.name;
    o.lattice_size = {32, 16, 1};
    o.units = lbm::OutputUnits::Both;
    o.scale.dx = 2e-5;
    o.scale.dt = 4e-5;  // (tau - 1/2) dx^2 / (3 nu) with nu = 1e-6 m^2/s
    o.scale.rho_f = 1000.0;
    o.scale.origin = {1e-3, -5e-4, 0.0};
    o.particle_id = true;
    k.steps = {50, 100};
    k.split_axis = 0;
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 32; ++x) {
        const int dx = x - 22, dy = y - 8;
        k.particle_ids.push_back(dx * dx + dy * dy <= 9 ? 7 : -1);
      }
    cases.push_back(std::move(k));
  }
  {
    Case k;
    k.name = "box3d";
    k.lattice = box3d_lattice();
    auto& o = k.output;
    o.folder = folder;
    o.basename = k.name;
    o.lattice_size = {12, 10, 8};
    o.units = lbm::OutputUnits::SI;
    o.scale.dx = 1e-4;
    o.scale.dt = 1.3333333333333333e-3;
    o.scale.rho_f = 998.2;
    o.scale.origin = {-6e-4, 0.0, 2e-4};
    o.single_precision = true;
    k.steps = {20, 40};
    k.split_axis = 1;
    cases.push_back(std::move(k));
  }
  {
    Case k;
    k.name = "box3d_lu";
    k.lattice = box3d_lattice();
    auto& o = k.output;
    o.folder = folder;
    o.basename = k.name;
    o.lattice_size = {12, 10, 8};
    o.density = false;
    k.steps = {20, 40};
    k.split_axis = 2;
    cases.push_back(std::move(k));
  }
  return cases;
}

// The cells of `block` cut out of whole-lattice arrays.
template <class T>
std::vector<T> cut(const std::vector<T>& whole, const std::array<int, 3>& n, const lbm::LatticeBlock& b) {
  std::vector<T> out;
  out.reserve(b.cells());
  for (int z = b.offset[2]; z < b.offset[2] + b.size[2]; ++z)
    for (int y = b.offset[1]; y < b.offset[1] + b.size[1]; ++y)
      for (int x = b.offset[0]; x < b.offset[0] + b.size[0]; ++x)
        out.push_back(whole[std::size_t(x) + std::size_t(n[0]) * (std::size_t(y) + std::size_t(n[1]) * z)]);
  return out;
}

inline lbm::Fields cut(const lbm::Fields& f, const lbm::LatticeBlock& b) {
  const std::array<int, 3> n{f.nx, f.ny, f.nz};
  return {b.size[0], b.size[1], b.size[2], cut(f.rho, n, b), cut(f.ux, n, b), cut(f.uy, n, b),
          cut(f.uz, n, b)};
}

// Rank `rank` of `ranks` takes a slab along `axis` (the lattice halved for 2).
inline lbm::LatticeBlock slab(const std::array<int, 3>& n, int axis, int rank, int ranks) {
  lbm::LatticeBlock b;
  b.size = n;
  const int begin = n[axis] * rank / ranks, end = n[axis] * (rank + 1) / ranks;
  b.offset[axis] = begin;
  b.size[axis] = end - begin;
  return b;
}

}  // namespace io_test
