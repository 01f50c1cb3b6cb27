fracopt_module(cfd SOURCES fluid.cpp coupling.cpp DEPS fracopt_physics Eigen3::Eigen OpenMP::OpenMP_CXX)
