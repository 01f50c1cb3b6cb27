foreach(name settle_tracker sandbank clusters transport_stages)
  fracopt_test(metrics_${name}_test SOURCES ${name}_test.cpp DEPS fracopt_metrics)
endforeach()
