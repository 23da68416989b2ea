# Restart of lbdem runs (fix lb/mbb with LIGGGHTS' write_restart /
# read_restart and the fluid checkpoint); included from
# tests/fix/lbdem_tests.cmake, whose lbdem_deck_test() it uses.
#
#   lbdem_restart_<W>to<R>     in.restart_channel_2d: 150 LBM steps, restart
#                              files written on rank grid W, read on R, 150
#                              more; particle sums, fluid momentum, largest
#                              speed, held force, LBM and DEM step against the
#                              same two runs in one process on grid R: 1e-12
#                              relative on one grid; 1e-9 when W differs from R,
#                              where the first half ran on another grid (1 and 2
#                              ranks differ by about 3e-12 without a restart,
#                              as in the lbdem_mpi_* tests)
#   lbdem_restart_inside_cycle the restart file written 17 DEM steps into a
#                              sub-cycle (the resumed run completes it, as a
#                              second run command does)
#   lbdem_run_split_inside_cycle  two run commands splitting a sub-cycle
#                              make the LBM steps of one run
#   lbdem_restart_adaptive     the same with the adaptive sub-cycle
#   lbdem_restart_frame_*      the same with the lattice in a moving frame
#                              (frame_velocity), 1 -> 1 and 1 -> 2 ranks
#   lbdem_restart_checkpoint_every  `checkpoint N` and a '*' in checkpoint_file
#   lbdem_bad_restart_*        a checkpoint of another lattice size, of another
#                              DEM step, of another LBM step than the restart
#                              file, of another lattice frame, truncated,
#                              damaged (200 kB zeroed), missing: refused by name
#   lbdem_example_restart_*    examples/restart_channel: in.first, then
#                              in.resume on 2 ranks
#   study_case_resume          a study case (run_case.sh) interrupted after a
#                              restart pair continues from it
set(restart_decks ${PROJECT_SOURCE_DIR}/tests/restart/decks)
set(restart_work ${CMAKE_CURRENT_BINARY_DIR}/lbdem_tests)

function(lbdem_restart_test name write_grid read_grid tolerance)
  cmake_parse_arguments(PARSE_ARGV 4 arg "" "ENGINE" "VARS")
  lbdem_engine_executable(executable "${arg_ENGINE}")
  string(REPLACE ";" "\\;" vars "${arg_VARS}")
  string(REPLACE ";" "\\;" write_grid "${write_grid}")
  string(REPLACE ";" "\\;" read_grid "${read_grid}")
  file(MAKE_DIRECTORY ${restart_work}/${name})
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DLBDEM=${executable}
      "-DMPIRUN=${LBDEM_MPIEXEC}\\;--allow-run-as-root\\;--oversubscribe"
      -DDECK=${restart_decks}/in.restart_channel_2d "-DWRITE=${write_grid}" "-DREAD=${read_grid}"
      -DREL_TOL=${tolerance} "-DVARS=${vars}" -P ${PROJECT_SOURCE_DIR}/tests/restart/test_lbdem_restart_compare.cmake
    WORKING_DIRECTORY ${restart_work}/${name})
  set_tests_properties(${name} PROPERTIES LABELS lbdem PROCESSORS 2 TIMEOUT 900)
  lbdem_declare_lammps_twin(lbdem_restart_test ${name} "${write_grid}" "${read_grid}" ${tolerance} VARS ${arg_VARS})
endfunction()

lbdem_restart_test(lbdem_restart_1to1 "1;1" "1;1" 1e-12)
lbdem_restart_test(lbdem_restart_2to2 "2;1" "2;1" 1e-12)
lbdem_restart_test(lbdem_restart_2to1 "2;1" "1;1" 1e-9)
lbdem_restart_test(lbdem_restart_1to2 "1;1" "1;2" 1e-9)
lbdem_restart_test(lbdem_restart_inside_cycle "1;1" "1;1" 1e-12 VARS inside 17)
lbdem_restart_test(lbdem_restart_adaptive "1;1" "1;1" 1e-12 VARS inside 17 adaptive yes)
# Two run commands that split a sub-cycle (17 DEM steps into one) make one
# run: 2 x 150 LBM steps in 2 x 7500 DEM steps (a fresh sub-cycle per run
# would lose the split one's LBM step: 299).
lbdem_deck_test(lbdem_run_split_inside_cycle ${restart_decks}/in.restart_channel_2d success
  PATTERNS "restart check: [^\n]* 300 15000\n" VARS part 0 inside 17)
# The lattice in a moving frame (frame_velocity, 0.05 cells per LBM step
# along x): disks cross the moving lattice's periodic face; on 1 rank, and
# read on 2 (split along y, ghosts from the other rank).
lbdem_restart_test(lbdem_restart_frame_1to1 "1;1" "1;1" 1e-12 VARS frame 6.25e-3)
lbdem_restart_test(lbdem_restart_frame_1to2 "1;1" "1;2" 1e-9 VARS frame 6.25e-3)
# Partially saturated cells: the checkpoint is the lattice alone (the cells'
# weights follow from the restored particles), read on 1 and on 2 ranks.
lbdem_restart_test(lbdem_restart_psm_1to1 "1;1" "1;1" 1e-12 VARS method psm)
lbdem_restart_test(lbdem_restart_psm_1to2 "1;1" "1;2" 1e-9 VARS method psm)
set_tests_properties(lbdem_restart_1to1 PROPERTIES FIXTURES_SETUP lbdem_checkpoint)

lbdem_deck_test(lbdem_restart_checkpoint_every ${restart_decks}/in.restart_fluid_2d success PATTERNS
  "checkpoint of LBM step 10, DEM step 500 written to cp_500.h5"
  "checkpoint of LBM step 30, DEM step 1500 written to cp_1500.h5"
  VARS extra "checkpoint 10 checkpoint_file cp_*.h5")

set(checkpoint ${restart_work}/lbdem_restart_1to1/lbm_checkpoint.h5)
lbdem_deck_test(lbdem_bad_restart_size ${restart_decks}/in.restart_fluid_2d failure PATTERNS
  "restart_from .*lbm_checkpoint.h5: lbm::read_checkpoint: .* was written by another lattice: lattice size 120 x 60 x 1 \\(this lattice: 100 x 60 x 1\\)"
  VARS nx 100 extra "restart_from ${checkpoint}")
lbdem_deck_test(lbdem_bad_restart_step ${restart_decks}/in.restart_fluid_2d failure PATTERNS
  "the checkpoint was written at DEM step 7500, but the simulation is at DEM step 0: read_restart the restart file written with it"
  VARS extra "restart_from ${checkpoint}")
lbdem_deck_test(lbdem_bad_restart_frame ${restart_decks}/in.restart_fluid_2d failure PATTERNS
  "restart_from .*lbm_checkpoint.h5: the checkpoint's lattice moves at frame_velocity \\(0, 0, 0\\) m/s, but this deck gives \\(0.001, 0, 0\\) m/s: give the frame_velocity it was written with"
  VARS extra "restart_from ${checkpoint} frame_velocity 1e-3 0 0")
lbdem_deck_test(lbdem_bad_restart_coupling ${restart_decks}/in.restart_fluid_2d failure PATTERNS
  "restart_from .*lbm_checkpoint.h5: the checkpoint was written with coupling mbb, but this deck gives coupling psm: give the coupling it was written with"
  VARS extra "restart_from ${checkpoint} coupling psm")
lbdem_deck_test(lbdem_bad_restart_missing ${restart_decks}/in.restart_fluid_2d failure PATTERNS
  "restart_from none.h5: lbm::read_checkpoint: 'none.h5' does not exist"
  VARS extra "restart_from none.h5")
# A checkpoint cut short (as a copy interrupted half-way would leave it).
set(truncated ${restart_work}/truncated_checkpoint.h5)
add_test(NAME lbdem_restart_make_truncated
  COMMAND /usr/bin/python3 -c "d = open('${checkpoint}', 'rb').read(); open('${truncated}', 'wb').write(d[:len(d) // 2])")
set_tests_properties(lbdem_restart_make_truncated PROPERTIES FIXTURES_REQUIRED lbdem_checkpoint
                                                             FIXTURES_SETUP lbdem_truncated)
lbdem_deck_test(lbdem_bad_restart_truncated ${restart_decks}/in.restart_fluid_2d failure PATTERNS
  "restart_from .*truncated_checkpoint.h5: lbm::read_checkpoint: .* cannot be read \\(corrupt or truncated\\?\\): .*truncated file"
  VARS extra "restart_from ${truncated}")
set_tests_properties(lbdem_bad_restart_size lbdem_bad_restart_step lbdem_bad_restart_frame lbdem_bad_restart_coupling PROPERTIES
                     FIXTURES_REQUIRED lbdem_checkpoint)
set_tests_properties(lbdem_bad_restart_truncated PROPERTIES FIXTURES_REQUIRED lbdem_truncated)
# A checkpoint with 200 kB zeroed in the middle of its populations (where
# h5py says their data lie), as a damaged disk or copy would leave it: HDF5
# reads it without complaint, the checksum refuses it (at the checkpoint's
# DEM step, so that nothing else would stop the run resuming from it).
set(damaged ${restart_work}/damaged_checkpoint.h5)
add_test(NAME lbdem_restart_make_damaged
  COMMAND /usr/bin/python3 -c "import h5py; f = h5py.File('${checkpoint}', 'r'); d = f['populations'].id; a, n = d.get_offset(), d.get_storage_size(); f.close(); assert n > 204800; b = bytearray(open('${checkpoint}', 'rb').read()); m = a + n // 2; b[m - 102400:m + 102400] = bytes(204800); open('${damaged}', 'wb').write(b)")
set_tests_properties(lbdem_restart_make_damaged PROPERTIES FIXTURES_REQUIRED lbdem_checkpoint
                                                           FIXTURES_SETUP lbdem_damaged)
lbdem_deck_test(lbdem_bad_restart_damaged ${restart_decks}/in.restart_fluid_2d failure PATTERNS
  "restart_from .*damaged_checkpoint.h5: lbm::read_checkpoint: .*damaged_checkpoint.h5', dataset '/populations': checksum mismatch: the checkpoint is damaged"
  VARS at 7500 extra "restart_from ${damaged}")
set_tests_properties(lbdem_bad_restart_damaged PROPERTIES FIXTURES_REQUIRED lbdem_damaged)

# A checkpoint of the same DEM step as lbdem_restart_1to1's restart file but
# another LBM step (fluid only, adaptive: after the first LBM step of 50 DEM
# steps, one DEM step per LBM step: LBM step 7451 at DEM step 7500).
set(other_step ${restart_work}/other_lbm_step.h5)
lbdem_deck_test(lbdem_restart_make_other_step ${restart_decks}/in.restart_fluid_2d success PATTERNS
  "checkpoint of LBM step 7451, DEM step 7500 written to"
  VARS steps 150 extra "adaptive yes checkpoint 7451 checkpoint_file ${other_step}")
set_tests_properties(lbdem_restart_make_other_step PROPERTIES FIXTURES_SETUP lbdem_other_step)
lbdem_deck_test(lbdem_bad_restart_lbm_step ${restart_decks}/in.restart_channel_2d failure PATTERNS
  "restart_from .*other_lbm_step.h5 holds LBM step 7451, but the restart file was written at LBM step 150"
  VARS part 2 from ${restart_work}/lbdem_restart_1to1/restart.bin cp ${other_step})
set_tests_properties(lbdem_bad_restart_lbm_step PROPERTIES FIXTURES_REQUIRED "lbdem_checkpoint;lbdem_other_step")

# The example, as a user runs it: both decks in one folder.
set(example_dir ${PROJECT_SOURCE_DIR}/examples/restart_channel)
set(example_work ${restart_work}/example_restart)
file(MAKE_DIRECTORY ${example_work})
foreach(part first resume)
  if(part STREQUAL "first")
    set(np 1)
    set(patterns "checkpoint of LBM step 150, DEM step 7500 written to channel.7500.h5\\;checkpoint of LBM step 300, DEM step 15000 written to channel.15000.h5")
  else()
    set(np 2)
    set(patterns "fluid restored from channel.15000.h5: LBM step 300, DEM step 15000\\;run done: 300 LBM steps \\(600 in total")
  endif()
  add_test(NAME lbdem_example_restart_${part}
    COMMAND ${CMAKE_COMMAND}
      "-DLBDEM=${LBDEM_MPIEXEC}\;--allow-run-as-root\;--oversubscribe\;-np\;${np}\;$<TARGET_FILE:lbdem>"
      -DDECK=${example_dir}/in.${part} -DDECKS=${example_dir} -DEXPECT=success "-DPATTERNS=${patterns}"
      -P ${PROJECT_SOURCE_DIR}/tests/test_lbdem_run_deck.cmake
    WORKING_DIRECTORY ${example_work})
  set_tests_properties(lbdem_example_restart_${part} PROPERTIES LABELS lbdem PROCESSORS ${np})
endforeach()
add_test(NAME lbdem_example_restart_copy COMMAND ${CMAKE_COMMAND} -E copy ${example_dir}/settings.lmp ${example_work}/)
set_tests_properties(lbdem_example_restart_copy PROPERTIES FIXTURES_SETUP lbdem_example_copy)
set_tests_properties(lbdem_example_restart_first PROPERTIES FIXTURES_REQUIRED lbdem_example_copy
                                                            FIXTURES_SETUP lbdem_example_first)
set_tests_properties(lbdem_example_restart_resume PROPERTIES FIXTURES_REQUIRED lbdem_example_first)

# A study case interrupted after a restart pair resumes from it (run_case.sh).
add_test(NAME study_case_resume
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/restart/test_study_case_resume.sh ${PROJECT_SOURCE_DIR}
          ${restart_work}/study_case_resume)
set_tests_properties(study_case_resume PROPERTIES LABELS lbdem TIMEOUT 600 PASS_REGULAR_EXPRESSION "study case resume: PASS")
