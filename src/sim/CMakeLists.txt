fracopt_module(sim
  SOURCES fidelity.cpp fidelity_study.cpp objective_average.cpp scene.cpp simulation.cpp
  DEPS fracopt_design fracopt_dem fracopt_cfd fracopt_metrics OpenMP::OpenMP_CXX)
