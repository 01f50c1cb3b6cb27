fracopt_module(sim
  SOURCES coating.cpp fidelity.cpp fidelity_study.cpp objective_average.cpp scene.cpp simulation.cpp
  DEPS fracopt_design fracopt_dem fracopt_cfd fracopt_metrics fracopt_field OpenMP::OpenMP_CXX)
