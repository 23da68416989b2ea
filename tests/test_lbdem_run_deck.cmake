# Runs lbdem (LBDEM: the executable, or an MPI launcher and its arguments
# followed by it) on one input deck and checks its exit status and its
# output (screen; the log is switched off). Used by the lbdem_* tests, see
# tests/fix/lbdem_tests.cmake.
#
#   cmake -DLBDEM=<lbdem executable> -DDECK=<input deck> -DDECKS=<deck folder>
#         -DEXPECT=success|failure -DPATTERNS=<regex>[;<regex>...]
#         [-DVARS=<name>;<value>;...] [-DABSENT=<regex>[;<regex>...]]
#         -P test_lbdem_run_deck.cmake
#
# success: exit status 0, no "ERROR" line, every pattern found.
# failure: non-zero exit status, an "ERROR: Fix lb/mbb:" line ("ERROR on proc
#          N: Fix lb/mbb:" when one rank stops the run), every pattern found
#          (the message must say what is wrong).
# ABSENT: none of these may appear in the output or the exit status (which
#          names the signal of a process that crashed, e.g. "Segmentation
#          fault"), for example a crash on the way out after the message.
foreach(required LBDEM DECK DECKS EXPECT PATTERNS)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "test_lbdem_run_deck.cmake: -D${required}=... is required")
  endif()
endforeach()

# The lists arrive with escaped separators (see lbdem_deck_test()).
string(REPLACE "\\;" ";" PATTERNS "${PATTERNS}")
string(REPLACE "\\;" ";" VARS "${VARS}")
string(REPLACE "\\;" ";" ABSENT "${ABSENT}")
string(REPLACE "\\;" ";" LBDEM "${LBDEM}")  # an MPI launcher may come first

include(${CMAKE_CURRENT_LIST_DIR}/lbdem_script_helpers.cmake)
lbdem_var_args(var_args "${VARS}")

# Open MPI keeps a session directory under TMPDIR (/tmp/ompi.HOST.UID/...);
# singletons started at the same moment by parallel tests race to create
# and remove it, and one of them fails in MPI_Init. Each test gets its own
# short TMPDIR (a long one would overflow the socket paths under it).
string(MD5 tmp_key "${LBDEM}${DECK}${VARS}")
string(SUBSTRING "${tmp_key}" 0 10 tmp_key)
set(ENV{TMPDIR} "/tmp/lbdem_test_${tmp_key}")
file(MAKE_DIRECTORY "$ENV{TMPDIR}")

execute_process(
  COMMAND ${LBDEM} -in ${DECK} -log none -echo screen -var decks ${DECKS} ${var_args}
  RESULT_VARIABLE status
  OUTPUT_VARIABLE output
  ERROR_VARIABLE output
  TIMEOUT 600)
file(REMOVE_RECURSE "$ENV{TMPDIR}")
message("${output}")
message("-- lbdem exit status: ${status}")

set(problems "")
if(EXPECT STREQUAL "success")
  if(NOT status EQUAL 0)
    string(APPEND problems "\n  expected exit status 0, got ${status}")
  endif()
  if(output MATCHES "(^|\n)ERROR")
    string(APPEND problems "\n  the output has an ERROR line")
  endif()
elseif(EXPECT STREQUAL "failure")
  if(status EQUAL 0)
    string(APPEND problems "\n  expected a non-zero exit status, got 0")
  endif()
  if(NOT output MATCHES "ERROR( on proc [0-9]+)?: Fix lb/mbb:")
    string(APPEND problems "\n  no 'ERROR: Fix lb/mbb:' line")
  endif()
else()
  message(FATAL_ERROR "EXPECT must be success or failure, not '${EXPECT}'")
endif()
# With -echo screen the decks' own `if "..." then "print '... check: PASS'"
# else "print '... check: FAIL'"` lines are echoed whole, so both verdicts
# appear in the output whatever the outcome: the patterns are matched against
# the output without the echoed if lines (the branch that ran prints its
# verdict on its own line).
string(REGEX REPLACE "(^|\n)if [^\n]*" "\\1" checked "${output}")
foreach(pattern IN LISTS PATTERNS)
  if(NOT checked MATCHES "${pattern}")
    string(APPEND problems "\n  missing: ${pattern}")
  endif()
endforeach()

foreach(pattern IN LISTS ABSENT)
  if("${output}\nexit status: ${status}" MATCHES "${pattern}")
    string(APPEND problems "\n  found what must not be there: ${pattern}")
  endif()
endforeach()

if(problems)
  message(FATAL_ERROR "${DECK}:${problems}")
endif()
message("-- ${DECK}: ${EXPECT} as expected, all patterns found")
