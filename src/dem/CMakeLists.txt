fracopt_module(dem
  SOURCES particles.cpp timestep.cpp system.cpp system_forces.cpp system_pairs.cpp system_build.cpp
          system_inject.cpp system_query.cpp bench.cpp
  DEPS fracopt_physics OpenMP::OpenMP_CXX)
