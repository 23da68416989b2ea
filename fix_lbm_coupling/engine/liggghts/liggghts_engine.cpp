// The LIGGGHTS 3.8 side of engine/engine.h, and fix lb/mbb's communication
// callbacks as LIGGGHTS names and counts them.
#include <stdexcept>
#include <string>

#include "engine/engine.h"
#include "error.h"
#include "atom.h"
#include "fix_gravity.h"
#include "fix_lb_mbb.h"
#include "fix_property_global.h"
#include "modify.h"
#include "text_format.h"

namespace lbdem::engine {

const char *name() { return "LIGGGHTS"; }

void stop_all_ranks(LAMMPS_NS::LAMMPS *lmp, const std::string &text)
{
  lmp->error->all(FLERR, text.c_str());
  throw std::logic_error("unreachable: error->all() returned");
}

void stop_from_one_rank(LAMMPS_NS::LAMMPS *lmp, const std::string &text)
{
  lmp->error->one(FLERR, text.c_str());
  throw std::logic_error("unreachable: error->one() returned");
}

void warn(LAMMPS_NS::LAMMPS *lmp, const std::string &text) { lmp->error->warning(FLERR, text.c_str()); }

std::array<double, 3> deck_gravity(LAMMPS_NS::LAMMPS *lmp, std::string &ids)
{
  std::array<double, 3> total{0.0, 0.0, 0.0};
  LAMMPS_NS::Modify &modify = *lmp->modify;
  for (int i = 0; i < modify.nfix; ++i) {
    if (std::string(modify.fix[i]->style) != "gravity") continue;
    double g[3] = {0.0, 0.0, 0.0};
    static_cast<LAMMPS_NS::FixGravity *>(modify.fix[i])->get_gravity(g);
    for (std::size_t a = 0; a < 3; ++a) total[a] += g[a];
    ids += std::string(ids.empty() ? "" : ", ") + modify.fix[i]->id;
  }
  return total;
}

// LIGGGHTS' granular models read the material from per-type global
// properties; the fix reads the same ones.
std::optional<HertzMaterial> deck_material(LAMMPS_NS::LAMMPS *lmp, int type)
{
  LAMMPS_NS::Modify &modify = *lmp->modify;
  const int types = lmp->atom->ntypes;
  auto *E = static_cast<LAMMPS_NS::FixPropertyGlobal *>(
      modify.find_fix_property("youngsModulus", "property/global", "peratomtype", types, 0, "lb/mbb", false));
  auto *poisson = static_cast<LAMMPS_NS::FixPropertyGlobal *>(
      modify.find_fix_property("poissonsRatio", "property/global", "peratomtype", types, 0, "lb/mbb", false));
  if (!E || !poisson) return std::nullopt;
  return HertzMaterial{E->compute_vector(type - 1), poisson->compute_vector(type - 1)};
}

const char *material_hint()
{
  return "fix property/global youngsModulus and poissonsRatio, or the keyword contact_material";
}

std::string ghost_cutoff_command(double cutoff) { return format("communicate single vel yes cutoff %g", cutoff); }

}  // namespace lbdem::engine

namespace LAMMPS_NS {

// LIGGGHTS 3.8's Comm takes the count per atom from the packers.
int FixLbMbb::pack_comm(int n, int *list, double *buf, int, int *) { return pack_ghost_state(n, list, buf); }
void FixLbMbb::unpack_comm(int n, int first, double *buf) { unpack_ghost_state(n, first, buf); }
int FixLbMbb::pack_reverse_comm(int n, int first, double *buf) { return pack_ghost_loads(n, first, buf); }
void FixLbMbb::unpack_reverse_comm(int n, int *list, double *buf) { unpack_ghost_loads(n, list, buf); }

}  // namespace LAMMPS_NS
