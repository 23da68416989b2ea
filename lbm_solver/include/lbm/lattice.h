// lbm_solver public API: a lattice Boltzmann fluid on a regular grid that a
// program can drive without any particle engine.
//
//   lbm::Config cfg;
//   cfg.stencil = lbm::Stencil::D2Q9;
//   cfg.nx = 10; cfg.ny = 101;                   // 101 fluid rows
//   cfg.faces = lbm::channel_y();                // periodic x, walls at y faces
//   cfg.tau = 1.1; cfg.body_force = {1e-6, 0, 0};
//   auto lat = lbm::make_lattice(cfg);
//   lat->initialise_equilibrium(1.0, {0, 0, 0});
//   lat->step(20000);
//   lbm::Fields f = lat->fields();              // rho, u per cell
//
// Coordinates (x, y, z) are interior cell indices, 0 <= x < nx; cell centres
// sit at x + 1/2 in lattice units. Boundaries are half-way bounce-back: a wall
// face lies on the box face, so a channel of height ny has ny fluid rows.
//
// Moving boundaries (particles): flag the covered cells Obstacle, hand the
// boundary links of the coming step to set_moving_links(), step, then read
// each link's outgoing population (MovingLink::f_out) to compute the
// momentum exchange (see momentum_exchange.h). Or, with partially saturated
// cells, leave every cell fluid and hand the cells particles overlap to
// set_partial_cells() (PartialCells). Cell flag changes and
// populations of single cells (for refilling uncovered cells) are exposed
// through set_flag(), cell_moments(), read_cell() and write_cell().
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "lbm/decomposition.h"
#include "lbm/padded_grid.h"

namespace lbm {

// Lattice kinematic viscosity of the relaxation time tau (BGK, and TRT's
// symmetric rate), nu = c_s^2 (tau - 1/2) with c_s^2 = 1/3, and its inverse.
inline constexpr double viscosity_of_tau(double tau) { return (tau - 0.5) / 3.0; }
inline constexpr double tau_of_viscosity(double nu) { return 0.5 + 3.0 * nu; }

enum class Stencil { D2Q9, D3Q19 };
enum class Collision { BGK, TRT };
enum class Precision { Double, Single };

// Cell kinds. Fluid cells collide and stream. Wall and MovingWall cells are
// static solid cells whose links the lattice finds itself. Obstacle cells are
// solid cells whose links the caller supplies each step (moving particles).
enum class CellFlag : std::uint8_t { Fluid = 0, Wall = 1, MovingWall = 2, Obstacle = 3 };

struct FaceBoundary {
  enum Kind { Periodic, Wall, MovingWall };
  Kind kind = Periodic;
  std::array<double, 3> velocity{0.0, 0.0, 0.0};  // for MovingWall, lattice units
};

// Faces in the order x-, x+, y-, y+, z-, z+. Under MPI (decomposition.h)
// they are the faces of the whole grid.
using Faces = std::array<FaceBoundary, 6>;
Faces all_periodic();
Faces channel_y();  // periodic in x and z, walls on both y faces

struct WatchdogConfig {
  int interval = 100;        // check every `interval` steps; 0 disables
  double mach_limit = 0.5;   // |u| / c_s above this is a failure
};

struct Config {
  Stencil stencil = Stencil::D2Q9;
  int nx = 1, ny = 1, nz = 1;  // nz must be 1 for D2Q9
  Faces faces = all_periodic();
  double tau = 1.0;  // relaxation time; nu = (tau - 1/2) / 3
  Collision collision = Collision::BGK;
  double magic = 3.0 / 16.0;  // TRT magic parameter Lambda
  std::array<double, 3> body_force{0.0, 0.0, 0.0};  // force density, lattice units
  Precision precision = Precision::Double;
  int threads = 0;  // OpenMP threads for the fluid loops; 0 = runtime default
  WatchdogConfig watchdog;
  Decomposition decomposition;  // default: one block, the whole grid, no MPI
};

// Thrown by the watchdog: the step, the cell (global coordinates) and the
// offending quantity.
struct StabilityError : std::runtime_error {
  long step;
  int x, y, z;
  std::string quantity;
  double value;
  StabilityError(long step, int x, int y, int z, std::string quantity, double value,
                 const std::string& message)
      : std::runtime_error(message), step(step), x(x), y(y), z(z),
        quantity(std::move(quantity)), value(value) {}
};

// A boundary link of a moving body: fluid cell `cell` (from cell_index()),
// direction `dir` pointing into the solid cell, and the velocity of the body
// surface at the link. After step(), f_out holds the post-collision
// population that left the fluid cell along the link and f_in the one that
// came back: f_out + bounce_back_correction(dir, velocity) for the half-way
// wall (q = 1/2). With q != 1/2 the surface crosses the link at the fraction
// q of it from the fluid cell's centre, and the returning population is
// interpolated (linear interpolated bounce-back, Bouzidi, Firdaouss &
// Lallemand 2001): for q < 1/2 from this cell's and the cell behind it
// (`behind`, the padded index of cell - c_dir, a fluid cell of the interior
// or, across a periodic or rank face, of the ghost layer; -1 when it is
// solid: then half-way), for q >= 1/2 from this cell's two opposite
// populations.
struct MovingLink {
  std::int64_t cell;
  int dir;
  std::array<double, 3> velocity;
  double f_out = 0.0;
  double f_in = 0.0;
  double q = 0.5;
  std::int64_t behind = -1;
};

// The partially saturated cells of a step (Noble & Torczynski 1998), as
// arrays with one entry per cell: fluid cells that particles cover in part.
// The lattice collides them with the blended operator of psm_collision.h
// instead of the fluid's own, from the particles' weights summed over the
// particles s sharing the cell, B = sum_s B_s (0 < B <= 1), and their
// velocities u_s at the cell centre through the first two moments
// sum_s B_s u_s and sum_s B_s u_s u_s, which is all the solid term needs.
// After step() rho and momentum hold each cell's density and momentum before
// the collision, from which the coupling takes each particle's share of the
// force, B_s (sum_i f_i c_i - rho u_s) (psm_coupling.h). Arrays, so that the
// kernel reads and writes them with unit stride, as the coupling fills them.
struct PartialCells {
  std::vector<std::int64_t> cell;  // padded index of an interior fluid cell
  std::vector<double> solid;       // B
  std::array<std::vector<double>, 3> solid_velocity;   // sum_s B_s u_s
  std::array<std::vector<double>, 6> solid_velocity2;  // sum_s B_s u_s u_s: xx yy zz xy xz yz
  std::vector<double> rho;                             // out
  std::array<std::vector<double>, 3> momentum;         // out: sum_i f_i c_i
  std::size_t size() const { return cell.size(); }
  bool empty() const { return cell.empty(); }
  // The value arrays as long as `cell`, zero (rho 1).
  void fit_values() {
    const std::size_t n = cell.size();
    solid.assign(n, 0.0);
    for (auto& v : solid_velocity) v.assign(n, 0.0);
    for (auto& v : solid_velocity2) v.assign(n, 0.0);
    rho.assign(n, 1.0);
    for (auto& v : momentum) v.assign(n, 0.0);
  }
};

// Macroscopic fields of the interior cells, index x + nx * (y + ny * z).
// Solid cells report rho = 1 and u = 0.
struct Fields {
  int nx, ny, nz;
  std::vector<double> rho;
  std::vector<double> ux, uy, uz;
  std::size_t index(int x, int y, int z = 0) const {
    return std::size_t(x) + std::size_t(nx) * (std::size_t(y) + std::size_t(ny) * std::size_t(z));
  }
};

// Wall-clock seconds step() has spent in each of its parts since the lattice
// was made (or reset_timings()): the collide-stream kernel, the ghost
// exchange (periodic faces and, under MPI, messages to neighbouring blocks,
// including the wait for them) and the wall and particle link passes.
// The partially saturated cells' collision is counted apart (`partial`).
struct StepTimings {
  double kernel = 0.0, exchange = 0.0, links = 0.0, partial = 0.0;
  long steps = 0;
};

struct CellMoments {
  double rho;
  std::array<double, 3> u;  // includes the half-force correction
};

class Lattice {
 public:
  virtual ~Lattice() = default;

  virtual const Config& config() const = 0;
  virtual int q() const = 0;
  virtual const std::array<int, 3>& velocity(int dir) const = 0;
  virtual double weight(int dir) const = 0;

  // Geometry.
  virtual std::int64_t cell_index(int x, int y, int z = 0) const = 0;
  // The padded grid behind cell_index() (ghost coordinates -1 and n allowed)
  // and the flag of every padded cell, for loops that visit many cells.
  virtual const PaddedGrid& grid() const = 0;
  // OpenMP threads the lattice's loops use (1 in a build without OpenMP).
  virtual int threads() const = 0;
  virtual const CellFlag* flag_data() const = 0;
  virtual void set_flag(int x, int y, int z, CellFlag flag) = 0;
  virtual CellFlag flag(int x, int y, int z = 0) const = 0;
  // Velocity of a MovingWall cell (lattice units); wall_velocity() is zero
  // for a cell never given one.
  virtual void set_wall_velocity(int x, int y, int z, std::array<double, 3> u) = 0;
  virtual std::array<double, 3> wall_velocity(int x, int y, int z = 0) const = 0;
  // Whether the ghost layer beyond face `face` (order of Faces) mirrors
  // fluid cells (a periodic face or, under MPI, a neighbouring block) rather
  // than being a wall.
  virtual bool face_is_ghosted(int face) const = 0;
  // Whether padded cell n is a ghost cell mirroring an interior cell.
  virtual bool mirrored(std::int64_t n) const = 0;
  // For every mirrored ghost g: out[g * width + j], j < width, = the values
  // value_of(image, v) writes to v[] at g's image (padded index of the image
  // in its own block). `out` has grid().cells * width entries; others are
  // left alone. Collective under MPI.
  virtual void mirror_to_ghosts(int width, const std::function<void(std::int64_t, double*)>& value_of,
                                std::vector<double>& out) = 0;

  // State.
  virtual void initialise_equilibrium(double rho, std::array<double, 3> u) = 0;
  virtual void set_equilibrium(int x, int y, int z, double rho, std::array<double, 3> u) = 0;
  virtual CellMoments cell_moments(int x, int y, int z = 0) const = 0;
  // Populations f_i (unshifted) a cell will collide next step.
  virtual void read_cell(int x, int y, int z, double f[]) const = 0;
  virtual void write_cell(int x, int y, int z, const double f[]) = 0;
  // The same populations as stored, shifted by the rest weights (f_i - w_i):
  // exact in either precision, so a checkpoint restores the lattice bit for bit.
  virtual void read_shifted_cell(int x, int y, int z, double g[]) const = 0;
  virtual void write_shifted_cell(int x, int y, int z, const double g[]) = 0;
  virtual void set_body_force(std::array<double, 3> force) = 0;

  // Time stepping.
  virtual void set_moving_links(std::vector<MovingLink>* links) = 0;
  // The partially saturated cells of the coming steps (nullptr: none), each
  // cell once. They leave the fluid intervals and are collided from the
  // arrays; they stay Fluid for everything else (walls, fields, mass). The
  // arrays are read and written by every step() until they are replaced;
  // their values may change between steps, their cells only through
  // another call.
  virtual void set_partial_cells(PartialCells* cells) = 0;
  virtual void step(long n = 1) = 0;
  virtual long time() const = 0;
  virtual const StepTimings& timings() const = 0;
  virtual void reset_timings() = 0;
  // Sets the step count, for a restart. The AA pattern keeps a cell's
  // populations in different slots on even and odd steps, and read_cell /
  // write_cell follow time(): restore the time first, then the cells.
  virtual void restore_time(long time) = 0;

  // Output and diagnostics.
  virtual Fields fields() const = 0;
  virtual double total_mass() const = 0;
  // Adds the density delta, at rest (w_i delta per population: mass, no
  // momentum), to every fluid cell of this block.
  virtual void add_uniform_density(double delta) = 0;
  virtual std::array<double, 3> total_momentum() const = 0;  // sum_i f_i c_i
  virtual long fluid_cells() const = 0;
  // Runs the watchdog check now (also run every watchdog.interval steps).
  virtual void check_stability() const = 0;
};

std::unique_ptr<Lattice> make_lattice(const Config& config);

// The correction a moving surface adds to a bounced population:
// f_opp(i) = f_i^* - 2 w_i rho_0 (c_i . u_b) / c_s^2, rho_0 = 1.
double bounce_back_correction(const Lattice& lattice, int dir, const std::array<double, 3>& u_b);

const char* to_string(Stencil s);
const char* to_string(Collision c);
const char* to_string(Precision p);

}  // namespace lbm
