# Bad input and faults that lbdem refuses (or warns about, or accepts on
# purpose), one deck test each; included from tests/fix/lbdem_tests.cmake,
# whose lbdem_deck_test() it uses. The decks are in tests/test_lbdem_decks/bad/;
# most take the case as -var values (VARS), so that one deck serves many.
#
# tests/README.md lists every one of them, and the bad-input tests declared
# in lbdem_tests.cmake and restart/lbdem_restart_tests.cmake, in one table
# written by tests/bad_input_table.py from these files; the test
# lbdem_bad_input_table fails when the table is out of date. A row comes from
# a line
#   #: <test> | <bad input or fault> | <keyword or command> [| not by name]
# anywhere in these files; every failure test and every test that expects a
# WARNING needs one ("not by name": the message does not name the input).

get_directory_property(lbdem_tests_before TESTS)
set(bad_decks ${lbdem_decks}/bad)
set(bad_work ${CMAKE_CURRENT_BINARY_DIR}/lbdem_tests)
set(bad_base "dx 1e-4 rho 1000 nu 1e-6")  # the keywords every fix line needs (but tau or dt)
# Every test below has a LAMMPS twin (lbdem_lammps_bad_*, the same deck and
# message) but these, whose input is LIGGGHTS' own or which read files a
# LIGGGHTS run wrote.
set(LBDEM_TWIN_ALL ON)
set(LBDEM_LIGGGHTS_ONLY
  lbdem_bad_restart_layout lbdem_bad_make_layout2_restart lbdem_bad_warned_restart_without_checkpoint)

# lbdem_bad_mpi_deck_test(<name> <ranks> <deck> failure PATTERNS <regex>... [VARS <name> <value>...]):
# lbdem_deck_test() on <ranks> MPI ranks.
function(lbdem_bad_mpi_deck_test name ranks deck expect)
  cmake_parse_arguments(PARSE_ARGV 4 arg "" "" "PATTERNS;VARS")
  string(REPLACE ";" "\\;" patterns "${arg_PATTERNS}")
  string(REPLACE ";" "\\;" vars "${arg_VARS}")
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lbdem_tests/${name})
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DDECK=${deck} -DDECKS=${lbdem_decks} -DEXPECT=${expect}
      "-DLBDEM=${LBDEM_MPIEXEC}\\;--allow-run-as-root\\;--oversubscribe\\;-np\\;${ranks}\\;$<TARGET_FILE:lbdem>"
      "-DPATTERNS=${patterns}" "-DVARS=${vars}" -P ${lbdem_tests_dir}/test_lbdem_run_deck.cmake
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lbdem_tests/${name})
  set_tests_properties(${name} PROPERTIES LABELS lbdem PROCESSORS ${ranks} TIMEOUT 600)
endfunction()

# Rows of the tests declared in lbdem_tests.cmake and lbdem_restart_tests.cmake.
#: lbdem_bad_keyword | an unknown keyword | fix lb/mbb keywords
#: lbdem_bad_tau | tau = 1/2 (zero viscosity) | tau
#: lbdem_bad_dt_and_tau | both tau and dt | tau, dt
#: lbdem_bad_box | a box length that is not a whole number of cells | region / dx
#: lbdem_bad_timestep | a DEM timestep other than dt_LBM / subcycle | timestep
#: lbdem_bad_lattice_3d | D2Q9 in a 3D simulation | lattice, dimension
#: lbdem_bad_unstable | a blow-up: lattice Mach number above mach_limit | mach_limit (watchdog)
#: lbdem_bad_unstable_short_run | a blow-up after the last periodic watchdog check | run (watchdog at the run's end)
#: lbdem_bad_second_fix | a second fix lb/mbb on the box | fix lb/mbb
#: lbdem_bad_init_flow | init_flow couette without a moving wall | init_flow, wall_velocity
#: lbdem_bad_init_flow_poiseuille | init_flow poiseuille without a body force | init_flow, gradP / force
#: lbdem_bad_gravity | fluid weight whose hydrostatic density varies by more than 0.1 | gravity
#: lbdem_bad_overlap_wall | a particle overlapping a wall at the start | create_atoms / boundary f
#: lbdem_bad_pair_overlap | two particles overlapping at the start | create_atoms
#: lbdem_bad_lost_atom | an atom lost through a wall during the run | (LIGGGHTS drops it)
#: lbdem_bad_fast_particle | a particle faster than mach_limit on the lattice | velocity / mach_limit
#: lbdem_bad_gravity_deck | gravity other than the deck's fix gravity | gravity, fix gravity
#: lbdem_bad_gravity_missing | fix gravity without the gravity keyword | gravity, fix gravity
#: lbdem_bad_particles | a particle wider than the channel | set diameter
#: lbdem_bad_frame | a lattice frame moving across walls | frame_velocity
#: lbdem_bad_restart_size | a checkpoint of another lattice size | restart_from
#: lbdem_bad_restart_step | a checkpoint of another DEM step than the simulation | restart_from
#: lbdem_bad_restart_frame | a checkpoint of another lattice frame | restart_from, frame_velocity
#: lbdem_bad_restart_coupling | a checkpoint of the other coupling method | restart_from, coupling
#: lbdem_bad_restart_missing | a checkpoint file that does not exist | restart_from
#: lbdem_bad_restart_truncated | a truncated checkpoint file | restart_from
#: lbdem_bad_restart_lbm_step | a checkpoint of another LBM step than the restart file | restart_from, read_restart
#: lbdem_tau_near_half | tau within 0.01 of 1/2 | tau / dt
#: lbdem_table1_report | a channel that would exceed mach_limit | gradP, mach_limit
#: lbdem_subcycle_coarse_warning | a Hertz contact resolved by fewer than 10 DEM steps | subcycle
#: lbdem_weightless_fluid | gravity at a dt_LBM the weighted fluid refuses, with fluid_weight no | gravity, fluid_weight

# (a) Keywords and values, at the fix line (bad/in.channel, -var args).
#: lbdem_bad_opt_not_a_number | a value that is not a number | tau
lbdem_deck_test(lbdem_bad_opt_not_a_number ${bad_decks}/in.channel failure PATTERNS
  "keyword 'tau' needs a number, got 'abc'" VARS args "${bad_base} tau abc")
#: lbdem_bad_opt_nan | a value that is not finite | tau
lbdem_deck_test(lbdem_bad_opt_nan ${bad_decks}/in.channel failure PATTERNS
  "keyword 'tau' needs a number, got 'nan'" VARS args "${bad_base} tau nan")
#: lbdem_bad_opt_not_an_integer | a fraction where a whole number is needed | checkpoint
lbdem_deck_test(lbdem_bad_opt_not_an_integer ${bad_decks}/in.channel failure PATTERNS
  "keyword 'checkpoint' needs an integer, got '1.5'" VARS args "${bad_base} tau 1.1 checkpoint 1.5")
#: lbdem_bad_opt_subcycle_fraction | a fractional sub-cycle | subcycle
lbdem_deck_test(lbdem_bad_opt_subcycle_fraction ${bad_decks}/in.channel failure PATTERNS
  "keyword 'subcycle' needs an integer, got '2.5'" VARS args "${bad_base} tau 1.1 subcycle 2.5")
#: lbdem_bad_opt_yes_no | neither yes nor no | force_average
lbdem_deck_test(lbdem_bad_opt_yes_no ${bad_decks}/in.channel failure PATTERNS
  "keyword 'force_average' takes yes or no, got 'maybe'" VARS args "${bad_base} tau 1.1 force_average maybe")
#: lbdem_bad_opt_value_missing | a keyword at the end of the line without its value | restart_from
lbdem_deck_test(lbdem_bad_opt_value_missing ${bad_decks}/in.channel failure PATTERNS
  "keyword 'restart_from' needs 1 value, got 0" VARS args "${bad_base} tau 1.1 restart_from")
#: lbdem_bad_opt_tau_missing_value | tau without its value | tau
lbdem_deck_test(lbdem_bad_opt_tau_missing_value ${bad_decks}/in.channel failure PATTERNS
  "keyword 'tau' needs 1 value, got 0" VARS args "${bad_base} tau")
#: lbdem_bad_opt_force_two_values | a vector keyword with two of its three values | force
lbdem_deck_test(lbdem_bad_opt_force_two_values ${bad_decks}/in.channel failure PATTERNS
  "keyword 'force' needs 3 values, got 2" VARS args "${bad_base} tau 1.1 force 1 2")
#: lbdem_bad_opt_given_twice | a keyword given twice | tau
lbdem_deck_test(lbdem_bad_opt_given_twice ${bad_decks}/in.channel failure PATTERNS
  "keyword 'tau' is given twice \\(tau 1.2 repeats an earlier one\\)" VARS args "${bad_base} tau 1.1 tau 1.2")
#: lbdem_bad_opt_dx_missing | no lattice spacing | dx
lbdem_deck_test(lbdem_bad_opt_dx_missing ${bad_decks}/in.channel failure PATTERNS
  "missing keyword 'dx'" VARS args "rho 1000 nu 1e-6 tau 1.1")
#: lbdem_bad_opt_no_time_step | none of tau, dt and lattice_speed | tau, dt, lattice_speed
lbdem_deck_test(lbdem_bad_opt_no_time_step ${bad_decks}/in.channel failure PATTERNS
  "missing keyword 'tau', 'dt' or 'lattice_speed'" VARS args "${bad_base}")
#: lbdem_bad_opt_lattice_speed_and_tau | both lattice_speed and tau | lattice_speed, tau
lbdem_deck_test(lbdem_bad_opt_lattice_speed_and_tau ${bad_decks}/in.channel failure PATTERNS
  "give one of tau, dt and lattice_speed \\(got lattice_speed 0.05 0.001 and tau 1.1\\)"
  VARS args "${bad_base} lattice_speed 0.05 0.001 tau 1.1")
#: lbdem_bad_opt_lattice_speed_mach | a lattice speed at or above the Mach limit | lattice_speed
lbdem_deck_test(lbdem_bad_opt_lattice_speed_mach ${bad_decks}/in.channel failure PATTERNS
  "lattice_speed 0.3 is Mach 0.52 \\(u / c_s, c_s = 1/sqrt 3\\), above mach_limit = 0.5"
  VARS args "${bad_base} lattice_speed 0.3 0.001")
#: lbdem_bad_opt_dx_negative | a negative lattice spacing | dx
lbdem_deck_test(lbdem_bad_opt_dx_negative ${bad_decks}/in.channel failure PATTERNS
  "dx = -1e-4 must be > 0 \\[m\\]" VARS args "dx -1e-4 rho 1000 nu 1e-6 tau 1.1")
#: lbdem_bad_opt_rho_zero | a fluid density of zero | rho
lbdem_deck_test(lbdem_bad_opt_rho_zero ${bad_decks}/in.channel failure PATTERNS
  "rho = 0 must be > 0 \\[kg/m\\^3\\]" VARS args "dx 1e-4 rho 0 nu 1e-6 tau 1.1")
#: lbdem_bad_opt_nu_negative | a negative viscosity | nu
lbdem_deck_test(lbdem_bad_opt_nu_negative ${bad_decks}/in.channel failure PATTERNS
  "nu = -1 must be > 0 \\[m\\^2/s\\]" VARS args "dx 1e-4 rho 1000 nu -1 tau 1.1")
#: lbdem_bad_opt_dt_zero | an LBM time step of zero | dt
lbdem_deck_test(lbdem_bad_opt_dt_zero ${bad_decks}/in.channel failure PATTERNS
  "dt = 0 must be > 0 \\[s\\]" VARS args "${bad_base} dt 0")
#: lbdem_bad_opt_mach_limit_zero | a Mach limit of zero | mach_limit
lbdem_deck_test(lbdem_bad_opt_mach_limit_zero ${bad_decks}/in.channel failure PATTERNS
  "mach_limit = 0 must be > 0" VARS args "${bad_base} tau 1.1 mach_limit 0")
#: lbdem_bad_opt_lattice_unknown | an unknown lattice | lattice
lbdem_deck_test(lbdem_bad_opt_lattice_unknown ${bad_decks}/in.channel failure PATTERNS
  "lattice 'D3Q27' is not known \\(D2Q9 or D3Q19\\)" VARS args "${bad_base} tau 1.1 lattice D3Q27")
#: lbdem_bad_opt_collision_unknown | an unknown collision operator | collision
lbdem_deck_test(lbdem_bad_opt_collision_unknown ${bad_decks}/in.channel failure PATTERNS
  "collision 'mrt' is not known \\(bgk or trt\\)" VARS args "${bad_base} tau 1.1 collision mrt")
#: lbdem_bad_opt_magic_without_trt | the TRT magic parameter with BGK | magic, collision
lbdem_deck_test(lbdem_bad_opt_magic_without_trt ${bad_decks}/in.channel failure PATTERNS
  "keyword 'magic' \\(= 0.2\\) is a TRT parameter: it needs 'collision trt'" VARS args "${bad_base} tau 1.1 magic 0.2")
#: lbdem_bad_opt_subcycle_zero | a sub-cycle of zero DEM steps | subcycle
lbdem_deck_test(lbdem_bad_opt_subcycle_zero ${bad_decks}/in.channel failure PATTERNS
  "subcycle = 0 must be an integer from 1 to 1000000" VARS args "${bad_base} tau 1.1 subcycle 0")
#: lbdem_bad_opt_contact_steps_zero | zero DEM steps per contact | contact_steps
lbdem_deck_test(lbdem_bad_opt_contact_steps_zero ${bad_decks}/in.channel failure PATTERNS
  "contact_steps = 0 must be an integer from 1 to 100000" VARS args "${bad_base} tau 1.1 contact_steps 0")
#: lbdem_bad_opt_thermo_negative | a negative progress interval | thermo
lbdem_deck_test(lbdem_bad_opt_thermo_negative ${bad_decks}/in.channel failure PATTERNS
  "thermo = -1 must be >= 0" VARS args "${bad_base} tau 1.1 thermo -1")
#: lbdem_bad_opt_fields_negative | a negative field-output interval | fields
lbdem_deck_test(lbdem_bad_opt_fields_negative ${bad_decks}/in.channel failure PATTERNS
  "fields = -1 must be >= 0" VARS args "${bad_base} tau 1.1 fields -1")
#: lbdem_bad_opt_checkpoint_negative | a negative checkpoint interval | checkpoint
lbdem_deck_test(lbdem_bad_opt_checkpoint_negative ${bad_decks}/in.channel failure PATTERNS
  "checkpoint = -5 must be >= 0" VARS args "${bad_base} tau 1.1 checkpoint -5")
#: lbdem_bad_opt_mass_correction_negative | a negative mass-correction interval | mass_correction
lbdem_deck_test(lbdem_bad_opt_mass_correction_negative ${bad_decks}/in.channel failure PATTERNS
  "mass_correction = -1 must be >= 0" VARS args "${bad_base} tau 1.1 mass_correction -1")
#: lbdem_bad_opt_threads_negative | a negative thread count | threads
lbdem_deck_test(lbdem_bad_opt_threads_negative ${bad_decks}/in.channel failure PATTERNS
  "threads = -1 must be between 0 and 4096" VARS args "${bad_base} tau 1.1 threads -1")
#: lbdem_bad_opt_threads_too_many | more than 4096 threads | threads
lbdem_deck_test(lbdem_bad_opt_threads_too_many ${bad_decks}/in.channel failure PATTERNS
  "threads = 5000 must be" VARS args "${bad_base} tau 1.1 threads 5000")
#: lbdem_bad_opt_coupling_unknown | an unknown coupling method | coupling
lbdem_deck_test(lbdem_bad_opt_coupling_unknown ${bad_decks}/in.channel failure PATTERNS
  "coupling 'ibm' is not known \\(mbb: modified bounce-back, or psm: partially saturated cells\\)" VARS args "${bad_base} tau 1.1 coupling ibm")
#: lbdem_bad_warned_psm_with_refill | bounce-back keywords with coupling psm | coupling, refill, exchange
lbdem_deck_test(lbdem_bad_warned_psm_with_refill ${bad_decks}/in.channel success PATTERNS
  "WARNING: Fix lb/mbb: coupling psm: refill, exchange belong to the bounce-back coupling \\(coupling mbb\\) and have no effect"
  VARS args "${bad_base} tau 1.1 coupling psm refill eq_neq exchange galilean" steps 1)
#: lbdem_bad_psm_fluid_weight | coupling psm with the fluid's weight along a walled axis (no buoyancy would reach the particles) | coupling, fluid_weight, gravity
lbdem_deck_test(lbdem_bad_psm_fluid_weight ${lbdem_decks}/in.weightless_fluid failure PATTERNS
  "coupling psm with gravity \\(-9.81 m/s\\^2 along y, a walled axis\\) and fluid_weight yes: the fluid inside a partially saturated particle cannot stratify"
  VARS weight yes extra "coupling psm")
#: lbdem_bad_opt_refill_unknown | an unknown refill method | refill
lbdem_deck_test(lbdem_bad_opt_refill_unknown ${bad_decks}/in.channel failure PATTERNS
  "refill 'neq' is not known \\(eq or eq_neq\\)" VARS args "${bad_base} tau 1.1 refill neq")
#: lbdem_bad_opt_exchange_unknown | an unknown momentum exchange | exchange
lbdem_deck_test(lbdem_bad_opt_exchange_unknown ${bad_decks}/in.channel failure PATTERNS
  "exchange 'fancy' is not known \\(standard or galilean\\)" VARS args "${bad_base} tau 1.1 exchange fancy")
#: lbdem_bad_opt_particle_boundary_unknown | an unknown particle boundary | particle_boundary
lbdem_deck_test(lbdem_bad_opt_particle_boundary_unknown ${bad_decks}/in.channel failure PATTERNS
  "particle_boundary 'curved' is not known \\(halfway or linear\\)" VARS args "${bad_base} tau 1.1 particle_boundary curved")
#: lbdem_bad_opt_init_flow_unknown | an unknown initial flow | init_flow
lbdem_deck_test(lbdem_bad_opt_init_flow_unknown ${bad_decks}/in.channel failure PATTERNS
  "init_flow 'linear' is not known \\(rest, couette or poiseuille\\)" VARS args "${bad_base} tau 1.1 init_flow linear")
#: lbdem_bad_opt_fields_units_unknown | unknown field units | fields_units
lbdem_deck_test(lbdem_bad_opt_fields_units_unknown ${bad_decks}/in.channel failure PATTERNS
  "fields_units 'cgs' is not known \\(si, lattice or both\\)" VARS args "${bad_base} tau 1.1 fields_units cgs")
#: lbdem_bad_opt_fields_dir_empty | an empty folder name | fields_dir
lbdem_deck_test(lbdem_bad_opt_fields_dir_empty ${bad_decks}/in.channel failure PATTERNS
  "fields_dir needs a folder name" VARS args "${bad_base} tau 1.1 fields_dir \"\"")
#: lbdem_bad_opt_checkpoint_file_empty | an empty checkpoint file name | checkpoint_file
lbdem_deck_test(lbdem_bad_opt_checkpoint_file_empty ${bad_decks}/in.channel failure PATTERNS
  "checkpoint_file needs a file name" VARS args "${bad_base} tau 1.1 checkpoint_file \"\"")
#: lbdem_bad_opt_restart_from_empty | an empty checkpoint name to restart from | restart_from
lbdem_deck_test(lbdem_bad_opt_restart_from_empty ${bad_decks}/in.channel failure PATTERNS
  "restart_from needs a file name" VARS args "${bad_base} tau 1.1 restart_from \"\"")
#: lbdem_bad_opt_wall_face_unknown | an unknown box face | wall_velocity
lbdem_deck_test(lbdem_bad_opt_wall_face_unknown ${bad_decks}/in.channel failure PATTERNS
  "wall_velocity face 'top' is not known \\(xlo, xhi, ylo, yhi, zlo, zhi\\)" VARS args "${bad_base} tau 1.1 wall_velocity top 1 0 0")
#: lbdem_bad_opt_wall_face_twice | one face's wall velocity given twice | wall_velocity
lbdem_deck_test(lbdem_bad_opt_wall_face_twice ${bad_decks}/in.channel failure PATTERNS
  "wall_velocity for face 'ylo' is given twice" VARS args "${bad_base} tau 1.1 wall_velocity ylo 1 0 0 wall_velocity ylo 2 0 0")
#: lbdem_bad_opt_wall_normal | a wall moving along its normal | wall_velocity
lbdem_deck_test(lbdem_bad_opt_wall_normal ${bad_decks}/in.channel failure PATTERNS
  "wall_velocity ylo has a component normal to the wall \\(1 m/s\\): walls may only slide" VARS args "${bad_base} tau 1.1 wall_velocity ylo 0 1 0")
#: lbdem_bad_opt_gradP_and_force | both gradP and force | gradP, force
lbdem_deck_test(lbdem_bad_opt_gradP_and_force ${bad_decks}/in.channel failure PATTERNS
  "give either gradP or force, not both \\(got gradP 1 and force 1 0 0\\)" VARS args "${bad_base} tau 1.1 gradP 1 force 1 0 0")
#: lbdem_bad_opt_lub_gap_above_cutoff | a smallest lubrication gap above the cut-off | lub_min_gap, lub_cutoff
lbdem_deck_test(lbdem_bad_opt_lub_gap_above_cutoff ${bad_decks}/in.channel failure PATTERNS
  "lub_min_gap = 2 must be below lub_cutoff = 1" VARS args "${bad_base} tau 1.1 lub_min_gap 2")

# (b) Keywords against the box and the deck: at the fix line, or when the
# run starts (bad/in.channel with steps, before_run).
#: lbdem_bad_force_z_2d | a body force along z in 2D | force
lbdem_deck_test(lbdem_bad_force_z_2d ${bad_decks}/in.channel failure PATTERNS
  "force has a z component \\(1 N/m\\^3\\) in a 2D \\(D2Q9\\) simulation" VARS args "${bad_base} tau 1.1 force 0 0 1")
#: lbdem_bad_wall_velocity_periodic | a moving wall on a periodic face | wall_velocity
lbdem_deck_test(lbdem_bad_wall_velocity_periodic ${bad_decks}/in.channel failure PATTERNS
  "wall_velocity xlo: that face is periodic, not a wall" VARS args "${bad_base} tau 1.1 wall_velocity xlo 0 1 0")
#: lbdem_bad_frame_z_2d | a 2D lattice frame moving along z | frame_velocity
lbdem_deck_test(lbdem_bad_frame_z_2d ${bad_decks}/in.channel failure PATTERNS
  "frame_velocity 0 0 0.001: a 2D lattice cannot move along z \\(0.001 m/s\\)" VARS args "${bad_base} tau 1.1 frame_velocity 0 0 1e-3")
#: lbdem_bad_init_poiseuille_across | init_flow poiseuille with a force across the walls | init_flow, force
lbdem_deck_test(lbdem_bad_init_poiseuille_across ${bad_decks}/in.channel failure PATTERNS
  "init_flow poiseuille: the body force has a component across the walls" VARS args "${bad_base} tau 1.1 force 0 1 0 init_flow poiseuille")
#: lbdem_bad_subcycle_auto_no_material | subcycle auto without particles or material | subcycle auto
lbdem_deck_test(lbdem_bad_subcycle_auto_no_material ${bad_decks}/in.channel failure PATTERNS
  "subcycle auto needs particles in the group, their material and an impact velocity: group all has no particles" VARS args "${bad_base} tau 1.1 subcycle auto" steps 1)
#: lbdem_bad_gravity_no_fix | the gravity keyword without a fix gravity | gravity, fix gravity
lbdem_deck_test(lbdem_bad_gravity_no_fix ${bad_decks}/in.channel failure PATTERNS
  "gravity \\(0, -9.81, 0\\) m/s\\^2, but the deck has no fix gravity"
  VARS args "${bad_base} tau 1.1 gravity 0 -9.81 0 fluid_weight no" steps 1)
#: lbdem_bad_box_changed | the box changed after the fix was defined | change_box
lbdem_deck_test(lbdem_bad_box_changed ${bad_decks}/in.channel failure PATTERNS
  "the box changed in x since the fix was defined \\(0..0.0004 m, now 0..0.0005 m\\)"
  VARS before_run "change_box all x final 0 5e-4 units box" steps 1)
#: lbdem_bad_fields_dir | a field folder that cannot be made | fields_dir
lbdem_deck_test(lbdem_bad_fields_dir ${bad_decks}/in.channel failure PATTERNS
  "cannot set up the field output in '/proc/no_such_folder': .*cannot create folder"
  VARS args "${bad_base} tau 1.1 fields 1 fields_dir /proc/no_such_folder")
#: lbdem_bad_fields_write | field files that cannot be written during the run | fields (folder removed)
lbdem_deck_test(lbdem_bad_fields_write ${bad_decks}/in.channel failure PATTERNS
  "writing the fluid fields at LBM step 1 failed: .*fields/fluid_00000001.h5"
  VARS args "${bad_base} tau 1.1 fields 1" before_run "shell rmdir fields" steps 2)
#: lbdem_bad_checkpoint_write | a checkpoint that cannot be written | checkpoint_file
lbdem_deck_test(lbdem_bad_checkpoint_write ${bad_decks}/in.channel failure PATTERNS
  "writing the checkpoint at LBM step 1 failed: .*no_such_folder/cp.h5"
  VARS args "${bad_base} tau 1.1 checkpoint 1 checkpoint_file no_such_folder/cp.h5" steps 2)
#: lbdem_bad_dt_tiny | an LBM time step so short that tau rounds to 1/2 | dt
lbdem_deck_test(lbdem_bad_dt_tiny ${bad_decks}/in.channel failure PATTERNS
  "dt = 1e-20 s gives tau = 1/2 \\+ 3e-18, which is 1/2 in double precision" VARS args "${bad_base} dt 1e-20")
#: lbdem_bad_wall_too_fast | a wall faster than mach_limit on the lattice | wall_velocity
lbdem_deck_test(lbdem_bad_wall_too_fast ${bad_decks}/in.channel failure PATTERNS
  "wall_velocity ylo 100 0 0 m/s is 2000 cells per LBM step on the lattice \\(Mach 3464 > mach_limit 0.5\\)"
  VARS args "${bad_base} tau 1.1 wall_velocity ylo 100 0 0 thermo 0" steps 1)
#: lbdem_bad_frame_too_fast | a lattice frame faster than mach_limit on the lattice | frame_velocity
lbdem_deck_test(lbdem_bad_frame_too_fast ${bad_decks}/in.channel failure PATTERNS
  "frame_velocity 100 0 0 m/s is 2000 cells per LBM step on the lattice \\(Mach 3464 > mach_limit 0.5\\)"
  VARS args "${bad_base} tau 1.1 frame_velocity 100 0 0 exchange galilean thermo 0" steps 1)
#: lbdem_bad_force_walled_hydrostatic | a body force across the walls that the fluid's density cannot hold | force
lbdem_deck_test(lbdem_bad_force_walled_hydrostatic ${bad_decks}/in.channel failure PATTERNS
  "force 0 -400 0 N/m\\^3 along the walled y axis is -0.016 lattice units: the fluid's hydrostatic density would vary by 3 F L = 1.01 of rho_f across its 21 cells"
  VARS args "${bad_base} tau 1.1 force 0 -400 0" steps 1)
#: lbdem_bad_warned_mach_limit_above_1 | a Mach limit above 1 (the Mach check is off) | mach_limit
lbdem_deck_test(lbdem_bad_warned_mach_limit_above_1 ${bad_decks}/in.channel success PATTERNS
  "WARNING: Fix lb/mbb: mach_limit = 100 is above 1" VARS args "${bad_base} tau 1.1 mach_limit 100")
#: lbdem_bad_not_finite | a blow-up: a cell's density or velocity not finite | force, mach_limit (watchdog)
lbdem_deck_test(lbdem_bad_not_finite ${bad_decks}/in.channel failure PATTERNS
  "LBM unstable at step 1, cell \\(0, 0, 0\\): density or velocity is not finite \\(-?(inf|nan)\\)"
  VARS args "${bad_base} tau 1.1 force 1e300 0 0 mach_limit 1e6 thermo 0" steps 1)
#: lbdem_bad_warned_hydrostatic | fluid weight whose hydrostatic density varies by more than 0.01 | gravity
lbdem_deck_test(lbdem_bad_warned_hydrostatic ${bad_decks}/in.channel success PATTERNS
  "WARNING: Fix lb/mbb: gravity -0.025 m/s\\^2 along the y axis: the fluid's hydrostatic density varies by 0.063 of rho_f"
  VARS args "${bad_base} tau 1.1 gravity 0 -0.025 0")
#: lbdem_bad_warned_frame_standard | a moving lattice frame with the standard exchange | frame_velocity, exchange
lbdem_deck_test(lbdem_bad_warned_frame_standard ${bad_decks}/in.channel success PATTERNS
  "WARNING: Fix lb/mbb: frame_velocity with exchange standard: .*not Galilean invariant"
  VARS args "${bad_base} tau 1.1 frame_velocity 1e-3 0 0")
#: lbdem_bad_warned_force_order | a fix adding force after fix lb/mbb | fix (order)
lbdem_deck_test(lbdem_bad_warned_force_order ${bad_decks}/in.channel success PATTERNS
  "WARNING: Fix lb/mbb: fix push \\(addforce\\) adds its force after fix lb/mbb"
  VARS before_run "fix push all addforce 0 0 0" steps 1)

# (c) The box, unit system and atom style (bad/in.box).
#: lbdem_bad_units | units other than si | units
lbdem_deck_test(lbdem_bad_units ${bad_decks}/in.box failure PATTERNS
  "needs 'units si' \\(its keywords are SI\\), the deck has units cgs" VARS units cgs)
#: lbdem_bad_atom_style | an atom style without radius and rotation | atom_style
lbdem_deck_test(lbdem_bad_atom_style ${bad_decks}/in.box failure PATTERNS
  "needs atom_style sphere \\(particles with radius, angular velocity and torque\\), the deck has atom_style atomic" VARS atom_style atomic)
#: lbdem_bad_shrink_wrapped | a shrink-wrapped box face | boundary
lbdem_deck_test(lbdem_bad_shrink_wrapped ${bad_decks}/in.box failure PATTERNS
  "the upper y face of the box is shrink-wrapped \\(boundary s or m\\)" VARS boundary "p fs p")
#: lbdem_bad_triclinic | a triclinic box | region prism
lbdem_deck_test(lbdem_bad_triclinic ${bad_decks}/in.box failure PATTERNS
  "the simulation box is triclinic; the lattice needs an orthogonal box"
  VARS boundary "p p p" region "prism 0 4e-4 0 2.1e-3 -1e-3 1e-3 1e-4 0 0")
#: lbdem_bad_lattice_d3q19_2d | D3Q19 in a 2D simulation | lattice, dimension
lbdem_deck_test(lbdem_bad_lattice_d3q19_2d ${bad_decks}/in.box failure PATTERNS
  "lattice D3Q19 needs 'dimension 3', but the simulation has dimension 2" VARS args "${bad_base} tau 1.1 lattice D3Q19")
#: lbdem_bad_box_no_fit | a box no dx near the given one fits | region / dx
lbdem_deck_test(lbdem_bad_box_no_fit ${bad_decks}/in.box failure PATTERNS
  "box length in x is 0.00041 m, which is 4.1 cells of dx = 0.0001 m; it must be a whole number of cells .*no dx within 10 % of it fits every axis"
  VARS region "block 0 4.1e-4 0 2e-3 -1e-3 1e-3")
#: lbdem_bad_box_fit | a box another dx fits | region / dx
lbdem_deck_test(lbdem_bad_box_fit ${bad_decks}/in.box failure PATTERNS
  "box length in x is 0.00041 m.* or dx = 0.0001025 m, which fits every axis \\(4 x 20 cells\\)"
  VARS region "block 0 4.1e-4 0 2.05e-3 -1e-3 1e-3")
#: lbdem_bad_init_poiseuille_no_walls | init_flow poiseuille in a periodic box | init_flow, boundary
lbdem_deck_test(lbdem_bad_init_poiseuille_no_walls ${bad_decks}/in.box failure PATTERNS
  "init_flow poiseuille needs one axis with walls on both faces" VARS boundary "p p p" args "${bad_base} tau 1.1 gradP 1 init_flow poiseuille")
#: lbdem_bad_init_poiseuille_two_wall_axes | init_flow poiseuille with walls on two axes | init_flow, boundary
lbdem_deck_test(lbdem_bad_init_poiseuille_two_wall_axes ${bad_decks}/in.box failure PATTERNS
  "init_flow poiseuille: more than one axis has walls on both faces \\(x and y\\)"
  VARS boundary "f f p" region "block 0 4e-4 0 4e-4 -1e-3 1e-3" args "${bad_base} tau 1.1 gradP 1 init_flow poiseuille")
#: lbdem_bad_warned_all_periodic | a body force in a fully periodic box | gradP / force, boundary
lbdem_deck_test(lbdem_bad_warned_all_periodic ${bad_decks}/in.box success PATTERNS
  "WARNING: Fix lb/mbb: all faces are periodic: nothing balances the body force"
  VARS boundary "p p p" args "${bad_base} tau 1.1 gradP 1")
# On two MPI ranks.
#: lbdem_bad_frame_split | a lattice frame along an axis split over MPI ranks | frame_velocity, processors
lbdem_bad_mpi_deck_test(lbdem_bad_frame_split 2 ${bad_decks}/in.box failure PATTERNS
  "frame_velocity 0.001 0 0: the lattice frame moves along x, which is split over 2 MPI ranks.*'processors 1 \\* \\*'"
  VARS processors "2 1 1" args "${bad_base} tau 1.1 frame_velocity 1e-3 0 0")
#: lbdem_bad_rank_without_cells | an MPI rank whose subdomain holds no cell | processors
lbdem_bad_mpi_deck_test(lbdem_bad_rank_without_cells 2 ${bad_decks}/in.box failure PATTERNS
  "this MPI rank's subdomain \\(x from 0 to 5e-05 m\\) holds no lattice cell centre \\(dx = 0.0001 m\\)"
  VARS processors "2 1 1" region "block 0 1e-4 0 2.1e-3 -1e-3 1e-3")

# (d) Particles (bad/in.disks: disks of diameter d in a 20 x 21-cell channel).
#: lbdem_bad_ghost_cutoff | a ghost-atom cut-off short of a particle's image | communicate cutoff
lbdem_deck_test(lbdem_bad_ghost_cutoff ${bad_decks}/in.disks failure PATTERNS
  "the ghost-atom cut-off along x is 0.001 m, but images of particles are needed within radius \\+ 1.5 dx = 0.0011 m"
  VARS d 1.9e-3)
#: lbdem_bad_particle_wider_than_box | a particle wider than the periodic box, overlapping its own image | create_atoms, boundary p
lbdem_deck_test(lbdem_bad_particle_wider_than_box ${bad_decks}/in.disks failure PATTERNS
  "a particle of diameter 0.0006 m is wider than the periodic box along x \\(0.0004 m\\): it would overlap its own image"
  VARS lx 4e-4 x1 2e-4)
#: lbdem_bad_warned_small_disk | a particle of fewer than 1.5 cells per radius | set diameter, dx
lbdem_deck_test(lbdem_bad_warned_small_disk ${bad_decks}/in.disks success PATTERNS
  "WARNING: Fix lb/mbb: the smallest particle radius is 0.0001 m = 1 cells" VARS d 2e-4)
#: lbdem_bad_accepted_lub_pairs_skin | lub_pairs with a neighbour skin short of the lubrication cut-off (the fix lists the pairs itself) | lub_pairs, neighbor
lbdem_deck_test(lbdem_bad_accepted_lub_pairs_skin ${bad_decks}/in.channel success PATTERNS
  "run done: 1 LBM steps" VARS args "${bad_base} tau 1.1 lub_pairs yes lub_cutoff 20" steps 1)
#: lbdem_bad_restart_damaged | a checkpoint with 200 kB zeroed in its populations | restart_from
#: lbdem_bad_accepted_pair_contact | two particles in contact, overlapping by under 1 % of a radius | create_atoms
lbdem_deck_test(lbdem_bad_accepted_pair_contact ${bad_decks}/in.disks success PATTERNS
  "run done: 1 LBM steps" VARS disks 2 x2 1.598e-3)
#: lbdem_bad_accepted_wall_contact | a particle touching a wall, overlapping it by under 1 % of its radius | create_atoms
lbdem_deck_test(lbdem_bad_accepted_wall_contact ${bad_decks}/in.disks success PATTERNS
  "run done: 1 LBM steps" VARS y1 2.99e-4)
#: lbdem_bad_warned_subcycle_change | subcycle auto changing lambda part-way into a sub-cycle | subcycle auto
lbdem_deck_test(lbdem_bad_warned_subcycle_change ${bad_decks}/in.subcycle_change success PATTERNS
  "WARNING: Fix lb/mbb: subcycle auto changes lambda from 1195 to 76 with 17 DEM steps of the sub-cycle done")

# (e) Restart files (lbdem_restart_1to1's, written at LBM step 150).
set(restart_bin ${bad_work}/lbdem_restart_1to1/restart.bin)
#: lbdem_bad_warned_restart_without_checkpoint | a restart file read without its fluid checkpoint | read_restart, restart_from
lbdem_deck_test(lbdem_bad_warned_restart_without_checkpoint ${bad_decks}/in.restart success PATTERNS
  "WARNING: Fix lb/mbb: the restart file was written at LBM step 150, but without restart_from the fluid starts again from rest"
  VARS from ${restart_bin})
# The same restart file with the fix's state marked as layout 2.
set(layout_bin ${bad_work}/restart_layout2.bin)
add_test(NAME lbdem_bad_make_layout2_restart
  COMMAND /usr/bin/python3 -c "import struct
d = open('${restart_bin}', 'rb').read()
key = b'lb/mbb' + bytes(1) + struct.pack('<i', 32)
assert d.count(key + struct.pack('<d', 1.0)) == 1, 'no fix lb/mbb state of layout 1'
open('${layout_bin}', 'wb').write(d.replace(key + struct.pack('<d', 1.0), key + struct.pack('<d', 2.0)))")
#: lbdem_bad_restart_layout | a restart file of another fix state layout | read_restart
lbdem_deck_test(lbdem_bad_restart_layout ${bad_decks}/in.restart failure PATTERNS
  "the restart file holds fix lb/mbb state of layout 2; this build reads layout 1" VARS from ${layout_bin})
set_tests_properties(lbdem_bad_make_layout2_restart PROPERTIES FIXTURES_REQUIRED lbdem_checkpoint
                                                               FIXTURES_SETUP lbdem_layout2_restart)
set_tests_properties(lbdem_bad_warned_restart_without_checkpoint PROPERTIES FIXTURES_REQUIRED lbdem_checkpoint)
set_tests_properties(lbdem_bad_restart_layout PROPERTIES FIXTURES_REQUIRED lbdem_layout2_restart)

set(LBDEM_TWIN_ALL OFF)

# The table in tests/README.md against these files.
add_test(NAME lbdem_bad_input_table
  COMMAND /usr/bin/python3 ${lbdem_tests_dir}/bad_input_table.py --check)

get_directory_property(lbdem_tests_after TESTS)
list(REMOVE_ITEM lbdem_tests_after ${lbdem_tests_before})
set_property(TEST ${lbdem_tests_after} APPEND PROPERTY LABELS bad_input)
# Most of these runs stop within a second: Open MPI's start-up is most of it,
# a third of it without looking for a process manager or fast transports.
set_property(TEST ${lbdem_tests_after} APPEND PROPERTY ENVIRONMENT
             OMPI_MCA_ess_singleton_isolated=1 OMPI_MCA_pml=ob1 OMPI_MCA_btl=self,vader)
