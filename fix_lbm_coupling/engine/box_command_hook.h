// The part of keep_styles_registered_across_clear() (engine/styles.h) that
// both engines share: wrapping the box commands' creators in Input's
// command map. The creators' signatures differ (LIGGGHTS: a function that
// runs the command; LAMMPS: one that returns a Command object), so the
// wrappers are generated for whichever creator type the map holds.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <utility>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace lbdem {

void register_fix_styles(LAMMPS_NS::LAMMPS &lmp);

namespace box_command_hook {

constexpr std::array<const char *, 3> box_commands = {"create_box", "read_data", "read_restart"};

template <class Creator>
struct Hook;

template <class Result, class... Args>
struct Hook<Result (*)(LAMMPS_NS::LAMMPS *, Args...)> {
  using Creator = Result (*)(LAMMPS_NS::LAMMPS *, Args...);
  static inline std::array<Creator, box_commands.size()> original{};

  template <std::size_t I>
  static Result wrapper(LAMMPS_NS::LAMMPS *lmp, Args... args)
  {
    register_fix_styles(*lmp);
    return original[I](lmp, args...);
  }

  template <std::size_t... I>
  static constexpr std::array<Creator, sizeof...(I)> wrappers(std::index_sequence<I...>)
  {
    return {&wrapper<I>...};
  }

  // Wraps each box command of `commands` once; returns the first missing
  // command's name, or nullptr.
  template <class Map>
  static const char *install(Map &commands)
  {
    constexpr std::array<Creator, box_commands.size()> wrapped =
        wrappers(std::make_index_sequence<box_commands.size()>{});
    for (std::size_t i = 0; i < box_commands.size(); ++i) {
      const auto entry = commands.find(box_commands[i]);
      if (entry == commands.end()) return box_commands[i];
      if (entry->second == wrapped[i]) continue;  // installed already
      original[i] = entry->second;
      entry->second = wrapped[i];
    }
    return nullptr;
  }
};

}  // namespace box_command_hook
}  // namespace lbdem
