# docs/mpi.md: evaluations spread over MPI ranks; the default build links the one-rank stand-in.
set(parallel_source parallel_serial.cpp)
if(FRACOPT_MPI)
  set(parallel_source parallel_mpi.cpp)
endif()
fracopt_module(optimize
  SOURCES
    acquisition_peak.cpp
    algorithm.cpp
    evaluation_pool.cpp
    evaluation_session.cpp
    gaussian_process.cpp
    latin_hypercube.cpp
    multi_fidelity_gp.cpp
    multi_fidelity_search.cpp
    surrogate_analysis.cpp
    nlopt_search.cpp
    objective.cpp
    optimizer.cpp
    options.cpp
    run_summary.cpp
    surrogate_search.cpp
    sweep_plan.cpp
    sweep_run.cpp
    test_functions.cpp
    trend_shape.cpp
    variable.cpp
    simulation_objective.cpp
    slot_pool.cpp
    ${parallel_source}
  DEPS fracopt_io fracopt_field fracopt_sim NLopt::nlopt Eigen3::Eigen nlohmann_json::nlohmann_json
       Threads::Threads)
if(FRACOPT_MPI)
  target_link_libraries(fracopt_optimize PUBLIC MPI::MPI_CXX)
endif()
