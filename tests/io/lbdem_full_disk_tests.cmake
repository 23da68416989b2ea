# A full disk while lbdem writes the fluid fields or a checkpoint (included
# from tests/fix/lbdem_tests.cmake, which defines lbdem_decks and
# LBDEM_MPIEXEC):
#
#   lbdem_full_disk_fields_1rank, _2ranks       fields every 5 LBM steps
#   lbdem_full_disk_checkpoint_1rank, _2ranks   a checkpoint every 10
#
# in.restart_fluid_2d (120 x 60 cells; a field file of 270 kB, a checkpoint
# of 590 kB) runs with no file allowed past 200 kB (with_file_size_limit.sh).
# The run must stop with fix lb/mbb's message and a non-zero exit status,
# not crash: before, HDF5 kept the id of the file whose write had failed and
# crashed on it in MPI_Finalize, so the run ended in a segmentation fault and
# its message, still in stdout's buffer, was lost.
set(full_disk_run ${PROJECT_SOURCE_DIR}/tests/io/with_file_size_limit.sh)
set(full_disk_deck ${PROJECT_SOURCE_DIR}/tests/restart/decks/in.restart_fluid_2d)
set(full_disk_crash "Segmentation fault\\;signal [0-9]+\\;Process received signal\\;core dumped")
# On 2 ranks through TCP: Open MPI's shared-memory transport needs a file
# larger than the limit.
set(full_disk_mpirun "${LBDEM_MPIEXEC}\\;--allow-run-as-root\\;--oversubscribe\\;--mca\\;btl\\;self,tcp\\;-np\\;2")

foreach(what fields checkpoint)
  if(what STREQUAL "fields")
    set(extra "fields 5 fields_dir out")
    set(pattern "writing the fluid fields at LBM step 5 failed: lbm_io: no room for 'out/fluid_00000005.h5.tmp'")
  else()
    set(extra "checkpoint 10 checkpoint_file cp.h5")
    set(pattern "writing the checkpoint at LBM step 10 failed: lbm_io: no room for 'cp.h5.tmp'")
  endif()
  foreach(ranks 1 2)
    set(name lbdem_full_disk_${what}_${ranks}rank)
    set(launcher "bash\\;${full_disk_run}\\;200\\;$<TARGET_FILE:lbdem>")
    if(ranks EQUAL 2)
      set(name ${name}s)
      set(launcher "${full_disk_mpirun}\\;${launcher}")
    endif()
    set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/lbdem_tests/${name})
    file(MAKE_DIRECTORY ${work_dir})
    add_test(NAME ${name}
      COMMAND ${CMAKE_COMMAND} "-DLBDEM=${launcher}" -DDECK=${full_disk_deck} -DDECKS=${lbdem_decks}
        -DEXPECT=failure "-DPATTERNS=${pattern}" "-DVARS=extra\\;${extra}" "-DABSENT=${full_disk_crash}"
        -P ${PROJECT_SOURCE_DIR}/tests/test_lbdem_run_deck.cmake
      WORKING_DIRECTORY ${work_dir})
    set_tests_properties(${name} PROPERTIES LABELS lbdem PROCESSORS ${ranks} TIMEOUT 300)
  endforeach()
endforeach()
