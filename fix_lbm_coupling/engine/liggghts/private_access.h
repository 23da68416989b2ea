// Access to two style tables LIGGGHTS 3.8.0 keeps private: Modify's fix map
// (fix style name -> creator) and Input's command map (command name ->
// creator). lbdem adds its fix style to the first and hooks the second; see
// private_access.cpp for how, and engine/styles.h for why.
#pragma once

#include <map>
#include <string>

namespace LAMMPS_NS {
class Fix;
class Input;
class LAMMPS;
class Modify;
}  // namespace LAMMPS_NS

namespace lbdem::liggghts_access {

// The creator types, spelled out as in modify.h and input.h (their typedefs
// there are private too).
using FixCreator = LAMMPS_NS::Fix* (*)(LAMMPS_NS::LAMMPS*, int, char**);
using FixMap = std::map<std::string, FixCreator>;
using CommandCreator = void (*)(LAMMPS_NS::LAMMPS*, int, char**);
using CommandMap = std::map<std::string, CommandCreator>;

FixMap& fix_map(LAMMPS_NS::Modify& modify);
CommandMap& command_map(LAMMPS_NS::Input& input);

}  // namespace lbdem::liggghts_access
