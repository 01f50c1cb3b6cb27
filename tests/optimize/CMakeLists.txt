foreach(name options gaussian_process algorithms resume failures results_file objective
             multi_fidelity_gp multi_fidelity surrogate_analysis)
  fracopt_test(optimize_${name} SOURCES ${name}_test.cpp DEPS fracopt_optimize)
endforeach()
# The end-to-end optimize and sweep runs are labelled long: the sanitize leg leaves them out.
fracopt_test(optimize_cli_test SOURCES optimize_cli_test.cpp DEPS fracopt_io LABELS long)
target_compile_definitions(optimize_cli_test PRIVATE FRACOPT_EXE="$<TARGET_FILE:fracopt>")
add_dependencies(optimize_cli_test fracopt)
foreach(name sweep_plan sweep_run trend_shape batched_optimizer parallel_pool batch_proposals)
  fracopt_test(optimize_${name} SOURCES ${name}_test.cpp DEPS fracopt_optimize)
endforeach()
fracopt_test(sweep_cli_test SOURCES sweep_cli_test.cpp DEPS fracopt_io fracopt_report LABELS long)
target_compile_definitions(sweep_cli_test PRIVATE FRACOPT_EXE="$<TARGET_FILE:fracopt>")
add_dependencies(sweep_cli_test fracopt)
if(FRACOPT_MPI)
  # docs/mpi.md: mpirun against the serial run; only the MPI build has these.
  fracopt_test(sweep_mpi_test SOURCES sweep_mpi_test.cpp DEPS fracopt_io LABELS mpi)
  target_compile_definitions(sweep_mpi_test PRIVATE FRACOPT_EXE="$<TARGET_FILE:fracopt>"
                             FRACOPT_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(sweep_mpi_test fracopt)
endif()
