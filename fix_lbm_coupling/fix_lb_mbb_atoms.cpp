// fix lb/mbb: per-atom storage of the held hydrodynamic loads, and the
// communication of ghost atoms (LAMMPS' per-atom fix idioms: the arrays
// follow atoms through sorting and migration, forward communication fills
// ghost velocities, reverse communication sums ghost loads onto owners).
// The packers return the values per atom; the engines' callbacks that call
// them are in engine/*/.
#include <cstring>

#include "atom.h"
#include "fix_lb_mbb.h"
#include "memory.h"

using namespace LAMMPS_NS;

void FixLbMbb::grow_arrays(int nmax)
{
  memory->grow(hydro_, nmax, hydro_columns, "lb/mbb:hydro");
  memory->grow(ghost_motion_, nmax, 9, "lb/mbb:ghost_motion");
}

void FixLbMbb::copy_arrays(int i, int j, int)
{
  std::memcpy(hydro_[j], hydro_[i], sizeof(double) * hydro_columns);
}

int FixLbMbb::pack_exchange(int i, double *buf)
{
  for (int c = 0; c < hydro_columns; ++c) buf[c] = hydro_[i][c];
  return hydro_columns;
}

int FixLbMbb::unpack_exchange(int nlocal, double *buf)
{
  for (int c = 0; c < hydro_columns; ++c) hydro_[nlocal][c] = buf[c];
  return hydro_columns;
}

// Forward: the current velocity and angular velocity of each owner. A later
// swap passes ghosts on (to corner neighbours, or across two periodic
// faces): those send the values an earlier swap just gave them, not
// LIGGGHTS' own ghost velocities, which may lag.
int FixLbMbb::pack_ghost_state(int n, const int *list, double *buf)
{
  double **v = atom->v, **omega = atom->omega;
  const int nlocal = atom->nlocal;
  int m = 0;
  if (comm_mode_ == CommMode::Lubrication) {
    for (int k = 0; k < n; ++k) {
      const LubricationState &s = lub_state_[std::size_t(list[k])];
      for (int a = 0; a < 3; ++a) buf[m++] = s.w[a];
      buf[m++] = s.rate;
    }
    return 4;
  }
  if (comm_mode_ == CommMode::Acceleration) {
    for (int k = 0; k < n; ++k) {
      const int i = list[k];
      const std::array<double, 3> a = i < nlocal ? contact_free_acceleration(i)
                                                 : std::array<double, 3>{ghost_motion_[i][6], ghost_motion_[i][7],
                                                                         ghost_motion_[i][8]};
      for (int c = 0; c < 3; ++c) buf[m++] = a[std::size_t(c)];
    }
    return 3;
  }
  for (int k = 0; k < n; ++k) {
    const int i = list[k];
    const double *vi = i < nlocal ? v[i] : ghost_motion_[i];
    const double *wi = i < nlocal ? omega[i] : ghost_motion_[i] + 3;
    for (int a = 0; a < 3; ++a) buf[m++] = vi[a];
    for (int a = 0; a < 3; ++a) buf[m++] = wi[a];
  }
  return comm_forward;
}

void FixLbMbb::unpack_ghost_state(int n, int first, const double *buf)
{
  int m = 0;
  if (comm_mode_ == CommMode::Lubrication) {
    for (int i = first; i < first + n; ++i) {
      LubricationState &s = lub_state_[std::size_t(i)];
      for (int a = 0; a < 3; ++a) s.w[a] = buf[m++];
      s.rate = buf[m++];
    }
    return;
  }
  const bool acceleration = comm_mode_ == CommMode::Acceleration;  // into columns 6-8
  const int columns = acceleration ? 3 : 6, offset = acceleration ? 6 : 0;
  for (int i = first; i < first + n; ++i)
    for (int c = 0; c < columns; ++c) ghost_motion_[i][offset + c] = buf[m++];
}

// Reverse: the newest load of each ghost (columns 6-11), added to its owner.
int FixLbMbb::pack_ghost_loads(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; ++i)
    for (int c = 6; c < 12; ++c) buf[m++] = hydro_[i][c];
  return comm_reverse;
}

void FixLbMbb::unpack_ghost_loads(int n, const int *list, const double *buf)
{
  int m = 0;
  for (int k = 0; k < n; ++k)
    for (int c = 6; c < 12; ++c) hydro_[list[k]][c] += buf[m++];
}
