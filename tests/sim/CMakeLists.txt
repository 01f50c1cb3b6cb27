fracopt_test(sim_simulation_test SOURCES simulation_test.cpp DEPS fracopt_sim)
fracopt_test(sim_simulate_cli_test SOURCES simulate_cli_test.cpp DEPS fracopt_io)
target_compile_definitions(sim_simulate_cli_test PRIVATE FRACOPT_EXE="$<TARGET_FILE:fracopt>")
add_dependencies(sim_simulate_cli_test fracopt)
