# One program per physical case; reference and tolerance in each file's
# first lines. Every test is registered with ctest.
function(lbdem_test name)
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE lbm_solver)
  target_compile_options(test_${name} PRIVATE -O2)
endfunction()

foreach(t equilibrium_moments conservation_periodic shear_wave_viscosity couette watchdog
          moving_boundary_links particle_momentum_conservation dragged_particle_force gauge_pressure
          linear_boundary_periodic_face solid_fraction psm_coupling trapped_cells)
  lbdem_test(${t})
  add_test(NAME ${t} COMMAND test_${t})
endforeach()

lbdem_test(poiseuille)
foreach(lat D2Q9 D3Q19)
  foreach(coll bgk trt)
    add_test(NAME poiseuille_${lat}_${coll} COMMAND test_poiseuille ${lat} ${coll})
  endforeach()
  add_test(NAME poiseuille_${lat}_bgk_single COMMAND test_poiseuille ${lat} bgk single)
endforeach()
# Blocks over MPI ranks against the whole lattice (1D and 2D rank grids).
lbdem_test(mpi_blocks)
find_program(LBDEM_MPIEXEC NAMES mpirun mpiexec REQUIRED)
set(lbdem_mpirun ${LBDEM_MPIEXEC} --allow-run-as-root --oversubscribe)
foreach(run "D2Q9;2;1;1;eq" "D2Q9;1;2;1;eq_neq" "D2Q9;2;2;1;eq_neq" "D3Q19;2;1;1;eq" "D3Q19;1;1;2;eq_neq"
            "D3Q19;2;1;2;eq")
  list(GET run 0 lat)
  list(GET run 1 px)
  list(GET run 2 py)
  list(GET run 3 pz)
  list(GET run 4 refill)
  math(EXPR np "${px} * ${py} * ${pz}")
  add_test(NAME mpi_blocks_${lat}_${px}x${py}x${pz}_${refill}
           COMMAND ${lbdem_mpirun} -np ${np} $<TARGET_FILE:test_mpi_blocks> ${lat} ${px} ${py} ${pz} ${refill})
endforeach()
# The main study's pipeline (validation/study): the area-fraction profile
# against closed forms, the paper's statements on made-up P_f, a case's wall
# time over interrupted runs, a case's record, the focusing-number fit on
# made-up P_f, the report's summary on made-up cases, and the campaign runner and analysis end to end.
add_test(NAME study_volume_fraction COMMAND /usr/bin/python3 test_volume_fraction.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/validation/study)
add_test(NAME study_spread_order COMMAND /usr/bin/python3 test_spread_order.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/validation/study)
add_test(NAME study_paper_statements COMMAND /usr/bin/python3 test_paper_statements.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/validation/study)
add_test(NAME study_wall_time COMMAND /usr/bin/python3 test_wall_time.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/validation/study)
add_test(NAME study_failed_cases COMMAND /usr/bin/python3 test_failed_cases.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/validation/study)
add_test(NAME study_overrides COMMAND /usr/bin/python3 test_overrides.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/validation/study)
add_test(NAME study_compare_reports COMMAND /usr/bin/python3 test_compare_reports.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/validation/study)
add_test(NAME study_packing_state COMMAND /usr/bin/python3 test_packing_state.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/validation/study)
add_test(NAME study_case_record COMMAND /usr/bin/python3 test_case_record.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/validation/study)
add_test(NAME study_focusing_fit COMMAND /usr/bin/python3 test_focusing_fit.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/validation/study)
add_test(NAME study_case_status COMMAND /usr/bin/python3 test_case_status.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/validation/study)
add_test(NAME study_summary COMMAND /usr/bin/python3 test_study_summary.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/validation/study)
add_test(NAME study_resume_point COMMAND /usr/bin/python3 test_resume_point.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/validation/study)
if(LBDEM_WITH_LIGGGHTS)
  add_test(NAME study_pipeline COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/study/test_pipeline.py)
  set_tests_properties(study_pipeline PROPERTIES PROCESSORS 2)
  # The deck's steady-state stop: window means against the dumps, the stop
  # step fresh and after a resume, and no stop at tolerance 0.
  add_test(NAME study_steady_stop
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/validation/study/test_steady_stop.py
                   $<TARGET_FILE:lbdem> ${CMAKE_CURRENT_BINARY_DIR}/study_steady_stop)
  set_tests_properties(study_steady_stop PROPERTIES PASS_REGULAR_EXPRESSION "steady stop: PASS" TIMEOUT 300)
endif()
add_subdirectory(io)
add_subdirectory(restart)
add_test(NAME docs_generated_up_to_date COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_generated_docs.sh)
