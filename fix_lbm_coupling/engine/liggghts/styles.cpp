// Style registration under LIGGGHTS 3.8 (engine/styles.h). Modify's fix
// map and Input's command map are not public there (private_access.h).
// Input::clear() runs LAMMPS::destroy(), create() and post_create(), and
// post_create() only issues `package` commands for -suffix gpu/omp: no
// hook after a clear but the box commands'.
#include "engine/styles.h"

#include <string>

#include "engine/box_command_hook.h"
#include "error.h"
#include "fix_lb_mbb.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "private_access.h"

namespace lbdem {

namespace {

LAMMPS_NS::Fix *create_fix_lb_mbb(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
{
  return new LAMMPS_NS::FixLbMbb(lmp, narg, arg);
}

}  // namespace

void register_fix_styles(LAMMPS_NS::LAMMPS &lmp) { liggghts_access::fix_map(*lmp.modify)["lb/mbb"] = &create_fix_lb_mbb; }

void keep_styles_registered_across_clear(LAMMPS_NS::LAMMPS &lmp)
{
  using Hook = box_command_hook::Hook<liggghts_access::CommandCreator>;
  if (const char *missing = Hook::install(liggghts_access::command_map(*lmp.input))) {
    const std::string message = std::string("lbdem: this LIGGGHTS has no command '") + missing +
                                "', so fix lb/mbb cannot be kept registered after 'clear'";
    lmp.error->all(FLERR, message.c_str());
  }
}

}  // namespace lbdem
