// What differs between the two particle engines fix lb/mbb runs under,
// LIGGGHTS 3.8 and LAMMPS (2022), for the fix's shared sources.
//
// LIGGGHTS is a fork of LAMMPS, and the two keep the same Fix interface:
// the atom arrays (x, v, omega, radius, rmass, mask, tag), per-atom fix
// storage with its grow/copy/exchange callbacks, forward and reverse
// communication of ghosts, restart hooks, error calls. So the fix is one
// set of sources (fix_lb_mbb*.cpp) compiled once against each engine's
// headers, and what the engines do differently lives behind this header,
// in engine/liggghts/ and engine/lammps/: where the deck's gravity and
// contact material are, the names and return values of the communication
// callbacks (declared in fix_lb_mbb.h), the command that raises the ghost
// cut-off, style registration and the executable's main.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "hertz_contact.h"

namespace LAMMPS_NS {
class LAMMPS;
}

namespace lbdem::engine {

// "LIGGGHTS" or "LAMMPS", for messages.
const char *name();

// The engine's error calls (LIGGGHTS takes C strings; LAMMPS' templates
// would format a C string, its plain overloads take std::string). Neither
// returns: the engine prints, closes its files and ends the process.
[[noreturn]] void stop_all_ranks(LAMMPS_NS::LAMMPS *lmp, const std::string &text);  // every rank calls it
[[noreturn]] void stop_from_one_rank(LAMMPS_NS::LAMMPS *lmp, const std::string &text);  // aborts the others
void warn(LAMMPS_NS::LAMMPS *lmp, const std::string &text);  // from rank 0

// The acceleration all of the deck's `fix gravity` apply [m/s^2]; their
// ids, comma-separated, in `ids` (empty without one).
std::array<double, 3> deck_gravity(LAMMPS_NS::LAMMPS *lmp, std::string &ids);

// The contact material of atom type `type` (1-based) as the deck gives it
// to the engine, if the fix can read it.
std::optional<HertzMaterial> deck_material(LAMMPS_NS::LAMMPS *lmp, int type);
// Where a deck states its material, for a message that asks for it.
const char *material_hint();

// The deck command that raises the ghost-atom cut-off to `cutoff` [m] and
// communicates ghost velocities.
std::string ghost_cutoff_command(double cutoff);

}  // namespace lbdem::engine
