# Runs one deck on 1 MPI rank and on a px x py x pz rank grid and compares
# the numbers of its "mpi check:" line: each must agree to REL_TOL relative
# (plus 1e-300 absolute, so exact zeros compare equal).
#
#   cmake -DLBDEM=<lbdem> -DMPIRUN=<mpirun;flags> -DDECK=<deck> -DGRID=px;py;pz
#         -DREL_TOL=1e-9 [-DVARS=name;value;...] -P test_lbdem_mpi_compare.cmake
# VARS are passed to both runs as -var name value.
foreach(required LBDEM MPIRUN DECK GRID REL_TOL)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "test_lbdem_mpi_compare.cmake: -D${required}=... is required")
  endif()
endforeach()
include(${CMAKE_CURRENT_LIST_DIR}/lbdem_script_helpers.cmake)
string(REPLACE "\\;" ";" GRID "${GRID}")
string(REPLACE "\\;" ";" MPIRUN "${MPIRUN}")
list(GET GRID 0 px)
list(GET GRID 1 py)
list(GET GRID 2 pz)
math(EXPR np "${px} * ${py} * ${pz}")

get_filename_component(deck_dir ${DECK} DIRECTORY)
lbdem_var_args(extra_vars "${VARS}")  # VARS as passed on the command line
function(run_deck ranks gx gy gz out_var)
  lbdem_run_check_line(numbers "the run on ${gx} x ${gy} x ${gz} ranks"
    ${MPIRUN} -np ${ranks} ${LBDEM} -in ${DECK} -log none -var px ${gx} -var py ${gy} -var pz ${gz}
    -var decks ${deck_dir} ${extra_vars})
  set(${out_var} "${numbers}" PARENT_SCOPE)
endfunction()

run_deck(1 1 1 1 reference)
run_deck(${np} ${px} ${py} ${pz} split)
lbdem_compare_numbers("${reference}" "${split}" ${REL_TOL}
                      "1 rank and ${px} x ${py} x ${pz} ranks differ by more than ${REL_TOL}")
