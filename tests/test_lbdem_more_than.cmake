# Runs one deck twice, with VARS_A and with VARS_B, and checks that the number
# the regex REGEX captures (its first group) is larger in run B than in run
# A: a comparison whose direction the physics decides (for example, pair
# lubrication keeps two disks further apart than no lubrication).
#
#   cmake -DLBDEM=<executable> -DDECK=<deck> -DDECKS=<deck folder> -DREGEX=<regex>
#         -DVARS_A=name;value;... -DVARS_B=name;value;... -P test_lbdem_more_than.cmake
foreach(required LBDEM DECK DECKS REGEX VARS_A VARS_B)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "test_lbdem_more_than.cmake: -D${required}=... is required")
  endif()
endforeach()
include(${CMAKE_CURRENT_LIST_DIR}/lbdem_script_helpers.cmake)

function(run_with vars out_var)
  lbdem_var_args(args "${vars}")
  execute_process(COMMAND ${LBDEM} -in ${DECK} -log none -var decks ${DECKS} ${args}
                  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output TIMEOUT 600)
  if(NOT status EQUAL 0 OR NOT output MATCHES "${REGEX}")
    message("${output}")
    message(FATAL_ERROR "the run with ${vars} failed (exit status ${status}) or printed nothing matching ${REGEX}")
  endif()
  set(${out_var} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

run_with("${VARS_A}" a)
run_with("${VARS_B}" b)
message("run A (${VARS_A}): ${a}; run B (${VARS_B}): ${b}")
find_program(PYTHON NAMES python3 REQUIRED)
execute_process(COMMAND ${PYTHON} -c "raise SystemExit(0 if float('${b}') > float('${a}') else 1)" RESULT_VARIABLE larger)
if(NOT larger EQUAL 0)
  message(FATAL_ERROR "run B's ${b} is not larger than run A's ${a}")
endif()
