// fix lb/mbb: checks of the deck and of every LBM step that stop a run
// which would otherwise end silently wrong.
//
// Particles must not vanish: the engine may drop an atom that leaves a
// non-periodic box (one started overlapping a wall or another particle is
// shot out by the contact force; so is one in a blow-up) and runs on with
// the rest. The fix counts its group every LBM step (one integer sum) and
// stops, naming the lost atoms and where they were last seen; and it
// refuses particles that overlap a lattice wall or each other when the
// first run starts. The fluid's gravity must be the deck's fix gravity.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "engine/engine.h"
#include "fix_lb_mbb.h"
#include "modify.h"
#include "group.h"
#include "lbm/pair_search.h"
#include "text_format.h"

using namespace LAMMPS_NS;
using lbdem::format;

namespace {
// Overlaps below this fraction of the smaller radius are contacts the deck
// may mean (a settled bed); larger ones are placement mistakes.
constexpr double overlap_tolerance = 0.01;
}  // namespace

long FixLbMbb::global_group_count() const
{
  long n = 0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) ++n;
  MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_LONG, MPI_SUM, world);
  return n;
}

void FixLbMbb::remember_group_atoms()
{
  last_seen_.clear();
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit)
      last_seen_.push_back({long(atom->tag[i]), {atom->x[i][0], atom->x[i][1], atom->x[i][2]}});
}

// Every LBM step, before the mapping: the group's atom count against the
// run's start. On a loss, every rank names the atoms it saw at the last
// LBM step that no rank has now.
void FixLbMbb::check_no_atoms_lost()
{
  const long now = global_group_count();
  if (now >= group_atoms_) {
    group_atoms_ = now;  // atoms may be added (fix insert): the count follows
    remember_group_atoms();
    return;
  }
  std::vector<int> mine;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & groupbit) mine.push_back(int(atom->tag[i]));
  int count = int(mine.size());
  std::vector<int> counts(std::size_t(comm->nprocs)), offsets(std::size_t(comm->nprocs), 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int r = 1; r < comm->nprocs; ++r) offsets[std::size_t(r)] = offsets[std::size_t(r - 1)] + counts[std::size_t(r - 1)];
  std::vector<int> all(std::size_t(offsets.back() + counts.back()));
  MPI_Allgatherv(mine.data(), count, MPI_INT, all.data(), counts.data(), offsets.data(), MPI_INT, world);
  std::sort(all.begin(), all.end());
  std::string lost;
  int named = 0;
  for (const SeenAtom &a : last_seen_)
    if (!std::binary_search(all.begin(), all.end(), int(a.tag)) && named++ < 5)
      lost += format(" atom %ld last at (%g, %g, %g) m;", a.tag, a.x[0], a.x[1], a.x[2]);
  // Each rank names its own; one message from whichever rank has any.
  int has = lost.empty() ? 0 : 1, any = 0;
  MPI_Allreduce(&has, &any, 1, MPI_INT, MPI_MAX, world);
  const std::string text =
      format("%ld of the %ld atoms of group %s were lost between LBM steps %ld and %ld (%s drops atoms "
             "that leave the box: started overlapping a wall or another particle, too fast for the DEM step, "
             "or a blow-up):%s",
             group_atoms_ - now, group_atoms_, group->names[igroup], lattice_->time() - 1, lattice_->time(),
             lbdem::engine::name(),
             lost.empty() ? " (seen last on another rank)" : lost.c_str());
  if (has) fail_here(text);  // stops every rank
  if (any) MPI_Barrier(world);  // until the rank that names them has stopped the run
  fail(text);                   // none saw them at the last LBM step
}

// At the first run's set-up: no particle may overlap a lattice wall or
// another particle (owned and ghost atoms, so periodic images count).
void FixLbMbb::check_start_overlaps() const
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double **x = atom->x;
  double *radius = atom->radius;
  for (int i = 0; i < nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    for (const lbdem::WallPlane &w : walls_) {
      const double gap = (x[i][w.axis] - w.offset) * w.normal - radius[i];
      if (gap < -overlap_tolerance * radius[i])
        fail_here(format("atom %ld (radius %g m) at (%g, %g, %g) m overlaps the wall at %c = %g m by %g m: "
                         "place it at least its radius from the wall",
                         long(atom->tag[i]), radius[i], x[i][0], x[i][1], x[i][2], "xyz"[w.axis], w.offset,
                         -gap));
    }
  }
  std::vector<std::array<double, 3>> centres;
  std::vector<int> index;
  double rmax = 0.0;
  for (int i = 0; i < nall; ++i)
    if (atom->mask[i] & groupbit) {
      centres.push_back({x[i][0], x[i][1], x[i][2]});
      index.push_back(i);
      rmax = std::max(rmax, radius[i]);
    }
  lbm::any_pair_within(centres, 2.0 * rmax, geometry_.dimension, [&](std::size_t a, std::size_t b) {
    const int i = index[a], j = index[b];
    if (i >= nlocal && j >= nlocal) return false;  // the owners' ranks judge
    if (atom->tag[i] == atom->tag[j]) return false;  // a particle and its own periodic image
    double d2 = 0.0;
    for (int k = 0; k < geometry_.dimension; ++k) d2 += (x[i][k] - x[j][k]) * (x[i][k] - x[j][k]);
    const double overlap = radius[i] + radius[j] - std::sqrt(d2);
    if (overlap > overlap_tolerance * std::min(radius[i], radius[j]))
      fail_here(format("atoms %ld and %ld overlap by %g m at the start (radii %g and %g m, centres (%g, %g, %g) "
                       "and (%g, %g, %g) m): %s would shoot them apart; place them apart",
                       long(atom->tag[i]), long(atom->tag[j]), overlap, radius[i], radius[j], x[i][0], x[i][1],
                       x[i][2], x[j][0], x[j][1], x[j][2], lbdem::engine::name()));
    return false;
  });
}

// The `gravity` keyword says what the deck's fix gravity applies to the
// particles, so that the fluid can match it (buoyancy, the fluid's weight):
// without it, or with another value, the particles would settle through a
// fluid that pushes back wrongly.
void FixLbMbb::check_gravity_matches_deck() const
{
  std::string ids;
  const std::array<double, 3> deck = lbdem::engine::deck_gravity(lmp, ids);
  const std::array<double, 3> &mine = options_.gravity;
  double scale = 0.0, diff = 0.0;
  for (std::size_t a = 0; a < 3; ++a) {
    scale = std::max({scale, std::fabs(deck[a]), std::fabs(mine[a])});
    diff = std::max(diff, std::fabs(deck[a] - mine[a]));
  }
  if (diff <= 1e-9 * scale) return;
  if (ids.empty())
    fail(format("gravity (%g, %g, %g) m/s^2, but the deck has no fix gravity: the particles would get "
                "buoyancy without weight; add 'fix ID group gravity ...' or drop the keyword",
                mine[0], mine[1], mine[2]));
  fail(format("the deck's fix gravity (%s) applies (%g, %g, %g) m/s^2 to the particles, but fix lb/mbb has "
              "gravity (%g, %g, %g): give 'gravity %g %g %g' so that the fluid matches it",
              ids.c_str(), deck[0], deck[1], deck[2], mine[0], mine[1], mine[2], deck[0], deck[1], deck[2]));
}
