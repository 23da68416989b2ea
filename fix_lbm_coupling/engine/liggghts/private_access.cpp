// Reaching LIGGGHTS' private style tables without rebuilding LIGGGHTS.
//
// Modify::fix_map is private and Input::command_map protected in LIGGGHTS
// 3.8.0, and neither class offers a way to add a style at run time. Ordinary
// code may not name them, but the standard exempts the names used in an
// explicit instantiation from access checking (C++17 [temp.spec]/6: "The
// usual access checking rules do not apply to names used to specify explicit
// instantiations"). So a class template that takes a pointer-to-member as a
// template argument is explicitly instantiated with &Modify::fix_map; the
// instantiation defines a friend function that returns that member pointer,
// and ordinary code calls the friend through a tag type.
//
// The friend is declared in the tag (so that a call finds it by argument-
// dependent lookup) and defined by the instantiation of the template; both
// declarations name the same function only when the tag and the template
// are in the same namespace. Otherwise the call binds to a function that is
// never defined and the program fails to link.
//
// The member types come from the installed headers, so a LIGGGHTS whose
// tables have another type fails to compile here instead of misbehaving.
#include "private_access.h"

#include "input.h"
#include "modify.h"

namespace lbdem::liggghts_access {

namespace {

template <class Tag, typename Tag::type Member>
struct ExposeMember {
  friend typename Tag::type member_pointer(Tag) { return Member; }
};

struct ModifyFixMap {
  using type = FixMap* LAMMPS_NS::Modify::*;
  friend type member_pointer(ModifyFixMap);
};

struct InputCommandMap {
  using type = CommandMap* LAMMPS_NS::Input::*;
  friend type member_pointer(InputCommandMap);
};

template struct ExposeMember<ModifyFixMap, &LAMMPS_NS::Modify::fix_map>;
template struct ExposeMember<InputCommandMap, &LAMMPS_NS::Input::command_map>;

}  // namespace

FixMap& fix_map(LAMMPS_NS::Modify& modify) { return *(modify.*member_pointer(ModifyFixMap{})); }

CommandMap& command_map(LAMMPS_NS::Input& input) {
  return *(input.*member_pointer(InputCommandMap{}));
}

}  // namespace lbdem::liggghts_access
