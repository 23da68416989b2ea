# MPI: a lattice can be one block of a grid split over ranks
# (include/lbm/decomposition.h). Open MPI's deprecated C++ bindings warn under
# -Wextra; only the C API is used.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)

add_library(lbm_solver
  src/lattice.cpp
  src/ghost_exchange.cpp
  src/watchdog.cpp
  src/particle_mapping.cpp
  src/cell_cover.cpp
  src/cell_transitions.cpp
  src/moving_links.cpp
  src/particle_images.cpp
  src/psm_coupling.cpp
  src/solid_fraction.cpp
  src/cover_memory.cpp
  src/instantiate_d2q9.cpp
  src/instantiate_d3q19.cpp
)
target_include_directories(lbm_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(lbm_solver PUBLIC MPI::MPI_CXX)
target_compile_options(lbm_solver PRIVATE -O3)
if(LBDEM_NATIVE)
  # -march=native on AVX-512 machines prefers 256-bit vectors; the kernel is
  # memory-bound and measurably faster with 512-bit ones (benchmarks/).
  target_compile_options(lbm_solver PRIVATE -mprefer-vector-width=512)
endif()
if(LBDEM_OPENMP)
  find_package(OpenMP REQUIRED)
  target_link_libraries(lbm_solver PUBLIC OpenMP::OpenMP_CXX)
else()
  # Keep "#pragma omp simd" (vectorisation hints) without threading.
  target_compile_options(lbm_solver PRIVATE -fopenmp-simd)
endif()
set_target_properties(lbm_solver PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_subdirectory(io)
