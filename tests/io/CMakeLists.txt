# Tests of lbm_io (lbm_solver/io): every test's name starts with io_.
#
#   io_write_1rank, io_write_2ranks   test_io_write_cases writes the cases of
#                                     io_test_cases.h on 1 and on 2 ranks
#   io_check_files                    h5py reads the 1-rank files back: values,
#                                     attributes, units, XDMF index
#   io_check_2ranks                   the same for the 2-rank files, which must
#                                     hold what the 1-rank files hold
#   io_xdmf_reader                    ParaView's XDMF readers open the index
#                                     (skipped when they are not installed)
#   io_atomic_write                   temporaries never remain, old files are
#                                     replaced whole, failures name the call
#   io_refusals_2ranks                a mistake on one rank fails both ranks
#   io_killed_write                   runs killed mid-write leave whole files
#   io_full_disk_1rank, _2ranks       a full disk (a file-size limit) fails
#                                     field and checkpoint writes with a
#                                     message, nothing of HDF5 left open, the
#                                     previous files whole, MPI_Finalize safe
#   io_write_timing_smoke             the timing program of the README runs

enable_language(C)  # FindHDF5 probes its C component with the C compiler
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)

set(IO_TEST_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python with h5py and numpy for the lbm_io checks (Debian's, not a pyenv build)")
set(io_out ${CMAKE_CURRENT_BINARY_DIR}/output)
set(io_src ${CMAKE_CURRENT_SOURCE_DIR})
set(mpirun ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2)

function(io_test_program name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lbm_io ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(${name} PRIVATE -O2)
endfunction()
io_test_program(test_io_write_cases)
io_test_program(test_io_atomic HDF5::HDF5)
io_test_program(io_write_timing)
io_test_program(test_io_full_disk HDF5::HDF5)

# Each run starts from an empty folder, so nothing of an earlier run counts.
add_test(NAME io_clear_output COMMAND ${CMAKE_COMMAND} -E rm -rf ${io_out})
set_tests_properties(io_clear_output PROPERTIES FIXTURES_SETUP io_clean)

add_test(NAME io_write_1rank COMMAND test_io_write_cases ${io_out}/rank1)
add_test(NAME io_write_2ranks COMMAND ${mpirun} $<TARGET_FILE:test_io_write_cases> ${io_out}/rank2)
set_tests_properties(io_write_1rank PROPERTIES FIXTURES_SETUP io_rank1 FIXTURES_REQUIRED io_clean)
set_tests_properties(io_write_2ranks PROPERTIES FIXTURES_SETUP io_rank2 FIXTURES_REQUIRED io_clean
                                                PROCESSORS 2)

add_test(NAME io_check_files COMMAND ${IO_TEST_PYTHON} ${io_src}/check_io_files.py ${io_out}/rank1)
add_test(NAME io_check_2ranks COMMAND ${IO_TEST_PYTHON} ${io_src}/check_io_files.py ${io_out}/rank2
                                      --same-as ${io_out}/rank1)
add_test(NAME io_xdmf_reader COMMAND ${IO_TEST_PYTHON} ${io_src}/check_io_xdmf_reader.py ${io_out}/rank1)
set_tests_properties(io_check_files io_xdmf_reader PROPERTIES FIXTURES_REQUIRED io_rank1)
set_tests_properties(io_check_2ranks PROPERTIES FIXTURES_REQUIRED "io_rank1;io_rank2")
set_tests_properties(io_xdmf_reader PROPERTIES SKIP_RETURN_CODE 77)

add_test(NAME io_atomic_write COMMAND test_io_atomic ${io_out}/atomic)
add_test(NAME io_refusals_2ranks COMMAND ${mpirun} $<TARGET_FILE:test_io_atomic> --two-ranks
                                         ${io_out}/refusals2)
set_tests_properties(io_refusals_2ranks PROPERTIES FIXTURES_REQUIRED io_clean PROCESSORS 2)
add_test(NAME io_killed_write COMMAND ${IO_TEST_PYTHON} ${io_src}/check_io_killed_write.py
                                      $<TARGET_FILE:test_io_atomic> ${io_out}/killed)
set_tests_properties(io_atomic_write io_killed_write PROPERTIES FIXTURES_REQUIRED io_clean)

add_test(NAME io_full_disk_1rank COMMAND test_io_full_disk ${io_out}/full_disk1)
add_test(NAME io_full_disk_2ranks COMMAND ${mpirun} $<TARGET_FILE:test_io_full_disk> ${io_out}/full_disk2)
# A hang in a collective call after a failure on one rank must fail, not stall.
set_tests_properties(io_full_disk_1rank io_full_disk_2ranks PROPERTIES FIXTURES_REQUIRED io_clean TIMEOUT 120)
set_tests_properties(io_full_disk_2ranks PROPERTIES PROCESSORS 2)

add_test(NAME io_write_timing_smoke COMMAND io_write_timing ${io_out}/timing 2 channel 40 10 box 8)
set_tests_properties(io_write_timing_smoke PROPERTIES FIXTURES_REQUIRED io_clean)

# The checks import io_check.py from the source tree: keep __pycache__ out of it.
set_tests_properties(io_check_files io_check_2ranks io_xdmf_reader io_killed_write PROPERTIES
                     ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
