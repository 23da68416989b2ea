# Tests of fix_lbm_coupling/: included from fix_lbm_coupling/CMakeLists.txt
# (they need the LIGGGHTS build), so that tests/CMakeLists.txt stays as it is.
#
#   units_table1     UnitConverter reproduces Table I's lattice column
#   lbdem_options    keyword, box and channel checks of the pure C++ pieces
#   random_packing   the initial packing reaches 50 % without overlaps
#   wall_lubrication, implicit_lubrication   the lubrication law and its
#                    implicit integration (stable at any DEM step)
#   adaptive_contact_check   the adaptive sub-cycle's contact test
#   lubrication_pair_list    the fix's own list of lubrication pairs
#   lb_mbb_doc_keywords      the doc page's keyword table is the parser's list
#   lbdem_*          decks run through lbdem: a pure-fluid channel, `clear`,
#                    and bad input that must fail with a message naming it

set(lbdem_tests_dir ${PROJECT_SOURCE_DIR}/tests)
set(lbdem_decks ${lbdem_tests_dir}/test_lbdem_decks)

# Engine-free pieces of the fix (lbdem_coupling_core), one program each.
function(lbdem_core_test name)
  add_executable(test_${name} ${lbdem_tests_dir}/test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE lbdem_coupling_core)
  add_test(NAME ${name} COMMAND test_${name})
endfunction()
lbdem_core_test(units_table1)
lbdem_core_test(lbdem_options)
lbdem_core_test(wall_lubrication)
lbdem_core_test(implicit_lubrication)
lbdem_core_test(adaptive_contact_check)
lbdem_core_test(lubrication_pair_list)
lbdem_core_test(lb_mbb_doc_keywords)
target_compile_definitions(test_lb_mbb_doc_keywords PRIVATE
  LBDEM_DOC_PAGE="${PROJECT_SOURCE_DIR}/fix_lbm_coupling/doc/fix_lb_mbb.md")

add_executable(test_random_packing ${lbdem_tests_dir}/test_random_packing.cpp)
target_link_libraries(test_random_packing PRIVATE lbdem_packing)
add_test(NAME random_packing COMMAND test_random_packing)

# The executable of an engine: lbdem (liggghts, the default) or lbdem_lammps.
function(lbdem_engine_executable out engine)
  if(NOT engine OR engine STREQUAL "liggghts")
    set(${out} $<TARGET_FILE:lbdem> PARENT_SCOPE)
  elseif(engine STREQUAL "lammps")
    set(${out} $<TARGET_FILE:lbdem_lammps> PARENT_SCOPE)
  else()
    message(FATAL_ERROR "unknown engine '${engine}' (liggghts or lammps)")
  endif()
endfunction()

# The tests that run under LAMMPS too: each lbdem_<x> below gets a twin
# lbdem_lammps_<x>, the same deck with the same expectations run by
# lbdem_lammps (the decks take their engine's words from examples/engines/).
set(LBDEM_LAMMPS_TWINS
  lbdem_poiseuille_2d lbdem_poiseuille_3d_trt lbdem_clear_loop
  lbdem_bad_keyword lbdem_bad_tau lbdem_bad_dt_and_tau lbdem_bad_box lbdem_bad_timestep lbdem_bad_lattice_3d
  lbdem_bad_unstable lbdem_bad_unstable_short_run lbdem_bad_second_fix lbdem_bad_overlap_wall
  lbdem_bad_pair_overlap lbdem_bad_lost_atom lbdem_bad_fast_particle lbdem_bad_gravity_deck
  lbdem_bad_gravity_missing lbdem_bad_particles
  lbdem_settling_sphere_quick lbdem_disk_in_shear lbdem_sphere_in_shear lbdem_momentum_conservation
  lbdem_momentum_conservation_force_average lbdem_disks_pass_in_shear
  lbdem_mpi_poiseuille_2d_x lbdem_mpi_channel_2d_xy lbdem_mpi_dense_channel_x lbdem_mpi_dense_channel_xy
  lbdem_mpi_box_3d_xz lbdem_restart_1to1 lbdem_restart_2to1 lbdem_restart_inside_cycle)

# With LBDEM_TWIN_ALL set, every test declared gets its twin but those in
# LBDEM_LIGGGHTS_ONLY.
# Declares the LAMMPS twin of test <name> (see LBDEM_LAMMPS_TWINS) by calling
# <function> again with ENGINE lammps (a function, not a macro: a macro
# would evaluate the patterns' backslashes once more).
function(lbdem_declare_lammps_twin function name)
  if(NOT arg_ENGINE AND TARGET lbdem_lammps AND NOT "${name}" IN_LIST LBDEM_LIGGGHTS_ONLY
     AND ("${name}" IN_LIST LBDEM_LAMMPS_TWINS OR LBDEM_TWIN_ALL))
    string(REGEX REPLACE "^lbdem_" "lbdem_lammps_" twin "${name}")
    cmake_language(CALL ${function} ${twin} ${ARGN} ENGINE lammps)
  endif()
endfunction()

# lbdem_deck_test(<name> <deck> success|failure PATTERNS <regex>... [VARS <name> <value>...]
#                 [ENGINE liggghts|lammps])
function(lbdem_deck_test name deck expect)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "ENGINE" "PATTERNS;VARS")
  lbdem_engine_executable(executable "${arg_ENGINE}")
  # Lists cross the command line as one argument with escaped separators.
  string(REPLACE ";" "\\;" patterns "${arg_PATTERNS}")
  string(REPLACE ";" "\\;" vars "${arg_VARS}")
  set(work_dir ${CMAKE_CURRENT_BINARY_DIR}/lbdem_tests/${name})
  file(MAKE_DIRECTORY ${work_dir})
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND}
      -DLBDEM=${executable} -DDECK=${deck} -DDECKS=${lbdem_decks}
      -DEXPECT=${expect} "-DPATTERNS=${patterns}" "-DVARS=${vars}"
      -P ${lbdem_tests_dir}/test_lbdem_run_deck.cmake
    WORKING_DIRECTORY ${work_dir})
  set_tests_properties(${name} PROPERTIES LABELS lbdem TIMEOUT 600)
  lbdem_declare_lammps_twin(lbdem_deck_test ${name} ${deck} ${expect} PATTERNS ${arg_PATTERNS} VARS ${arg_VARS})
endfunction()

# (a) a pure-fluid channel runs, reports its set-up and reaches Poiseuille flow.
lbdem_deck_test(lbdem_poiseuille_2d ${lbdem_decks}/in.poiseuille_2d success PATTERNS
  "D2Q9 lattice of 4 x 21 cells"
  "faces: x periodic, y walls"
  "tau = 1.1, nu = 1e-06 m\\^2/s -> nu_lattice = 0.2"
  "dt_LBM = 0.002 s"
  "body force density \\(5, 0, 0\\) N/m\\^3 -> \\(0.0002, 0, 0\\) lattice units"
  "U_max = G D\\^2 / \\(8 rho nu\\) = 0.00275625 m/s = 0.055125 lattice"
  "Re_0 = U_mean D / nu = 3.85875"
  "LBM step +DEM step +time \\[s\\] +max\\|u\\| \\[lat\\] +Mach +MLUPS"
  "fix lb/mbb: +4000 +4000 +8 "
  "run done: 4000 LBM steps"
  "poiseuille check: PASS")
lbdem_deck_test(lbdem_poiseuille_3d_trt ${lbdem_decks}/in.poiseuille_3d_trt success PATTERNS
  "D3Q19 lattice of 4 x 21 x 4 cells"
  "collision TRT \\(magic 0.1875\\)"
  "poiseuille check: PASS")
lbdem_deck_test(lbdem_table1_report ${lbdem_decks}/in.table1_report success PATTERNS
  "D2Q9 lattice of 500 x 100 cells, dx = 4e-05 m"
  "nu_lattice = 0.2"
  "dt_LBM = 0.00032 s, subcycle 150"
  "-> \\(4.8e-05, 0, 0\\) lattice units"
  "Re_0 = U_mean D / nu = 100[^.0-9]"
  "WARNING: Fix lb/mbb: the particle-free channel would reach lattice Mach number 0.5196 > mach_limit 0.5")

# (c) `clear`, then the fix again, inside a next/jump loop with include.
lbdem_deck_test(lbdem_clear_loop ${lbdem_decks}/in.clear_loop success PATTERNS
  "clear loop: pass 1 ran 20 LBM steps"
  "clear loop: pass 2 ran 20 LBM steps"
  "clear loop: pass 3 ran 20 LBM steps"
  "clear loop: done")

# (b) bad input: non-zero exit status and a message naming keyword and value.
lbdem_deck_test(lbdem_bad_keyword ${lbdem_decks}/in.bad_keyword failure PATTERNS
  "unknown keyword 'viscosity'")
lbdem_deck_test(lbdem_bad_tau ${lbdem_decks}/in.bad_tau failure PATTERNS
  "tau = 0.5 must be > 1/2")
lbdem_deck_test(lbdem_bad_dt_and_tau ${lbdem_decks}/in.bad_dt_and_tau failure PATTERNS
  "give either tau or dt, not both \\(got tau 1.1 and dt 0.002\\)")
lbdem_deck_test(lbdem_bad_box ${lbdem_decks}/in.bad_box failure PATTERNS
  "box length in x is 0.00041 m, which is 4.1 cells of dx = 0.0001 m; it must be a whole number of cells")
lbdem_deck_test(lbdem_bad_timestep ${lbdem_decks}/in.bad_timestep failure PATTERNS
  "the timestep is 0.002 s, but with dt_LBM = 0.002 s and subcycle 10 it must be dt_LBM / subcycle = 0.0002 s")
lbdem_deck_test(lbdem_bad_lattice_3d ${lbdem_decks}/in.bad_lattice_3d failure PATTERNS
  "lattice D2Q9 needs 'dimension 2', but the simulation has dimension 3")
lbdem_deck_test(lbdem_bad_unstable ${lbdem_decks}/in.bad_unstable failure PATTERNS
  "WARNING: Fix lb/mbb: all faces are periodic: nothing balances the body force"
  "ERROR: Fix lb/mbb: LBM unstable at step [0-9]+, cell \\([0-9]+, [0-9]+, 0\\): Mach number"
  "exceeds the limit 0.3"
  "DEM step [0-9]+, cell centre at \\([-0-9.e]+, [-0-9.e]+, 0\\) m")
# The same blow-up in a run that ends between two watchdog checks (at LBM
# step 250, Mach 0.35; the last check at 200 saw 0.28): the end of the run
# is checked too.
lbdem_deck_test(lbdem_bad_unstable_short_run ${lbdem_decks}/in.bad_unstable failure PATTERNS
  "ERROR: Fix lb/mbb: LBM unstable at step 250, cell \\([0-9]+, [0-9]+, 0\\): Mach number"
  VARS steps 250)
lbdem_deck_test(lbdem_bad_second_fix ${lbdem_decks}/in.bad_second_fix failure PATTERNS
  "a second fix lb/mbb \\(lb2\\) beside fix lb: one lattice per box; unfix lb first")
lbdem_deck_test(lbdem_bad_init_flow ${lbdem_decks}/in.bad_init_flow failure PATTERNS
  "init_flow couette needs one axis with walls on both faces \\('boundary f'\\), at least one of them moving \\(wall_velocity\\)")
lbdem_deck_test(lbdem_bad_init_flow_poiseuille ${lbdem_decks}/in.bad_init_flow failure PATTERNS
  "init_flow poiseuille needs a body force along the walls \\(gradP or force\\)" VARS init poiseuille)
lbdem_deck_test(lbdem_init_poiseuille ${lbdem_decks}/in.init_poiseuille success PATTERNS
  "init_flow poiseuille: the fluid starts with the steady channel profile between the y walls"
  "init_flow poiseuille check: PASS")
lbdem_deck_test(lbdem_bad_gravity ${lbdem_decks}/in.bad_gravity failure PATTERNS
  "gravity -9.81 m/s\\^2 along the walled y axis is -0.392 lattice units: the fluid's hydrostatic density would vary by 3 F L = 24.7 of rho_f across its 21 cells \\(at most 0.1\\)")
lbdem_deck_test(lbdem_bad_overlap_wall ${lbdem_decks}/in.bad_overlap_wall failure PATTERNS
  "atom 1 \\(radius 0.0003 m\\) at \\(0.0002, 0.0001, 0\\) m overlaps the wall at y = 0 m by 0.0002 m")
lbdem_deck_test(lbdem_bad_pair_overlap ${lbdem_decks}/in.bad_pair_overlap failure PATTERNS
  "atoms 1 and 2 overlap by 0.0001 m at the start")
lbdem_deck_test(lbdem_bad_lost_atom ${lbdem_decks}/in.bad_lost_atom failure PATTERNS
  "1 of the 1 atoms of group all were lost between LBM steps [0-9]+ and [0-9]+ .*atom 1 last at \\(0.0002, ")
lbdem_deck_test(lbdem_bad_fast_particle ${lbdem_decks}/in.bad_fast_particle failure PATTERNS
  "atom 1 moves 100 cells per LBM step on the lattice \\(Mach 173 > mach_limit 0.5\\)")
lbdem_deck_test(lbdem_tau_near_half ${lbdem_decks}/in.tau_near_half success PATTERNS
  "WARNING: Fix lb/mbb: tau = 0.5000000006 is within 0.01 of 1/2")
lbdem_deck_test(lbdem_weightless_fluid ${lbdem_decks}/in.weightless_fluid success PATTERNS
  "fluid_weight no: the fluid is weightless along walled axes"
  "weightless check: v / \\(g dt\\) = 0\\.(5|49999999999)")
lbdem_deck_test(lbdem_bad_gravity_deck ${lbdem_decks}/in.bad_gravity_deck failure PATTERNS
  "the deck's fix gravity \\(grav\\) applies \\(0, -9.81, 0\\) m/s\\^2 to the particles, but fix lb/mbb has gravity \\(0, -9.8, 0\\)")
lbdem_deck_test(lbdem_bad_gravity_missing ${lbdem_decks}/in.bad_gravity_deck failure PATTERNS
  "the deck's fix gravity \\(grav\\) applies \\(0, -9.81, 0\\) m/s\\^2 to the particles, but fix lb/mbb has gravity \\(0, 0, 0\\)"
  VARS keyword "lubrication yes")
lbdem_deck_test(lbdem_bad_particles ${lbdem_decks}/in.bad_particles failure PATTERNS
  "a particle of diameter 0.0022 m does not fit between the walls 0.0021 m apart along y")

# The example deck, short: it must run as it is.
lbdem_deck_test(lbdem_example_poiseuille_short ${PROJECT_SOURCE_DIR}/examples/poiseuille_fix/in.poiseuille
  success PATTERNS "Re_0 = U_mean D / nu = 4[^.0-9]" "run done: 200 LBM steps" VARS lbm_steps 200)

# Physics through lbdem (LIGGGHTS integrates the particles).
# Settling sphere (Appendix A2), quick: 50^3 box, r = 5, 6000 LBM steps
# (about 5 relaxation times of the box-scale flow, L^2 / (4 pi^2 nu)); the
# terminal velocity within 10 % of Stokes' law corrected for the periodic
# images (Hasimoto 1959; Sangani & Acrivos 1982). The full Table II cases
# (100^3, r = 5, 8, 10) need about 30000 LBM steps each: run the example
# deck with -var N 100 -var r 5|8|10 -var steps 30000.
lbdem_deck_test(lbdem_settling_sphere_quick ${PROJECT_SOURCE_DIR}/examples/settling_sphere/in.settling
  success PATTERNS "settling check: PASS" VARS N 50 r 5 steps 6000)
# The same with particle_boundary linear (interpolated bounce-back): the
# surface where the sphere crosses each link instead of a staircase; 0.977 of
# the reference against the staircase's 0.947, so a 4 % bound that the
# half-way sphere fails.
lbdem_deck_test(lbdem_settling_sphere_linear ${PROJECT_SOURCE_DIR}/examples/settling_sphere/in.settling
  success PATTERNS "settling check: PASS" VARS N 50 r 5 steps 6000 boundary linear tol 0.04)
# The same with the Galilean-invariant exchange and transitions (D3Q19):
# a translating sphere sees no difference (0.9775 against 0.9766).
lbdem_deck_test(lbdem_settling_sphere_galilean ${PROJECT_SOURCE_DIR}/examples/settling_sphere/in.settling
  success PATTERNS "settling check: PASS" VARS N 50 r 5 steps 6000 boundary linear exchange galilean tol 0.04)
# The same sphere as partially saturated cells (coupling psm): its solid
# fractions are exact to the quadrature's error (test solid_fraction), so
# its hydrodynamic radius is off by less than the staircase's; held to the
# interpolated surface's 4 %.
lbdem_deck_test(lbdem_settling_sphere_psm ${PROJECT_SOURCE_DIR}/examples/settling_sphere/in.settling
  success PATTERNS "coupling psm: particles are partially saturated cells" "settling check: PASS"
  VARS N 50 r 5 steps 6000 method psm tol 0.04)

# A free disk in channel flow with the Galilean-invariant exchange and the
# interpolated surface ends where it should from either side, not wherever
# the lattice pins it (tests/fix/test_free_disk_unpinned.sh). Its bound
# "within 0.05 of 0.477" is a regression bound: set after the laboratory
# frame's 0.036 offset had been measured (validation/README.md, "Regression
# bounds"); what the test is for is the two releases agreeing (0.005, a
# tenth of the pinning band of the standard coupling at d = 6).
add_test(NAME lbdem_free_disk_unpinned
  COMMAND bash ${lbdem_tests_dir}/fix/test_free_disk_unpinned.sh $<TARGET_FILE:lbdem>
          ${PROJECT_SOURCE_DIR}/validation/decks/in.migration ${CMAKE_CURRENT_BINARY_DIR}/lbdem_tests/free_disk_unpinned)
set_tests_properties(lbdem_free_disk_unpinned PROPERTIES LABELS lbdem PROCESSORS 2 TIMEOUT 900
  PASS_REGULAR_EXPRESSION "free disk unpinned: PASS")
# The same with the lattice moving at 0.75 U_max: within 0.01 of the lift's
# converged zero (laboratory frame: 0.036 off). Error model: the zero's
# resolution error (0.003, d = 6 to 24) and the laboratory-frame error at
# the disk's small speed across this lattice (at most 0.004, validation A3
# migration), 0.007, rounded up.
add_test(NAME lbdem_free_disk_frame
  COMMAND bash ${lbdem_tests_dir}/fix/test_free_disk_unpinned.sh $<TARGET_FILE:lbdem>
          ${PROJECT_SOURCE_DIR}/validation/decks/in.migration ${CMAKE_CURRENT_BINARY_DIR}/lbdem_tests/free_disk_frame
          0.75 0.01)
set_tests_properties(lbdem_free_disk_frame PROPERTIES LABELS lbdem PROCESSORS 2 TIMEOUT 900
  PASS_REGULAR_EXPRESSION "free disk unpinned: PASS")

# frame_velocity moves the lattice under a LIGGGHTS frame at rest: the same
# computation as moving LIGGGHTS' frame with sliding walls
# (tests/fix/test_lattice_frame.sh).
add_test(NAME lbdem_lattice_frame
  COMMAND bash ${lbdem_tests_dir}/fix/test_lattice_frame.sh $<TARGET_FILE:lbdem>
          ${PROJECT_SOURCE_DIR}/validation/decks/in.lift ${CMAKE_CURRENT_BINARY_DIR}/lbdem_tests/lattice_frame
          ${lbdem_decks}/in.sphere_in_shear)
set_tests_properties(lbdem_lattice_frame PROPERTIES LABELS lbdem PROCESSORS 2 TIMEOUT 600
  PASS_REGULAR_EXPRESSION "lattice frame: PASS")
lbdem_deck_test(lbdem_bad_frame ${lbdem_decks}/in.bad_frame failure PATTERNS
  "frame_velocity 0 0.001 0: the lattice frame may move along periodic axes only, but y has walls \\(0.001 m/s along it\\)")

# A neutrally buoyant disk at the centre of simple shear turns at half the
# shear rate (Stokes limit, d / H = 0.1, Re_p = 0.09, 16 cells per diameter), 2 %.
lbdem_deck_test(lbdem_disk_in_shear ${lbdem_decks}/in.disk_in_shear
  success PATTERNS "rotation check: PASS" VARS steps 30000)
# The same disk as partially saturated cells, to the same 2 %.
lbdem_deck_test(lbdem_disk_in_shear_psm ${lbdem_decks}/in.disk_in_shear
  success PATTERNS "coupling psm" "rotation check: PASS" VARS steps 30000 method psm)

# A neutrally buoyant sphere (D3Q19, d = 16 cells) at the centre of simple
# shear turns at half the shear rate: d / H = 0.1, Re_p = gamma_dot r^2 / nu
# = 0.1, periodic x and z of 4 d; the fluid starts with the linear profile
# (init_flow couette). Within 2 % of gamma_dot / 2, and within 1 % of the
# prediction corrected for the periodic images (1.6 % at 4 d; derivation in
# the deck), the walls and inertia; the torque on the sphere held still
# within 12.5 % of 8 pi mu a^3 gamma_dot / 2 (a third of a cell of
# hydrodynamic radius, cubed: validation A2's error model; it was 15 %, set
# after the 10.6 % deficit had been measured); the wall speed within 0.2 %.
# About 75 s on one core.
lbdem_deck_test(lbdem_sphere_in_shear ${lbdem_decks}/in.sphere_in_shear success PATTERNS
  "init_flow couette: the fluid starts with the linear profile between the y walls"
  "torque check: PASS" "rotation check: PASS" "wall speed check: PASS")
# The same sphere as partially saturated cells at tau = 1: the weight
# B(eps, tau) lets the fluid into the surface cells the more, the larger
# tau - 1/2, and at the deck's tau = 2 the held torque misses its bound
# (fix_lb_mbb.md, "Partially saturated cells"). The same checks and
# tolerances.
lbdem_deck_test(lbdem_sphere_in_shear_psm ${lbdem_decks}/in.sphere_in_shear success PATTERNS
  "coupling psm" "torque check: PASS" "rotation check: PASS" "wall speed check: PASS" VARS method psm tau 1.0)

# Two disks at rest in fluid at rest, 0.25 cell apart (examples/two_disks):
# no force between them. With the plain momentum exchange the missing links
# between their touching solid cells leave the rest pressure unbalanced and
# they attract with about 1 lattice force unit (the dense channel's
# clusters); with gauge_pressure yes (the default) the force is zero to round-off.
lbdem_deck_test(lbdem_two_disks_rest_pressure ${PROJECT_SOURCE_DIR}/examples/two_disks/in.two_disks
  success PATTERNS "two disks check: PASS"
  VARS held 1 V 1e-9 inline 0 gap 0.25 gauge yes lbm_steps 200 lambda 1)

# Total momentum of fluid and particles (with the impulse still in transit
# in LIGGGHTS' velocity-Verlet half step) is conserved to round-off: three
# disks crossing periodic faces, no external force, plain momentum exchange.
lbdem_deck_test(lbdem_momentum_conservation ${lbdem_decks}/in.momentum_conservation
  success PATTERNS "momentum check: PASS")
# The same with the interpolated particle boundary: the fluid loses c_i f_out
# and gains -c_i f_in on each link, what the exchange hands the particle.
lbdem_deck_test(lbdem_momentum_conservation_linear ${lbdem_decks}/in.momentum_conservation
  success PATTERNS "momentum check: PASS" VARS boundary linear)
# Partially saturated cells: the solid term's momentum is what collect()
# hands the particles, cell by cell, the fluid inside them included.
lbdem_deck_test(lbdem_momentum_conservation_psm ${lbdem_decks}/in.momentum_conservation
  success PATTERNS "coupling psm" "momentum check: PASS" VARS method psm)
# Force averaging (the default) is exactly conservative once the half of the
# newest load that it holds back is counted in transit (f_lb[13-15]).
lbdem_deck_test(lbdem_momentum_conservation_force_average ${lbdem_decks}/in.momentum_conservation
  success PATTERNS "momentum check: PASS" VARS average yes)
# The Galilean-invariant exchange conserves momentum on average only. A
# regression bound, not a validation: 0.02, over the 7.8e-3 measured
# (2026-12-21); an exchange that lost its relative frame drifts by far more.
lbdem_deck_test(lbdem_momentum_drift_galilean ${lbdem_decks}/in.momentum_conservation
  success PATTERNS "momentum check: PASS" VARS exchange galilean bound 0.02)

# dt_LBM from a lattice speed: 0.05 cells per step for 1 mm/s at dx = 0.1 mm
# is dt_LBM = 5e-3 s (tau = 2), and the fix sets the timestep the deck
# left at 2e-3 s; ten LBM steps then run.
lbdem_deck_test(lbdem_lattice_speed_sets_timestep ${lbdem_decks}/bad/in.channel success PATTERNS
  "lattice_speed 0.05 at 0.001 m/s: dt_LBM = u dx / U = 0.005 s, subcycle 1 -> the fix sets the timestep to dt_LBM / 1 = 0.005 s"
  "tau = 2, nu = 1e-06" "run done: 10 LBM steps"
  VARS args "dx 1e-4 rho 1000 nu 1e-6 lattice_speed 0.05 0.001 thermo 0" steps 10)

# subcycle auto from the Hertz contact time; the coarse Table I sub-cycle is reported.
lbdem_deck_test(lbdem_subcycle_auto ${lbdem_decks}/in.subcycle_auto success PATTERNS
  "subcycle auto: 342 DEM steps per LBM step"
  "Hertz contact time t_c = 9.358e-06 s at impact velocity 0.015 m/s: 10 DEM steps")
lbdem_deck_test(lbdem_subcycle_coarse_warning ${lbdem_decks}/in.subcycle_auto success PATTERNS
  "4.39 DEM steps of 2.133e-06 s \\(subcycle 150\\)"
  "WARNING: Fix lb/mbb: a Hertz contact spans only 4.39 DEM steps"
  VARS lambda_mode 150)

# Adaptive sub-cycle: a single disk far from walls runs its LBM steps as one
# DEM step each, and ends where the fixed sub-cycle puts it
# (decks/in.adaptive_vs_fixed runs the migration example both ways).
lbdem_deck_test(lbdem_adaptive_subcycle ${lbdem_decks}/in.adaptive_vs_fixed
  success PATTERNS "adaptive sub-cycle: [1-9][0-9]* LBM steps ran one DEM step" "adaptive check: PASS"
  VARS example ${PROJECT_SOURCE_DIR}/examples/single_particle_migration/in.migration)

# LIGGGHTS integrates a 2D disk with I = m r^2 / 2: sliding spin-up rate 2 mu g / r within 2 %.
lbdem_deck_test(lbdem_disk_inertia_2d ${lbdem_decks}/in.disk_inertia_2d success PATTERNS "disk inertia check: PASS")
# Under LAMMPS: `nve/sphere disc` (examples/engines/lammps/words.lmp) gives the
# disk's inertia, told from a sphere's (ratio 0.8) by the midpoint 0.9.
if(TARGET lbdem_lammps)
  lbdem_deck_test(lbdem_lammps_disk_inertia_2d ${lbdem_decks}/in.disk_inertia_2d success
    PATTERNS "disk inertia check: PASS" VARS tol 0.1 ENGINE lammps)
endif()

# MPI: the same deck on 1 rank and on a rank grid agrees to round-off
# (particle positions and velocities summed, fluid momentum, largest speed,
# held force after 300 LBM steps with particles crossing the rank faces).
find_program(LBDEM_MPIEXEC NAMES mpirun mpiexec REQUIRED)
# -DVARS=name;value;... for a test script, its separators escaped so that the
# list crosses the command line as one argument (empty without VARS).
function(lbdem_vars_define out vars)
  set(define "")
  if(vars)
    string(REPLACE ";" "\\;" escaped "${vars}")
    set(define "-DVARS=${escaped}")
  endif()
  set(${out} "${define}" PARENT_SCOPE)
endfunction()
# lbdem_mpi_test(name deck px py pz [TOL t] [VARS name value ...] [ENGINE e]): round-off
# (1e-9) unless TOL says otherwise.
function(lbdem_mpi_test name deck px py pz)
  cmake_parse_arguments(PARSE_ARGV 5 arg "" "TOL;ENGINE" "VARS")
  lbdem_engine_executable(executable "${arg_ENGINE}")
  if(NOT arg_TOL)
    set(arg_TOL 1e-9)
  endif()
  lbdem_vars_define(vars_arg "${arg_VARS}")
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DLBDEM=${executable}
      "-DMPIRUN=${LBDEM_MPIEXEC}\\;--allow-run-as-root\\;--oversubscribe" -DDECK=${deck}
      "-DGRID=${px}\\;${py}\\;${pz}" -DREL_TOL=${arg_TOL} ${vars_arg}
      -P ${lbdem_tests_dir}/test_lbdem_mpi_compare.cmake)
  set_tests_properties(${name} PROPERTIES LABELS lbdem PROCESSORS 2)
  lbdem_declare_lammps_twin(lbdem_mpi_test ${name} ${deck} ${px} ${py} ${pz} TOL ${arg_TOL} VARS ${arg_VARS})
endfunction()
lbdem_mpi_test(lbdem_mpi_poiseuille_2d_x ${lbdem_decks}/in.mpi_poiseuille_2d 2 1 1)
lbdem_mpi_test(lbdem_mpi_poiseuille_2d_y ${lbdem_decks}/in.mpi_poiseuille_2d 1 2 1)
lbdem_mpi_test(lbdem_mpi_init_poiseuille_y ${lbdem_decks}/in.init_poiseuille 1 2 1)
lbdem_mpi_test(lbdem_mpi_channel_2d_x ${lbdem_decks}/in.mpi_channel_2d 2 1 1)
lbdem_mpi_test(lbdem_mpi_channel_2d_y ${lbdem_decks}/in.mpi_channel_2d 1 2 1)
lbdem_mpi_test(lbdem_mpi_channel_2d_xy ${lbdem_decks}/in.mpi_channel_2d 2 2 1)
# The dense channel with each exchange on the staircase, and with the
# deck's default, the interpolated surface, whose links interpolate across
# rank faces through the ghost layer: all to round-off (linear: measured
# 5.6e-14; 6.3e-3 when those links fell back to half-way).
lbdem_mpi_test(lbdem_mpi_dense_channel_x ${lbdem_decks}/in.mpi_dense_channel 2 1 1
  VARS coupling "exchange standard particle_boundary halfway")
lbdem_mpi_test(lbdem_mpi_dense_channel_xy ${lbdem_decks}/in.mpi_dense_channel 2 2 1
  VARS coupling "exchange galilean particle_boundary halfway")
lbdem_mpi_test(lbdem_mpi_dense_channel_linear_x ${lbdem_decks}/in.mpi_dense_channel 2 1 1)
# Partially saturated cells: each rank covers its own cells of a disk on
# the rank face (through the ghost atom), the owner sums the loads.
lbdem_mpi_test(lbdem_mpi_dense_channel_psm_x ${lbdem_decks}/in.mpi_dense_channel 2 1 1
  VARS coupling "coupling psm")
lbdem_mpi_test(lbdem_mpi_dense_channel_psm_frame_y ${lbdem_decks}/in.mpi_dense_channel 1 2 1
  VARS coupling "coupling psm" frame 0.75)
# The deck's moving lattice frame on 1 x 2 ranks: particles near the rank
# face are ghosts from the other rank, images across the moving lattice's x
# faces are the fix's own (measured 8.1e-13; 2.4e-4 with half-way links at
# rank faces).
lbdem_mpi_test(lbdem_mpi_dense_channel_frame_y ${lbdem_decks}/in.mpi_dense_channel 1 2 1
  VARS frame 0.75)
lbdem_mpi_test(lbdem_mpi_box_3d_x ${lbdem_decks}/in.mpi_box_3d 2 1 1)

# Both engines on the same scene: the dense channel's 44 disks (200 LBM
# steps, no contact yet) and the 3D box's spheres give the same particles and
# fluid to round-off (1e-9, as 1 rank against 2) under LIGGGHTS and LAMMPS.
function(lbdem_engines_agree_test name deck)
  if(NOT TARGET lbdem_lammps)
    return()
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DLIGGGHTS_EXE=$<TARGET_FILE:lbdem> -DLAMMPS_EXE=$<TARGET_FILE:lbdem_lammps>
      -DDECK=${deck} -DREL_TOL=1e-9 -P ${lbdem_tests_dir}/test_lbdem_engines_agree.cmake)
  set_tests_properties(${name} PROPERTIES LABELS lbdem)
endfunction()
lbdem_engines_agree_test(lbdem_engines_agree_dense_channel ${lbdem_decks}/in.mpi_dense_channel)
lbdem_engines_agree_test(lbdem_engines_agree_box_3d ${lbdem_decks}/in.mpi_box_3d)
lbdem_mpi_test(lbdem_mpi_box_3d_xz ${lbdem_decks}/in.mpi_box_3d 2 1 2)
# Spheres as partially saturated cells across rank faces in x and z.
lbdem_mpi_test(lbdem_mpi_box_3d_psm_xz ${lbdem_decks}/in.mpi_box_3d 2 1 2 VARS method psm)

# threads 2 against threads 1: the same numbers exactly (the fluid loops
# share cells, the links' particles are dealt out in contiguous ranges and
# joined in order). The dense channel's 44 disks take the threaded link
# path; the 3D box, with few spheres, the serial one beside a threaded
# kernel.
function(lbdem_threads_test name deck)
  cmake_parse_arguments(arg "" "" "VARS" ${ARGN})
  lbdem_vars_define(vars_arg "${arg_VARS}")
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DLBDEM=$<TARGET_FILE:lbdem> -DDECK=${deck} ${vars_arg}
      -P ${lbdem_tests_dir}/test_lbdem_threads_compare.cmake)
  set_tests_properties(${name} PROPERTIES LABELS lbdem PROCESSORS 2)
endfunction()
lbdem_threads_test(lbdem_threads_dense_channel ${lbdem_decks}/in.mpi_dense_channel)
lbdem_threads_test(lbdem_threads_dense_channel_halfway ${lbdem_decks}/in.mpi_dense_channel
  VARS coupling "exchange standard particle_boundary halfway refill eq_neq")
lbdem_threads_test(lbdem_threads_box_3d ${lbdem_decks}/in.mpi_box_3d)
# Partially saturated cells: the cell list is split over the threads.
lbdem_threads_test(lbdem_threads_dense_channel_psm ${lbdem_decks}/in.mpi_dense_channel
  VARS coupling "coupling psm")

# Two disks pass each other in shear and part again (the reference pressure
# across unresolved gaps; without it they are pulled together and blow up).
lbdem_deck_test(lbdem_disks_pass_in_shear ${lbdem_decks}/in.disks_pass_in_shear success PATTERNS
  "disks pass in shear: PASS")

# Pair lubrication through the fix (lub_pairs, the fix's own pair list,
# integrated implicitly): it resists the approach of the two passing disks,
# so their closest gap is larger with it than without (1.14 against 0.98
# cells); under both engines.
function(lbdem_lub_pairs_test name engine)
  lbdem_engine_executable(executable "${engine}")
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DLBDEM=${executable} -DDECK=${lbdem_decks}/in.disks_pass_in_shear
      -DDECKS=${lbdem_decks} "-DREGEX=the gap fell to ([0-9.eE+-]+) cells"
      "-DVARS_A=extra\;lub_pairs no lub_cutoff 2" "-DVARS_B=extra\;lub_pairs yes lub_cutoff 2"
      -P ${lbdem_tests_dir}/test_lbdem_more_than.cmake)
  set_tests_properties(${name} PROPERTIES LABELS lbdem)
endfunction()
lbdem_lub_pairs_test(lbdem_lub_pairs_keep_disks_apart liggghts)
if(TARGET lbdem_lammps)
  lbdem_lub_pairs_test(lbdem_lammps_lub_pairs_keep_disks_apart lammps)
endif()

# Restarts (write_restart / read_restart with the fluid checkpoint).
include(${PROJECT_SOURCE_DIR}/tests/restart/lbdem_restart_tests.cmake)
# A full disk while writing fields or checkpoints: the message, no crash.
include(${PROJECT_SOURCE_DIR}/tests/io/lbdem_full_disk_tests.cmake)

# mass_correction: the mean fluid density of the dense channel stays at
# rho_f (relative change below 1e-9 after 200 LBM steps; without the
# correction it drifts by 1.2e-7 in that time).
lbdem_deck_test(lbdem_mass_correction ${lbdem_decks}/in.mpi_dense_channel success PATTERNS
  "fluid mean density: [^\n]* relative change (-?[0-9.]+e-(1[0-9]|[2-9][0-9])|-?0)\n")

include(${PROJECT_SOURCE_DIR}/tests/fix/lbdem_bad_input_tests.cmake)

# fix lb/mbb as a LAMMPS plugin, when it is built (LBDEM_LAMMPS_PLUGIN).
include(${PROJECT_SOURCE_DIR}/tests/fix/lammps_plugin_tests.cmake)
