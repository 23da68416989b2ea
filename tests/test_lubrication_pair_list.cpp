// The fix's own list of lubrication pairs (lubrication_pair_list.h) against
// all pairs, for random disks and spheres, owned and ghost:
//  - every pair within the cut-off is listed, at the build and after the
//    points moved less than half the skin (the list is kept), and after they
//    moved more (it is rebuilt);
//  - each pair once, the owned atom first, no ghost-ghost pair, no atom with
//    its own image;
//  - the list is rebuilt exactly when it must be (moved beyond half the
//    skin, renumbered) and kept otherwise.
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "check.h"
#include "lubrication_pair_list.h"

using namespace lbdem_test;
using lbdem::PairPoint;

namespace {

const double cutoff = 0.4, skin = 0.4;

// Pairs within the cut-off, by brute force, as the list must hold them.
std::set<std::pair<int, int>> close_pairs(const std::vector<PairPoint>& p, int dim) {
  std::set<std::pair<int, int>> out;
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = a + 1; b < p.size(); ++b) {
      if (!p[a].owned && !p[b].owned) continue;
      if (p[a].tag == p[b].tag) continue;
      double d2 = 0.0;
      for (int c = 0; c < dim; ++c) d2 += (p[a].x[c] - p[b].x[c]) * (p[a].x[c] - p[b].x[c]);
      if (std::sqrt(d2) - p[a].radius - p[b].radius >= cutoff) continue;
      const PairPoint &i = p[a].owned ? p[a] : p[b], &j = p[a].owned ? p[b] : p[a];
      out.insert({i.atom, j.atom});
    }
  return out;
}

bool all_listed(const lbdem::LubricationPairList& list, const std::vector<PairPoint>& p, int dim) {
  const std::set<std::pair<int, int>> listed(list.pairs().begin(), list.pairs().end());
  for (const auto& pair : close_pairs(p, dim))
    if (!listed.count(pair)) return false;
  return true;
}

bool well_formed(const lbdem::LubricationPairList& list, const std::vector<PairPoint>& p) {
  std::set<std::pair<int, int>> seen;
  for (const auto& [i, j] : list.pairs()) {
    if (!seen.insert({std::min(i, j), std::max(i, j)}).second) return false;  // twice
    if (!p[std::size_t(i)].owned) return false;                               // owner first
    if (p[std::size_t(i)].tag == p[std::size_t(j)].tag) return false;          // own image
  }
  return true;
}

}  // namespace

int main() {
  std::mt19937 rng(7);
  for (int dim : {2, 3}) {
    std::uniform_real_distribution<double> pos(0.0, 12.0), jitter(-1.0, 1.0);
    std::vector<PairPoint> p;
    for (int k = 0; k < 120; ++k) {
      PairPoint q;
      q.x = {pos(rng), pos(rng), dim == 3 ? pos(rng) : 0.0};
      q.radius = 0.5;
      q.atom = k;
      q.owned = k < 90;              // the last 30 are ghosts
      q.tag = k < 100 ? k : k - 100;  // ghosts 100-119 are images of atoms 0-19
      p.push_back(q);
    }
    lbdem::LubricationPairList list(cutoff, skin);
    list.update(p, dim, false);
    const std::string d = dim == 2 ? "2D" : "3D";
    check_true(d + ": every pair within the cut-off is listed at the build", all_listed(list, p, dim));
    check_true(d + ": each pair once, owner first, no ghost pair, no own image", well_formed(list, p));
    check_true(d + ": the random points have close pairs", !close_pairs(p, dim).empty());

    // Moves below half the skin: the list is kept and still complete.
    for (PairPoint& q : p)
      for (int c = 0; c < dim; ++c) q.x[std::size_t(c)] += 0.49 * skin / std::sqrt(double(dim)) * jitter(rng);
    list.update(p, dim, false);
    check_true(d + ": moves below half the skin keep the list", list.builds() == 1);
    check_true(d + ": the kept list still holds every close pair", all_listed(list, p, dim));

    // One point moves more than half the skin: rebuilt, complete.
    p[5].x[0] += 0.6 * skin;
    list.update(p, dim, false);
    check_true(d + ": a move beyond half the skin rebuilds the list", list.builds() == 2);
    check_true(d + ": the rebuilt list holds every close pair", all_listed(list, p, dim));

    // The engine renumbered its atoms: rebuilt even without a move.
    list.update(p, dim, true);
    check_true(d + ": renumbered atoms rebuild the list", list.builds() == 3);
  }
  return summary();
}
