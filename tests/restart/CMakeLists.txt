# Checkpoints of the lattice library (lbm/checkpoint.h):
#
#   checkpoint_restart_*   a run restarted from a checkpoint equals the
#                          uninterrupted run bit for bit: on 1 rank, on 2,
#                          written on 2 and read on 1, written on 1 and read
#                          on 2; D2Q9 (BGK, restart at an even step) and
#                          D3Q19 (TRT, an odd step)
#   checkpoint_refusals    mismatched, truncated, missing and foreign files
#                          are refused naming what differs; a failed write
#                          keeps the previous checkpoint
#   checkpoint_damage_1rank, _2ranks  a checkpoint with 200 kB zeroed, or
#                          one bit flipped in any dataset, is refused
#                          ("checksum mismatch: the checkpoint is damaged",
#                          naming the file and the dataset); so is one of
#                          format version 1, from before the checksums
#   checkpoint_timing_smoke  the size and write-time program runs
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
enable_language(C)  # FindHDF5 probes its C component with the C compiler
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
set(restart_out ${CMAKE_CURRENT_BINARY_DIR}/output)
set(restart_mpirun ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe)

foreach(program test_checkpoint_restart test_checkpoint_refusals test_checkpoint_damage checkpoint_timing)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE lbm_io)
  target_include_directories(${program} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/tests/io)
  target_compile_options(${program} PRIVATE -O2)
endforeach()
# It damages files where HDF5 says their data lie.
target_link_libraries(test_checkpoint_damage PRIVATE HDF5::HDF5)

add_test(NAME checkpoint_clear_output COMMAND ${CMAKE_COMMAND} -E rm -rf ${restart_out})
add_test(NAME checkpoint_make_output COMMAND ${CMAKE_COMMAND} -E make_directory ${restart_out})
set_tests_properties(checkpoint_clear_output PROPERTIES FIXTURES_SETUP checkpoint_clear)
set_tests_properties(checkpoint_make_output PROPERTIES FIXTURES_SETUP checkpoint_out
                                                       FIXTURES_REQUIRED checkpoint_clear)
foreach(lat D2Q9 D3Q19)
  foreach(run "1;1;1" "2;2;2" "2;2;1" "2;1;2")
    list(GET run 0 np)
    list(GET run 1 writers)
    list(GET run 2 readers)
    add_test(NAME checkpoint_restart_${lat}_${writers}to${readers}
             COMMAND ${restart_mpirun} -np ${np} $<TARGET_FILE:test_checkpoint_restart> ${lat} ${writers}
                     ${readers} ${restart_out})
    set_tests_properties(checkpoint_restart_${lat}_${writers}to${readers} PROPERTIES
                         FIXTURES_REQUIRED checkpoint_out PROCESSORS ${np})
  endforeach()
endforeach()
add_test(NAME checkpoint_refusals COMMAND test_checkpoint_refusals ${restart_out}/refusals)
add_test(NAME checkpoint_damage_1rank COMMAND test_checkpoint_damage ${restart_out}/damage1)
add_test(NAME checkpoint_damage_2ranks
         COMMAND ${restart_mpirun} -np 2 $<TARGET_FILE:test_checkpoint_damage> ${restart_out}/damage2)
set_tests_properties(checkpoint_damage_1rank checkpoint_damage_2ranks PROPERTIES FIXTURES_REQUIRED checkpoint_out)
set_tests_properties(checkpoint_damage_2ranks PROPERTIES PROCESSORS 2)
add_test(NAME checkpoint_timing_smoke COMMAND checkpoint_timing ${restart_out}/timing 2 channel 40 10 box 8)
set_tests_properties(checkpoint_refusals checkpoint_timing_smoke PROPERTIES FIXTURES_REQUIRED checkpoint_out)
