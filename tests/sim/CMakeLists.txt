fracopt_test(sim_simulation_test SOURCES simulation_test.cpp DEPS fracopt_sim)
fracopt_test(sim_run_plan_test SOURCES run_plan_test.cpp DEPS fracopt_sim)
fracopt_test(sim_coarse_grain_test SOURCES coarse_grain_test.cpp DEPS fracopt_sim)
fracopt_test(sim_simulate_cli_test SOURCES simulate_cli_test.cpp DEPS fracopt_io)
target_compile_definitions(sim_simulate_cli_test PRIVATE FRACOPT_EXE="$<TARGET_FILE:fracopt>")
add_dependencies(sim_simulate_cli_test fracopt)
fracopt_test(sim_checkpoint_test SOURCES checkpoint_test.cpp DEPS fracopt_io)
target_compile_definitions(sim_checkpoint_test PRIVATE FRACOPT_EXE="$<TARGET_FILE:fracopt>")
add_dependencies(sim_checkpoint_test fracopt)
# Minutes under the sanitizers (the fidelity bench runs a reference simulation per seed): the
# sanitize leg of CI leaves the tests labelled long out (docs/robustness.md).
fracopt_test(sim_fidelity_study_test SOURCES fidelity_study_test.cpp DEPS fracopt_sim fracopt_io LABELS long)
target_compile_definitions(sim_fidelity_study_test PRIVATE FRACOPT_EXE="$<TARGET_FILE:fracopt>")
add_dependencies(sim_fidelity_study_test fracopt)
