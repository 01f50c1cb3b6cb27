fracopt_module(optimize
  SOURCES
    algorithm.cpp
    evaluation_pool.cpp
    evaluation_session.cpp
    gaussian_process.cpp
    latin_hypercube.cpp
    nlopt_search.cpp
    optimizer.cpp
    options.cpp
    run_summary.cpp
    surrogate_search.cpp
    sweep_plan.cpp
    sweep_run.cpp
    test_functions.cpp
    variable.cpp
    simulation_objective.cpp
  DEPS fracopt_io fracopt_field fracopt_sim NLopt::nlopt Eigen3::Eigen nlohmann_json::nlohmann_json)
