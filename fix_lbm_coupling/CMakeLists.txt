# fix lb/mbb and the lbdem executable: the only code that includes LIGGGHTS
# headers (DESIGN.md, "Layout").
#
#   lbdem_coupling_core  pure C++ pieces of the coupling (units, options,
#                        lattice geometry, channel estimate); no LIGGGHTS, no MPI
#   fix_lbm_coupling     fix lb/mbb and the style registration; links LIGGGHTS
#   lbdem                liggghts plus fix lb/mbb
#
# LIGGGHTS is the installed library (Debian's libliggghts-dev 3.8.0), not a
# rebuilt one. Point LIGGGHTS_ROOT (or LIGGGHTS_INCLUDE_DIR and
# LIGGGHTS_LIBRARY) at another installation if needed.

# Open MPI's and MPICH's C++ bindings are deprecated and warn under -Wextra;
# LIGGGHTS uses the C API only.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)

find_path(LIGGGHTS_INCLUDE_DIR
  NAMES granular_styles.h modify.h lammps.h
  HINTS ${LIGGGHTS_ROOT}/include ${LIGGGHTS_ROOT}/src
  PATH_SUFFIXES liggghts
  DOC "Directory holding the LIGGGHTS headers (lammps.h, modify.h, ...)")
if(NOT LIGGGHTS_INCLUDE_DIR)
  message(FATAL_ERROR
    "LIGGGHTS headers not found (looked for granular_styles.h, modify.h, lammps.h in "
    "<prefix>/include/liggghts). Install libliggghts-dev, or set LIGGGHTS_ROOT or "
    "LIGGGHTS_INCLUDE_DIR, or configure with -DLBDEM_WITH_LIGGGHTS=OFF.")
endif()
find_library(LIGGGHTS_LIBRARY
  NAMES liggghts
  HINTS ${LIGGGHTS_ROOT}/lib ${LIGGGHTS_ROOT}/src
  DOC "The LIGGGHTS shared library (libliggghts.so)")
if(NOT LIGGGHTS_LIBRARY)
  message(FATAL_ERROR
    "LIGGGHTS library not found (libliggghts.so). Install libliggghts-dev, or set "
    "LIGGGHTS_ROOT or LIGGGHTS_LIBRARY, or configure with -DLBDEM_WITH_LIGGGHTS=OFF.")
endif()
message(STATUS "LIGGGHTS: ${LIGGGHTS_LIBRARY}, headers in ${LIGGGHTS_INCLUDE_DIR}")

# An imported target: its headers are included as system headers, so their
# own warnings (unused parameters in fix.h) do not show up in our build.
add_library(LIGGGHTS::liggghts UNKNOWN IMPORTED)
set_target_properties(LIGGGHTS::liggghts PROPERTIES
  IMPORTED_LOCATION "${LIGGGHTS_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${LIGGGHTS_INCLUDE_DIR}"
  # The integer sizes the Debian library was built with (lmptype.h's default:
  # 32-bit tagint, 64-bit bigint); stated so a mismatch is visible here.
  INTERFACE_COMPILE_DEFINITIONS "LAMMPS_SMALLBIG")
target_link_libraries(LIGGGHTS::liggghts INTERFACE MPI::MPI_CXX)

add_library(lbdem_coupling_core STATIC
  unit_converter.cpp
  channel_flow_estimate.cpp
  lattice_geometry.cpp
  lb_mbb_options.cpp
  fluid_progress.cpp
  wall_lubrication.cpp
  adaptive_subcycle.cpp
  pair_lubrication.cpp
  initial_flow.cpp
  lattice_frame.cpp
)
target_include_directories(lbdem_coupling_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lbdem_coupling_core PUBLIC lbm_solver)
set_target_properties(lbdem_coupling_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Random initial packings (2D disks in a channel) and the lbdem_pack tool.
add_library(lbdem_packing STATIC packing/random_packing.cpp)
target_include_directories(lbdem_packing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/packing)
add_executable(lbdem_pack packing/pack_disks_main.cpp)
target_link_libraries(lbdem_pack PRIVATE lbdem_packing)

add_library(fix_lbm_coupling STATIC
  fix_lb_mbb.cpp
  fix_lb_mbb_particles.cpp
  fix_lb_mbb_lubrication.cpp
  fix_lb_mbb_checks.cpp
  fix_lb_mbb_atoms.cpp
  fix_lb_mbb_output.cpp
  fix_lb_mbb_restart.cpp
  lbdem_styles.cpp
  liggghts_private_access.cpp
)
target_link_libraries(fix_lbm_coupling PUBLIC lbdem_coupling_core lbm_solver lbm_io LIGGGHTS::liggghts)
set_target_properties(fix_lbm_coupling PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(lbdem lbdem_main.cpp)
target_link_libraries(lbdem PRIVATE fix_lbm_coupling)

# Tests of this folder (units, options, decks run through lbdem).
include(${PROJECT_SOURCE_DIR}/tests/fix/lbdem_tests.cmake)
