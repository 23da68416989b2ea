# One program per physical case; reference and tolerance in each file's
# first lines. Every test is registered with ctest.
function(lbdem_test name)
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE lbm_solver)
  target_compile_options(test_${name} PRIVATE -O2)
endfunction()

foreach(t equilibrium_moments conservation_periodic shear_wave_viscosity couette watchdog
          moving_boundary_links particle_momentum_conservation dragged_particle_force)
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
add_subdirectory(io)
