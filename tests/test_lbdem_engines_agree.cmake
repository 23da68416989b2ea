# Runs one deck under both engines (lbdem: LIGGGHTS, lbdem_lammps: LAMMPS) on
# one rank and compares the numbers of its "mpi check:" line: each must agree
# to REL_TOL relative (plus 1e-300 absolute). Where no Hertz contact occurs
# both engines integrate the same velocity Verlet with the same fluid loads,
# so they differ by round-off only (the order of a few sums); a contact would
# bring in the engines' different contact models (LIGGGHTS' history model
# against LAMMPS' Mindlin and Tsuji) and part them.
#
#   cmake -DLIGGGHTS_EXE=<lbdem> -DLAMMPS_EXE=<lbdem_lammps> -DDECK=<deck>
#         -DREL_TOL=1e-9 [-DVARS=name;value;...] -P test_lbdem_engines_agree.cmake
foreach(required LIGGGHTS_EXE LAMMPS_EXE DECK REL_TOL)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "test_lbdem_engines_agree.cmake: -D${required}=... is required")
  endif()
endforeach()
include(${CMAKE_CURRENT_LIST_DIR}/lbdem_script_helpers.cmake)
get_filename_component(deck_dir ${DECK} DIRECTORY)
lbdem_var_args(extra_vars "${VARS}")  # VARS as passed on the command line

function(run_engine executable out_var)
  lbdem_run_check_line(numbers "${executable}"
    ${executable} -in ${DECK} -log none -var px 1 -var py 1 -var pz 1 -var decks ${deck_dir} ${extra_vars})
  set(${out_var} "${numbers}" PARENT_SCOPE)
endfunction()

run_engine(${LIGGGHTS_EXE} liggghts)
run_engine(${LAMMPS_EXE} lammps)
lbdem_compare_numbers("${liggghts}" "${lammps}" ${REL_TOL} "LIGGGHTS and LAMMPS differ by more than ${REL_TOL}")
