fracopt_module(dem
  SOURCES particles.cpp timestep.cpp system.cpp system_forces.cpp system_pairs.cpp
          system_walls.cpp system_build.cpp system_inject.cpp system_query.cpp
          system_checkpoint.cpp bench.cpp
  DEPS fracopt_physics OpenMP::OpenMP_CXX)
# Without it GCC keeps every std::sqrt as a scalar call that may set errno, and the branch-free
# contact-law loops (system_pairs.cpp, system_walls.cpp, `omp simd`) stays scalar; nothing in the engine reads errno.
# The values are unchanged (IEEE sqrt is correctly rounded in both forms).
target_compile_options(fracopt_dem PRIVATE -fno-math-errno)
