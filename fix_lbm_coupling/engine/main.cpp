// lbdem (LIGGGHTS) and lbdem_lammps (LAMMPS): the engine's executable plus
// fix lb/mbb, built once against each engine. It takes the engine's command
// line (-in, -var, -log, -screen, -echo, ...), as the engine's own main does.
#include <mpi.h>

#include <cstdio>
#include <exception>

#include "engine/engine.h"
#include "engine/styles.h"
#include "input.h"
#include "lammps.h"

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  // Line-buffered: an error message printed just before a crash in the
  // engine's exit path is not lost in a block buffer.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  try {
    auto *lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    lbdem::register_fix_styles(*lmp);
    lbdem::keep_styles_registered_across_clear(*lmp);
    // A deck written for both engines includes its engine's words from
    // ${lbdem_engine_decks} (examples/engines/): index variables, so a -var
    // on the command line wins.
    lmp->input->one("variable lbdem_engine index " LBDEM_ENGINE_KEY);
    lmp->input->one("variable lbdem_engine_decks index \"" LBDEM_ENGINE_DECKS "\"");
    lmp->input->file();
    delete lmp;
  } catch (const std::exception &e) {
    // The engines (LAMMPS built without exceptions) report their own
    // errors and exit; this is for ours.
    std::fprintf(stderr, "lbdem (%s): %s\n", lbdem::engine::name(), e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
