// Adds fix lb/mbb to a LIGGGHTS instance built without it, and keeps it there
// when an input script says `clear`.
#pragma once

namespace LAMMPS_NS {
class LAMMPS;
}

namespace lbdem {

// Adds lb/mbb to the fix map of the instance's current Modify. Idempotent.
void register_fix_styles(LAMMPS_NS::LAMMPS& lmp);

// `clear` deletes Modify and creates a new one, whose fix map holds only the
// styles compiled into LIGGGHTS. LIGGGHTS 3.8.0 has no hook after that
// (Input::clear() runs LAMMPS::destroy(), create(), post_create(), and
// post_create() only issues `package` commands for -suffix gpu/omp). But a
// fix can only be defined once a box exists (Modify::add_fix refuses it
// before), and after a clear only create_box, read_data and read_restart make
// a box; all three are entries of Input's command map, and Input survives
// clear. So those three entries are wrapped: each registers the fix styles in
// the Modify of that moment and then runs the original command. Input::file()
// keeps reading the script, so include, jump/label, next loops and variables
// work as in liggghts. Calls LIGGGHTS' error->all() if one of the three
// commands is missing.
void keep_styles_registered_across_clear(LAMMPS_NS::LAMMPS& lmp);

}  // namespace lbdem
