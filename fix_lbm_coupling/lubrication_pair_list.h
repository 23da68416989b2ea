// The particle pairs the lubrication acts on, found by the fix itself so
// that neither engine's neighbour request (their APIs differ, and
// LAMMPS' packaged headers lack it) is needed: a Verlet list of the pairs
// whose gap lies below the lubrication cut-off plus a skin, kept while no
// particle has moved more than half the skin since it was built and the
// engine has not renumbered its atoms (reneighbouring, migration).
//
// Points are the group's owned atoms, then its ghosts. A pair of two owned
// atoms is listed once, a pair of an owned atom and a ghost once from the
// owner (as a "Newton off" list: the ghost's owner lists it too), two
// ghosts never, and never an atom with its own periodic image.
// Pure C++ (SI units), tested without an engine.
#pragma once

#include <array>
#include <utility>
#include <vector>

namespace lbdem {

struct PairPoint {
  std::array<double, 3> x;  // [m]
  double radius;            // [m]
  long tag;                 // the engine's atom tag (an image shares its atom's)
  int atom;                 // the engine's atom index, reported in pairs()
  bool owned;
};

class LubricationPairList {
 public:
  LubricationPairList(double cutoff, double skin) : cutoff_(cutoff), skin_(skin) {}

  // Brings the list up to date for these points (same order as the last
  // call unless `renumbered`); rebuilds only when needed.
  void update(const std::vector<PairPoint>& points, int dimension, bool renumbered);

  // (atom i, atom j), i owned; a candidate only: the caller applies the cut-off.
  const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }
  long builds() const { return builds_; }

 private:
  bool moved_beyond_half_skin(const std::vector<PairPoint>& points) const;
  void build(const std::vector<PairPoint>& points, int dimension);

  double cutoff_, skin_;
  std::vector<std::array<double, 3>> built_at_;  // positions at the last build
  std::vector<std::pair<int, int>> pairs_;
  long builds_ = 0;
};

}  // namespace lbdem
