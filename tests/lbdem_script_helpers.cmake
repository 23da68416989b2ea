# Helpers of the cmake -P scripts that run lbdem decks
# (test_lbdem_run_deck.cmake, test_lbdem_mpi_compare.cmake, test_lbdem_engines_agree.cmake,
# restart/test_lbdem_restart_compare.cmake).

# lbdem_var_args(<out> <name;value;...>): "-var name value" for each pair.
# The list may arrive with escaped separators or be undefined (no -DVARS).
function(lbdem_var_args out vars)
  string(REPLACE "\\;" ";" vars "${vars}")
  set(args "")
  list(LENGTH vars n)
  if(n GREATER 0)
    math(EXPR last "${n} - 1")
    foreach(i RANGE 0 ${last} 2)
      math(EXPR j "${i} + 1")
      list(GET vars ${i} name)
      list(GET vars ${j} value)
      list(APPEND args -var ${name} ${value})
    endforeach()
  endif()
  set(${out} "${args}" PARENT_SCOPE)
endfunction()

# lbdem_run_check_line(<out> <label> <command>...): runs the command (a deck
# run) and returns the numbers of its "mpi check:" line; stops with the
# output if the run failed or printed none.
function(lbdem_run_check_line out label)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output TIMEOUT 600)
  if(NOT status EQUAL 0 OR NOT output MATCHES "mpi check: ([^\n]*)")
    message("${output}")
    message(FATAL_ERROR "${label} failed (exit status ${status}) or printed no 'mpi check:' line")
  endif()
  string(REGEX MATCH "mpi check: ([^\n]*)" line "${output}")
  string(STRIP "${CMAKE_MATCH_1}" numbers)
  string(REGEX REPLACE " +" ";" numbers "${numbers}")
  message("${label}: ${numbers}")
  set(${out} "${numbers}" PARENT_SCOPE)
endfunction()

# lbdem_compare_numbers(<reference list> <compared list> <relative tolerance> <failure message>):
# every number must agree to the tolerance relative (plus 1e-300 absolute,
# so exact zeros compare equal). CMake has no floating-point arithmetic:
# one Python call compares them.
function(lbdem_compare_numbers reference compared tolerance failure)
  list(LENGTH reference n)
  list(LENGTH compared m)
  if(NOT n EQUAL m OR n EQUAL 0)
    message(FATAL_ERROR "the runs printed ${n} and ${m} numbers")
  endif()
  find_program(PYTHON NAMES python3 REQUIRED)
  string(REPLACE ";" "," a "${reference}")
  string(REPLACE ";" "," b "${compared}")
  execute_process(
    COMMAND ${PYTHON} -c "
a=[${a}]; b=[${b}]; tol=${tolerance}
worst=max(abs(x-y)/max(abs(x),1e-300) for x,y in zip(a,b))
print('largest relative difference %.3e, tolerance %.1e' % (worst, tol))
raise SystemExit(0 if worst <= tol else 1)"
    RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${failure}")
  endif()
endfunction()
