// Style registration under LAMMPS 2022 (engine/styles.h): Modify's fix map
// and Input's command map are public.
#include "engine/styles.h"

#include <string>

#include "engine/box_command_hook.h"
#include "error.h"
#include "fix_lb_mbb.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

namespace lbdem {

namespace {

LAMMPS_NS::Fix *create_fix_lb_mbb(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
{
  return new LAMMPS_NS::FixLbMbb(lmp, narg, arg);
}

}  // namespace

void register_fix_styles(LAMMPS_NS::LAMMPS &lmp) { (*lmp.modify->fix_map)["lb/mbb"] = &create_fix_lb_mbb; }

void keep_styles_registered_across_clear(LAMMPS_NS::LAMMPS &lmp)
{
  using Hook = box_command_hook::Hook<LAMMPS_NS::Input::CommandCreator>;
  if (const char *missing = Hook::install(*lmp.input->command_map))
    lmp.error->all(FLERR, std::string("lbdem: this LAMMPS has no command '") + missing +
                              "', so fix lb/mbb cannot be kept registered after 'clear'");
}

}  // namespace lbdem
