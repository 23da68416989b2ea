// Adds fix lb/mbb to an engine instance built without it, and keeps it there
// when an input script says `clear`. Each engine's styles.cpp says how.
#pragma once

namespace LAMMPS_NS {
class LAMMPS;
}

namespace lbdem {

// Adds lb/mbb to the fix map of the instance's current Modify. Idempotent.
void register_fix_styles(LAMMPS_NS::LAMMPS& lmp);

// `clear` deletes Modify and creates a new one, whose fix map holds only the
// styles compiled into the engine. Neither engine has a hook after that, but
// a fix can only be defined once a box exists, and after a clear only
// create_box, read_data and read_restart make one; all three are entries of
// Input's command map, and Input survives clear. So those three entries are
// wrapped: each registers the fix styles in the Modify of that moment and
// then runs the original command. Input::file() keeps reading the script, so
// include, jump/label, next loops and variables work as usual. Stops with
// the engine's error if one of the three commands is missing.
void keep_styles_registered_across_clear(LAMMPS_NS::LAMMPS& lmp);

}  // namespace lbdem
