foreach(name contact_dynamics adhesion_dynamics store_and_flow)
  fracopt_test(dem_${name} SOURCES ${name}_test.cpp DEPS fracopt_dem)
endforeach()
