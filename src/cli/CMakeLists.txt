add_executable(fracopt
  main.cpp
  cmd_validate.cpp
  cmd_simulate.cpp
  cmd_optimize.cpp
  cmd_sweep.cpp
  cmd_report.cpp
  cmd_bench.cpp
  bench_fidelity.cpp
  command_args.cpp)
target_link_libraries(fracopt PRIVATE fracopt_options cxxopts::cxxopts)
# Link every module that exists; the CLI is the top of the dependency order.
foreach(m IN LISTS FRACOPT_MODULES)
  if(TARGET fracopt_${m})
    target_link_libraries(fracopt PRIVATE fracopt_${m})
  endif()
endforeach()
