// The LAMMPS (2022) side of engine/engine.h, and fix lb/mbb's communication
// callbacks as LAMMPS names and counts them.
#include <stdexcept>
#include <string>

#include "engine/engine.h"
#include "error.h"
#include "fix_lb_mbb.h"
#include "modify.h"
#include "text_format.h"

namespace lbdem::engine {

const char *name() { return "LAMMPS"; }

void stop_all_ranks(LAMMPS_NS::LAMMPS *lmp, const std::string &text)
{
  lmp->error->all(FLERR, text);
  throw std::logic_error("unreachable: error->all() returned");
}

void stop_from_one_rank(LAMMPS_NS::LAMMPS *lmp, const std::string &text)
{
  lmp->error->one(FLERR, text);
  throw std::logic_error("unreachable: error->one() returned");
}

void warn(LAMMPS_NS::LAMMPS *lmp, const std::string &text) { lmp->error->warning(FLERR, text); }

// FixGravity hands out its acceleration vector by name (its header is not
// installed); gravity/omp and the like are the same fix.
std::array<double, 3> deck_gravity(LAMMPS_NS::LAMMPS *lmp, std::string &ids)
{
  std::array<double, 3> total{0.0, 0.0, 0.0};
  LAMMPS_NS::Modify &modify = *lmp->modify;
  for (int i = 0; i < modify.nfix; ++i) {
    const std::string style = modify.fix[i]->style;
    if (style != "gravity" && style.rfind("gravity/", 0) != 0) continue;
    int dim = 0;
    const auto *g = static_cast<const double *>(modify.fix[i]->extract("gvec", dim));
    if (!g) continue;
    for (std::size_t a = 0; a < 3; ++a) total[a] += g[a];
    ids += std::string(ids.empty() ? "" : ", ") + modify.fix[i]->id;
  }
  return total;
}

// pair granular keeps its coefficients to itself (no extract()), and
// LAMMPS has no per-type material properties: the deck says it to the fix.
std::optional<HertzMaterial> deck_material(LAMMPS_NS::LAMMPS *, int) { return std::nullopt; }

const char *material_hint()
{
  return "under LAMMPS the keyword contact_material E nu, the values of pair granular's hertz/material";
}

std::string ghost_cutoff_command(double cutoff) { return format("comm_modify vel yes cutoff %g", cutoff); }

}  // namespace lbdem::engine

namespace LAMMPS_NS {

// LAMMPS' Comm takes the number of values in all from the packers.
int FixLbMbb::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  return n * pack_ghost_state(n, list, buf);
}
void FixLbMbb::unpack_forward_comm(int n, int first, double *buf) { unpack_ghost_state(n, first, buf); }
int FixLbMbb::pack_reverse_comm(int n, int first, double *buf) { return n * pack_ghost_loads(n, first, buf); }
void FixLbMbb::unpack_reverse_comm(int n, int *list, double *buf) { unpack_ghost_loads(n, list, buf); }

}  // namespace LAMMPS_NS
