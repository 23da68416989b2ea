#include "lbdem_styles.h"

#include <array>
#include <string>
#include <utility>

#include "error.h"
#include "fix_lb_mbb.h"
#include "input.h"
#include "lammps.h"
#include "liggghts_private_access.h"
#include "modify.h"

namespace lbdem {

namespace {

using liggghts_access::CommandCreator;

LAMMPS_NS::Fix* create_fix_lb_mbb(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new LAMMPS_NS::FixLbMbb(lmp, narg, arg);
}

// The commands that create a simulation box (see lbdem_styles.h).
constexpr std::array<const char*, 3> box_commands = {"create_box", "read_data", "read_restart"};
std::array<CommandCreator, box_commands.size()> original_box_command{};

template <std::size_t I>
void box_command_then_register(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  register_fix_styles(*lmp);
  original_box_command[I](lmp, narg, arg);
}

template <std::size_t... I>
constexpr std::array<CommandCreator, sizeof...(I)> make_wrappers(std::index_sequence<I...>) {
  return {&box_command_then_register<I>...};
}
constexpr std::array<CommandCreator, box_commands.size()> box_command_wrappers =
    make_wrappers(std::make_index_sequence<box_commands.size()>{});

}  // namespace

void register_fix_styles(LAMMPS_NS::LAMMPS& lmp) {
  liggghts_access::fix_map(*lmp.modify)["lb/mbb"] = &create_fix_lb_mbb;
}

void keep_styles_registered_across_clear(LAMMPS_NS::LAMMPS& lmp) {
  liggghts_access::CommandMap& commands = liggghts_access::command_map(*lmp.input);
  for (std::size_t i = 0; i < box_commands.size(); ++i) {
    const auto entry = commands.find(box_commands[i]);
    if (entry == commands.end()) {
      const std::string message = std::string("lbdem: this LIGGGHTS has no command '") +
                                  box_commands[i] +
                                  "', so fix lb/mbb cannot be kept registered after 'clear'";
      lmp.error->all(FLERR, message.c_str());
    }
    if (entry->second == box_command_wrappers[i]) continue;  // installed already
    original_box_command[i] = entry->second;
    entry->second = box_command_wrappers[i];
  }
}

}  // namespace lbdem
