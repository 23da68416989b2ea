// LatticeImpl<L, R>: storage, geometry and time loop of one lattice type and
// storage precision. The collision operator and the forcing are chosen once
// per step (a switch outside the cell loop), so each of their combinations
// runs its own compiled kernel.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <unordered_map>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "aa_kernel.h"
#include "lbm/collision.h"
#include "lbm/descriptors.h"
#include "lbm/equilibrium.h"
#include "lbm/lattice.h"
#include "link_passes.h"
#include "lbm/padded_grid.h"
#include "lbm/psm_collision.h"
#include "ghost_exchange.h"
#include "partial_cells.h"
#include "watchdog.h"

namespace lbm::detail {

struct FreeDeleter {
  void operator()(void* p) const { std::free(p); }
};

template <class L, class R>
class LatticeImpl final : public Lattice {
 public:
  static constexpr int Q = L::Q;

  explicit LatticeImpl(const Config& cfg) : cfg_(cfg), grid_(cfg.nx, cfg.ny, cfg.nz, L::D) {
    for (int i = 0; i < Q; ++i) offset_[i] = grid_.offset(L::c[i]);
    threads_ = cfg.threads;
#ifdef _OPENMP
    if (threads_ <= 0) threads_ = omp_get_max_threads();
#else
    threads_ = 1;
#endif
    const std::size_t bytes = std::size_t(grid_.stride) * Q * sizeof(R);
    void* mem = std::aligned_alloc(64, (bytes + 63) / 64 * 64);
    if (!mem) throw std::bad_alloc();
    pops_.reset(static_cast<R*>(mem));
    flags_.assign(std::size_t(grid_.cells), CellFlag::Fluid);
    partial_mask_.assign(std::size_t(grid_.cells), 0);
    exchange_ = GhostExchange(grid_, L::D, cfg_.faces, cfg_.decomposition, Q, L::c.data());
    set_body_force(cfg.body_force);
    sync_ghost_walls();
    initialise_equilibrium(1.0, {0.0, 0.0, 0.0});
  }

  const Config& config() const override { return cfg_; }
  int q() const override { return Q; }
  const std::array<int, 3>& velocity(int dir) const override { return L::c[dir]; }
  double weight(int dir) const override { return L::w[dir]; }

  std::int64_t cell_index(int x, int y, int z) const override { return grid_.index(x, y, z); }
  const PaddedGrid& grid() const override { return grid_; }
  int threads() const override { return threads_; }
  const CellFlag* flag_data() const override { return flags_.data(); }

  void set_flag(int x, int y, int z, CellFlag flag) override {
    check_interior(x, y, z, "set_flag");
    CellFlag& f = flags_[grid_.index(x, y, z)];
    if (f == flag) return;
    if (f == CellFlag::Wall || f == CellFlag::MovingWall || flag == CellFlag::Wall ||
        flag == CellFlag::MovingWall)
      walls_dirty_ = true;
    f = flag;
    mark_row_dirty(y, z);
  }
  CellFlag flag(int x, int y, int z) const override { return flags_[grid_.index(x, y, z)]; }

  void set_wall_velocity(int x, int y, int z, std::array<double, 3> u) override {
    check_interior(x, y, z, "set_wall_velocity");
    wall_velocity_[grid_.index(x, y, z)] = u;
    walls_dirty_ = true;
  }
  std::array<double, 3> wall_velocity(int x, int y, int z) const override {
    check_interior(x, y, z, "wall_velocity");
    return wall_velocity_of(grid_.index(x, y, z));
  }

  bool face_is_ghosted(int face) const override { return exchange_.ghosted(face); }
  bool mirrored(std::int64_t n) const override { return exchange_.mirrored(n); }
  void mirror_to_ghosts(int width, const std::function<void(std::int64_t, double*)>& value_of,
                        std::vector<double>& out) override {
    out.resize(std::size_t(grid_.cells) * std::size_t(width));
    exchange_.mirror_cells(width, value_of, out.data());
  }

  // Cell and field access (lattice_cell_access.h).
  void initialise_equilibrium(double rho, std::array<double, 3> u) override;
  void set_equilibrium(int x, int y, int z, double rho, std::array<double, 3> u) override;
  CellMoments cell_moments(int x, int y, int z) const override;
  void read_cell(int x, int y, int z, double f[]) const override;
  void write_cell(int x, int y, int z, const double f[]) override;
  void read_shifted_cell(int x, int y, int z, double g[]) const override;
  void write_shifted_cell(int x, int y, int z, const double g[]) override;

  void set_body_force(std::array<double, 3> force) override {
    cfg_.body_force = force;
    forced_ = force[0] != 0.0 || force[1] != 0.0 || force[2] != 0.0;
    params_.omega_plus = R(1.0 / cfg_.tau);
    params_.omega_minus = R(cfg_.collision == Collision::TRT
                                ? trt_omega_minus(1.0 / cfg_.tau, cfg_.magic)
                                : 1.0 / cfg_.tau);
    for (int a = 0; a < 3; ++a) params_.force[a] = R(force[a]);
  }

  void set_moving_links(std::vector<MovingLink>* links) override { moving_ = links; }

  // The partially saturated cells of the coming steps (lattice_partial_pass.h).
  void set_partial_cells(PartialCells* cells) override;

  void step(long n) override {
    for (long s = 0; s < n; ++s) {
      // Static walls seen through the ghost layer: a collective update
      // whenever any block changed a wall flag.
      int walls_changed = walls_dirty_ ? 1 : 0;
      if (exchange_.distributed())
        MPI_Allreduce(MPI_IN_PLACE, &walls_changed, 1, MPI_INT, MPI_LOR, exchange_.comm());
      if (walls_changed) {
        sync_ghost_walls();
        walls_dirty_ = geometry_dirty_ = all_rows_dirty_ = true;
      }
      ensure_geometry();
      using Clock = std::chrono::steady_clock;
      const Clock::time_point t0 = Clock::now();
      if (time_ % 2 == 0) run_kernel<false>();
      else run_kernel<true>();
      const Clock::time_point t_partial = Clock::now();
      if (partial_ && !partial_->empty()) {
        partial_arrays_.load(*partial_);  // single precision only
        if (time_ % 2 == 0) run_partial_kernel<false>();
        else run_partial_kernel<true>();
        partial_arrays_.store(*partial_);
      }
      const Clock::time_point t1 = Clock::now();
      if (time_ % 2 == 0) exchange_.fill_ghost_slots(pops_.get(), grid_.stride);
      else exchange_.return_ghost_slots(pops_.get(), grid_.stride);
      const Clock::time_point t2 = Clock::now();
      if (time_ % 2 == 0) link_pass<false>();
      else link_pass<true>();
      const Clock::time_point t3 = Clock::now();
      timings_.kernel += std::chrono::duration<double>(t_partial - t0).count();
      timings_.partial += std::chrono::duration<double>(t1 - t_partial).count();
      timings_.exchange += std::chrono::duration<double>(t2 - t1).count();
      timings_.links += std::chrono::duration<double>(t3 - t2).count();
      ++timings_.steps;
      ++time_;
      if (cfg_.watchdog.interval > 0 && time_ % cfg_.watchdog.interval == 0) check_stability();
    }
  }
  long time() const override { return time_; }
  const StepTimings& timings() const override { return timings_; }
  void reset_timings() override { timings_ = StepTimings{}; }
  void restore_time(long time) override {
    if (time < 0) throw std::invalid_argument("lbm::Lattice::restore_time: time " + std::to_string(time) + " is negative");
    time_ = time;
  }

  Fields fields() const override;
  double total_mass() const override;
  void add_uniform_density(double delta) override;
  std::array<double, 3> total_momentum() const override;

  long fluid_cells() const override {
    ensure_geometry();
    long n = partial_ ? long(partial_->size()) : 0;
    for (const Interval& iv : intervals_) n += iv.length;
    return n;
  }

  // The watchdog's scan (lattice_watchdog_pass.h).
  static bool worse(int kind, double value, std::int64_t cell, int other_kind, double other_value,
                    std::int64_t other_cell);
  void check_stability() const override;

 private:
  void check_interior(int x, int y, int z, const char* what) const {
    if (!grid_.interior(x, y, z)) throw_outside(what, x, y, z, grid_.nx, grid_.ny, grid_.nz);
  }

  // Populations a cell collides at the next step (shifted), parity-aware.
  void gather(std::int64_t c, R g[]) const {
    const R* p = pops_.get();
    const std::int64_t s = grid_.stride;
    if (time_ % 2 == 0)
      for (int i = 0; i < Q; ++i) g[i] = p[i * s + c];
    else
      for (int i = 0; i < Q; ++i) g[i] = p[opposite(i) * s + c - offset_[i]];
  }
  void scatter(std::int64_t c, const R g[]) {
    R* p = pops_.get();
    const std::int64_t s = grid_.stride;
    if (time_ % 2 == 0)
      for (int i = 0; i < Q; ++i) p[i * s + c] = g[i];
    else
      for (int i = 0; i < Q; ++i) p[opposite(i) * s + c - offset_[i]] = g[i];
  }

  CellMoments moments_of(const R g[]) const {
    R drho, j[3];
    shifted_moments<L, R>(g, drho, j);
    CellMoments m;
    m.rho = 1.0 + double(drho);
    for (int a = 0; a < 3; ++a) m.u[a] = (double(j[a]) + 0.5 * cfg_.body_force[a]) / m.rho;
    return m;
  }

  // Flag changes are applied lazily, at the next step or query: the fluid
  // intervals and link lists are caches of the flag field.
  void ensure_geometry() const {
    if (geometry_dirty_) const_cast<LatticeImpl*>(this)->rebuild_geometry();
  }

  // The fluid cells: the intervals' and the partially saturated ones.
  template <class F>
  void for_each_fluid_cell(F&& f) const {
    ensure_geometry();
    for (const Interval& iv : intervals_)
      for (int x = 0; x < iv.length; ++x) f(iv.start + x);
    if (partial_)
      for (const std::int64_t c : partial_->cell) f(c);
  }

  void mark_row_dirty(int y, int z) {
    geometry_dirty_ = true;
    if (all_rows_dirty_) return;
    std::uint8_t& row = dirty_rows_[std::size_t(y + grid_.ny * z)];
    if (!row) changed_rows_.push_back(y + grid_.ny * z);
    row = 1;
  }

  // Calls run(Coll{}) with the collision policy of the configuration: the
  // one run-time choice per step, outside the cell loops.
  template <class Run>
  void with_collision(Run&& run) {
    if (cfg_.collision == Collision::BGK) {
      if (forced_) run(BGK<L, R, true>{});
      else run(BGK<L, R, false>{});
    } else {
      if (forced_) run(TRT<L, R, true>{});
      else run(TRT<L, R, false>{});
    }
  }
  template <bool Odd>
  void run_kernel() {
    with_collision([this](auto coll) { kernel<decltype(coll), Odd>(); });
  }
  template <bool Odd>
  void run_partial_kernel() {
    with_collision([this](auto coll) { partial_kernel<decltype(coll), Odd>(); });
  }
  template <class Coll, bool Odd>
  void partial_kernel() {
    aa_partial_runs<L, R, PartiallySaturated<L, R, Coll>, Odd>(pops_.get(), grid_.stride, offset_,
                                                               partial_arrays_.runs(), params_,
                                                               partial_arrays_.view(*partial_), threads_);
  }
  template <class Coll, bool Odd>
  void kernel() {
    aa_stream_collide<L, R, Coll, Odd>(pops_.get(), grid_.stride, offset_, intervals_, params_,
                                       threads_);
  }

  template <bool AfterOdd>
  void link_pass() {
    R* p = pops_.get();
    const std::int64_t s = grid_.stride;
    const std::int64_t n_static = std::int64_t(wall_links_.size());
#pragma omp parallel for schedule(static) num_threads(threads_) if (n_static > 4096)
    for (std::int64_t k = 0; k < n_static; ++k) {
      const StaticLink& l = wall_links_[k];
      if (flags_[l.cell] != CellFlag::Fluid) continue;
      bounce_link<L, R, AfterOdd>(p, s, offset_, l.cell, l.dir, l.correction);
    }
    if (!moving_) return;
    for (MovingLink& l : *moving_) {
      const double corr = moving_surface_correction<L>(l.dir, l.velocity.data());
      if (l.q == 0.5) {
        const R out = bounce_link<L, R, AfterOdd>(p, s, offset_, l.cell, l.dir, corr);
        l.f_out = double(out) + L::w[l.dir];
        l.f_in = double(out + R(corr)) + L::w[l.dir];  // as stored
      } else {
        const std::array<R, 2> g = interpolated_link<L, R, AfterOdd>(p, s, offset_, l, corr);
        l.f_out = double(g[0]) + L::w[l.dir];
        l.f_in = double(g[1]) + L::w[l.dir];
      }
    }
  }

  // Geometry from the flags: ghost walls, fluid intervals, static wall
  // links (lattice_geometry_pass.h).
  void sync_ghost_walls();
  void rebuild_geometry();
  static int end_of_fluid_run(const CellFlag* row, const std::uint8_t* partial, int x, int n);
  void rebuild_wall_links();
  std::array<double, 3> wall_velocity_of(std::int64_t t) const;

  Config cfg_;
  PaddedGrid grid_;
  std::int64_t offset_[Q];
  int threads_ = 1;
  std::unique_ptr<R[], FreeDeleter> pops_;
  std::vector<CellFlag> flags_;
  std::unordered_map<std::int64_t, std::array<double, 3>> wall_velocity_;
  std::unordered_map<std::int64_t, std::array<double, 3>> ghost_wall_velocity_;
  GhostExchange exchange_;
  // The fluid intervals, row after row (row = y + ny z): those of row r are
  // intervals_[row_intervals_[r]] to intervals_[row_intervals_[r + 1] - 1].
  // A flag change marks its row; the next rebuild scans the marked rows
  // only (or all, after a wall change or at the start).
  std::vector<Interval> intervals_, next_intervals_;
  std::vector<std::size_t> row_intervals_, next_row_intervals_;
  std::vector<std::uint8_t> dirty_rows_;
  std::vector<int> changed_rows_;
  bool all_rows_dirty_ = true;
  std::vector<StaticLink> wall_links_;
  std::vector<MovingLink>* moving_ = nullptr;
  PartialCells* partial_ = nullptr;
  std::vector<std::uint8_t> partial_mask_;  // 1 for the cells of *partial_
  std::vector<std::int64_t> partial_marked_;
  PartialCellArrays<R> partial_arrays_;
  CollisionParams<R> params_{};
  bool forced_ = false;
  bool geometry_dirty_ = true;
  bool walls_dirty_ = true;
  long time_ = 0;
  StepTimings timings_;
};

}  // namespace lbm::detail

#include "lattice_cell_access.h"
#include "lattice_geometry_pass.h"
#include "lattice_partial_pass.h"
#include "lattice_watchdog_pass.h"
