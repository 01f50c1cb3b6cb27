foreach(name options gaussian_process algorithms resume failures results_file)
  fracopt_test(optimize_${name} SOURCES ${name}_test.cpp DEPS fracopt_optimize)
endforeach()
