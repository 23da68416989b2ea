// lbdem: the LIGGGHTS executable plus fix lb/mbb. It takes liggghts' command
// line (-in, -var, -log, -screen, -echo, ...), as liggghts' own main does.
#include <mpi.h>

#include <cstdio>
#include <exception>

#include "input.h"
#include "lammps.h"
#include "lbdem_styles.h"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  try {
    auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    lbdem::register_fix_styles(*lmp);
    lbdem::keep_styles_registered_across_clear(*lmp);
    lmp->input->file();
    delete lmp;
  } catch (const std::exception& e) {
    // LIGGGHTS reports its own errors and exits; this is for ours.
    std::fprintf(stderr, "lbdem: %s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
