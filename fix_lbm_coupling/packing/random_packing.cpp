#include "random_packing.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace lbdem {

namespace {

// Uniform grid of buckets for neighbour search, periodic in x.
class CellList {
 public:
  // At least three buckets along x, so the periodic neighbours of a bucket
  // are distinct buckets.
  CellList(double length, double height, double cell) {
    nx_ = std::max(3, int(length / cell));
    ny_ = std::max(1, int(height / cell));
    cx_ = length / nx_;
    cy_ = height / ny_;
    heads_.resize(std::size_t(nx_) * ny_);
  }
  void build(const std::vector<Disk>& d) {
    for (auto& h : heads_) h.clear();
    for (std::size_t i = 0; i < d.size(); ++i) heads_[bucket(d[i])].push_back(int(i));
  }
  template <class F>
  void for_each_pair(F&& f) const {
    for (int by = 0; by < ny_; ++by)
      for (int bx = 0; bx < nx_; ++bx)
        for (int i : heads_[std::size_t(by) * nx_ + bx])
          for (int oy = -1; oy <= 1; ++oy) {
            const int y2 = by + oy;
            if (y2 < 0 || y2 >= ny_) continue;
            for (int ox = -1; ox <= 1; ++ox) {
              const int x2 = (bx + ox + nx_) % nx_;
              for (int j : heads_[std::size_t(y2) * nx_ + x2])
                if (j > i) f(i, j);
            }
          }
  }

 private:
  std::size_t bucket(const Disk& p) const {
    const int bx = std::min(nx_ - 1, std::max(0, int(p.x / cx_)));
    const int by = std::min(ny_ - 1, std::max(0, int(p.y / cy_)));
    return std::size_t(by) * nx_ + bx;
  }
  int nx_, ny_;
  double cx_, cy_;
  std::vector<std::vector<int>> heads_;
};

double periodic_dx(double dx, double length) {
  if (dx > 0.5 * length) return dx - length;
  if (dx < -0.5 * length) return dx + length;
  return dx;
}

}  // namespace

double smallest_gap(const std::vector<Disk>& d, double r, double length, double height) {
  double gap = height;
  for (const Disk& p : d) gap = std::min({gap, p.y - r, height - p.y - r});
  // A plain O(N^2) check, independent of the cell list it verifies; cheap
  // for the few thousand disks of a channel.
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = i + 1; j < d.size(); ++j) {
      const double dx = periodic_dx(d[j].x - d[i].x, length), dy = d[j].y - d[i].y;
      gap = std::min(gap, std::sqrt(dx * dx + dy * dy) - 2 * r);
    }
  return gap;
}

Packing pack_disks(const PackingRequest& q) {
  std::ostringstream err;
  if (!(q.radius > 0) || !(q.length > 0) || !(q.height > 2 * (q.radius + q.min_gap))) {
    err << "packing: a disk of radius " << q.radius << " with gap " << q.min_gap
        << " does not fit a channel of height " << q.height;
    throw std::runtime_error(err.str());
  }
  if (!(q.area_fraction > 0) || q.area_fraction > 0.7) {
    err << "packing: area fraction " << q.area_fraction << " must be in (0, 0.7]";
    throw std::runtime_error(err.str());
  }
  const double r = q.radius;
  const int n = int(std::lround(q.area_fraction * q.length * q.height / (M_PI * r * r)));
  std::mt19937_64 rng(q.seed);
  const double ylo = r + q.min_gap, yhi = q.height - r - q.min_gap;
  std::uniform_real_distribution<double> ux(0.0, q.length), uy(ylo, yhi);
  Packing out;
  out.radius = r;
  out.disks.resize(std::size_t(n));
  for (Disk& p : out.disks) p = {ux(rng), uy(rng)};

  // Push pairs apart to a target distance slightly above 2 r + gap, so the
  // final check has a margin.
  const double target = 2 * r + q.min_gap * 1.05;
  CellList cells(q.length, q.height, target);
  for (out.sweeps = 1; out.sweeps <= q.max_sweeps; ++out.sweeps) {
    cells.build(out.disks);
    double worst = 0.0;
    cells.for_each_pair([&](int i, int j) {
      Disk& a = out.disks[std::size_t(i)];
      Disk& b = out.disks[std::size_t(j)];
      double dx = periodic_dx(b.x - a.x, q.length), dy = b.y - a.y;
      double dist = std::sqrt(dx * dx + dy * dy);
      if (dist >= target) return;
      if (dist < 1e-12) {  // coincident centres: separate along a random direction
        const double phi = 2 * M_PI * ux(rng) / q.length;
        dx = 1e-6 * std::cos(phi);
        dy = 1e-6 * std::sin(phi);
        dist = 1e-6;
      }
      const double push = 0.5 * (target - dist) / dist;
      a.x -= dx * push;
      a.y -= dy * push;
      b.x += dx * push;
      b.y += dy * push;
      worst = std::max(worst, target - dist);
    });
    for (Disk& p : out.disks) {
      p.x = std::fmod(p.x + q.length, q.length);
      p.y = std::min(std::max(p.y, ylo), yhi);
    }
    if (worst < 0.01 * q.min_gap) break;  // still >= 1.04 min_gap apart
  }
  out.smallest_gap = smallest_gap(out.disks, r, q.length, q.height);
  if (out.sweeps > q.max_sweeps || out.smallest_gap < q.min_gap * (1 - 1e-9)) {
    err << "packing: no non-overlapping packing of " << n << " disks (area fraction "
        << q.area_fraction << ") found in " << q.max_sweeps << " sweeps; smallest gap "
        << out.smallest_gap;
    throw std::runtime_error(err.str());
  }
  out.area_fraction = n * M_PI * r * r / (q.length * q.height);
  return out;
}

}  // namespace lbdem
