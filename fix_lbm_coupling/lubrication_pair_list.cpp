#include "lubrication_pair_list.h"

#include <algorithm>
#include <cmath>

#include "lbm/pair_search.h"

namespace lbdem {

void LubricationPairList::update(const std::vector<PairPoint>& points, int dimension, bool renumbered)
{
  if (renumbered || builds_ == 0 || points.size() != built_at_.size() || moved_beyond_half_skin(points))
    build(points, dimension);
}

// Two particles that each moved less than skin / 2 closed their gap by less
// than the skin, so every pair now within the cut-off was listed.
bool LubricationPairList::moved_beyond_half_skin(const std::vector<PairPoint>& points) const
{
  const double limit = 0.25 * skin_ * skin_;
  for (std::size_t k = 0; k < points.size(); ++k) {
    double d2 = 0.0;
    for (std::size_t a = 0; a < 3; ++a) {
      const double d = points[k].x[a] - built_at_[k][a];
      d2 += d * d;
    }
    if (d2 > limit) return true;
  }
  return false;
}

void LubricationPairList::build(const std::vector<PairPoint>& points, int dimension)
{
  ++builds_;
  pairs_.clear();
  built_at_.resize(points.size());
  std::vector<std::array<double, 3>> centres(points.size());
  double rmax = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    built_at_[k] = centres[k] = points[k].x;
    rmax = std::max(rmax, points[k].radius);
  }
  const double reach = 2.0 * rmax + cutoff_ + skin_;
  lbm::any_pair_within(centres, reach, dimension, [&](std::size_t a, std::size_t b) {
    const PairPoint *p = &points[a], *q = &points[b];
    if (!p->owned && !q->owned) return false;
    if (p->tag == q->tag) return false;
    if (!p->owned) std::swap(p, q);
    double d2 = 0.0;
    for (int c = 0; c < dimension; ++c) d2 += (p->x[c] - q->x[c]) * (p->x[c] - q->x[c]);
    if (std::sqrt(d2) - p->radius - q->radius < cutoff_ + skin_) pairs_.emplace_back(p->atom, q->atom);
    return false;
  });
  // The bucket search may visit a pair twice; the order is the atoms', so a
  // rebuild from the same atoms gives the same sums.
  std::sort(pairs_.begin(), pairs_.end());
  pairs_.erase(std::unique(pairs_.begin(), pairs_.end()), pairs_.end());
}

}  // namespace lbdem
